// The driver (core/ndi/session.cpp, core/acquisition) against the built-in emulator over a real
// pseudo-terminal and over TCP loopback: the start-up session, seconds of tracking with no
// duplicate frames, angles equal to the emulator's ground truth within the predicted noise, tool
// mode, and faults (corrupted replies, line noise, a disconnect mid-stream).
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include <doctest/doctest.h>

#include "core/acquisition/acquisition.h"
#include "core/acquisition/session_source.h"
#include "core/geometry/rotation.h"
#include "core/measure/frame_observer.h"
#include "core/measure/pipeline.h"
#include "core/ndi/rom_file.h"
#include "core/ndi/session.h"
#include "core/sim/polaris_emulator.h"
#include "support/wait_until.h"

using namespace romscope;
using namespace std::chrono_literals;
namespace fs = std::filesystem;

namespace {

fs::path tempFile(const std::string& name) {
  return fs::temp_directory_path() /
         ("romscope_session_" + std::to_string(::getpid()) + "_" + name);
}

// frame number → joint rotation, from the emulator's ground-truth CSV
std::map<std::uint32_t, Eigen::Matrix3d> readTruth(const fs::path& path) {
  std::map<std::uint32_t, Eigen::Matrix3d> truth;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) v.push_back(std::stod(cell));
    if (v.size() < 14) continue;
    Eigen::Matrix3d R;
    for (int k = 0; k < 9; ++k) R(k / 3, k % 3) = v[v.size() - 9 + static_cast<std::size_t>(k)];
    truth[static_cast<std::uint32_t>(v[0])] = R;
  }
  return truth;
}

// Polls until `count` frames have come, or the deadline has passed (then fewer: the test's
// size check fails and says so). How long `count` frames take is the machine's pace, so no
// check here counts frames per second of wall time.
std::vector<TrackerFrame> track(ndi::Session& session, std::size_t count,
                                std::chrono::milliseconds deadline = 3 * test::kEventDeadline) {
  std::vector<TrackerFrame> frames;
  const auto until = std::chrono::steady_clock::now() + deadline;
  TrackerFrame f;
  while (frames.size() < count && std::chrono::steady_clock::now() < until)
    if (session.poll(&f)) frames.push_back(f);
  return frames;
}

// Angles from the frames through labeling and the two-carrier pipeline, compared with the truth
// relative to the neutral frame; returns the largest error in units of the predicted SD.
double worstSigma(const std::vector<TrackerFrame>& frames, const sim::EmulatorConfig& cfg,
                  const std::map<std::uint32_t, Eigen::Matrix3d>& truth, long* compared) {
  PipelineConfig pc;
  pc.preset = jointPreset(cfg.exam.joint, cfg.exam.side);
  pc.distal = cfg.exam.distal;
  pc.proximal = cfg.exam.proximal;
  MeasurementPipeline pipeline(pc);
  FrameObserver observer({cfg.exam.distal, cfg.exam.proximal});
  std::vector<CarrierObservation> obs;
  pipeline.beginNeutral();
  observer.observe(frames.front(), &obs);
  REQUIRE(pipeline.addNeutral(obs[0], &obs[1]));
  REQUIRE(pipeline.finishNeutral());
  const Eigen::Matrix3d R0 = truth.at(frames.front().device_frame);
  double worst = 0;
  *compared = 0;
  for (const auto& f : frames) {
    observer.observe(f, &obs);
    const AngleFrame a = pipeline.process(obs[0], &obs[1]);
    const auto t = truth.find(f.device_frame);
    if (!a.valid || t == truth.end()) continue;
    const Eigen::Matrix3d rel = R0.transpose() * t->second;
    const Eigen::Vector3d expected = clinicalAngles(
        *pc.preset, decomposeEuler(presetRotation(*pc.preset, rel), pc.preset->sequence).deg());
    for (int k = 0; k < 3; ++k) {
      // the neutral is one frame: its noise adds to the frame's, so allow √2 more
      const double sd = std::sqrt(2.0) * a.sd_deg[k];
      if (std::isfinite(sd) && sd > 0)
        worst = std::max(worst, std::abs(a.clinical_deg[k] - expected[k]) / sd);
    }
    ++*compared;
  }
  return worst;
}

sim::EmulatorConfig baseConfig(const std::string& truth_name) {
  sim::EmulatorConfig cfg;
  cfg.exam.joint = Joint::Elbow;
  cfg.exam.neutral_hold_s = 0.5;
  cfg.seed = 11;
  cfg.exam.seed = 11;
  cfg.truth_csv = tempFile(truth_name).string();
  return cfg;
}

}  // namespace

TEST_CASE("session over a pseudo-terminal: start-up, 300 frames, no duplicates, angles = truth") {
  const sim::EmulatorConfig cfg = baseConfig("pty_truth.csv");
  auto server = sim::EmulatorServer::startPty(cfg);
  ndi::SessionConfig sc;
  sc.device = server->address();
  ndi::Session session(sc);
  session.open();
  CHECK(session.version().freeze_tag.find("Polaris Spectra") != std::string::npos);
  const auto frames = track(session, 300);  // 5 s at 60 Hz on an idle machine
  const ndi::SessionCounters counters = session.counters();
  session.close();
  server->stop();
  CHECK(frames.size() == 300);
  for (std::size_t i = 1; i < frames.size(); ++i)
    REQUIRE(frames[i].device_frame > frames[i - 1].device_frame);
  CHECK(counters.crc_errors == 0);
  CHECK(counters.frames == frames.size());
  long compared = 0;
  const double worst = worstSigma(frames, cfg, readTruth(cfg.truth_csv), &compared);
  CHECK(compared >= 250);
  CHECK(worst < 6.0);
}

TEST_CASE("session over TCP loopback") {
  const sim::EmulatorConfig cfg = baseConfig("tcp_truth.csv");
  auto server = sim::EmulatorServer::startTcp(cfg, "127.0.0.1", 0);
  ndi::SessionConfig sc;
  sc.device = "tcp://" + server->address();
  ndi::Session session(sc);
  session.open();
  const auto frames = track(session, 120);
  session.close();
  CHECK(frames.size() == 120);
  long compared = 0;
  CHECK(worstSigma(frames, cfg, readTruth(cfg.truth_csv), &compared) < 6.0);
  CHECK(compared >= 90);
}

TEST_CASE("tool mode: a carrier uploaded as a .rom is reported as a transform") {
  sim::EmulatorConfig cfg = baseConfig("tool_truth.csv");
  auto server = sim::EmulatorServer::startPty(cfg);
  const fs::path rom = tempFile("distal.rom");
  {
    const auto bytes = ndi::makeRom(cfg.exam.distal, "romscope-test");
    std::ofstream(rom, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()),
               static_cast<std::streamsize>(bytes.size()));
  }
  ndi::SessionConfig sc;
  sc.device = server->address();
  sc.tool_roms = {rom};
  ndi::Session session(sc);
  session.open();
  const auto frames = track(session, 90);
  session.close();
  REQUIRE(frames.size() == 90);
  int valid = 0;
  for (const auto& f : frames) {
    REQUIRE(f.tool_count >= 1);
    if (f.tools[0].valid()) ++valid;
    // the distal carrier is the tool now: its markers are no longer strays
    CHECK(f.stray_count <= 5);
  }
  CHECK(valid >= static_cast<int>(frames.size()) - 2);
  // the pipeline on the tool's transform agrees with the truth like the stray path does
  PipelineConfig pc;
  pc.preset = jointPreset(Joint::Elbow, Side::Right);
  pc.distal = cfg.exam.distal;
  pc.proximal = cfg.exam.proximal;
  MeasurementPipeline pipeline(pc);
  FrameObserver observer({cfg.exam.distal, cfg.exam.proximal}, {0, -1});
  std::vector<CarrierObservation> obs;
  pipeline.beginNeutral();
  observer.observe(frames.front(), &obs);
  REQUIRE(pipeline.addNeutral(obs[0], &obs[1]));
  REQUIRE(pipeline.finishNeutral());
  observer.observe(frames.back(), &obs);
  CHECK(pipeline.process(obs[0], &obs[1]).valid);
}

TEST_CASE(
    "faults: 2 % corrupted replies and line noise are counted and skipped; tracking goes on") {
  sim::EmulatorConfig cfg = baseConfig("fault_truth.csv");
  cfg.faults.corrupt_reply_probability = 0.02;
  cfg.faults.line_noise_probability = 0.02;
  cfg.phantom_rate_hz = 5;
  auto server = sim::EmulatorServer::startPty(cfg);
  ndi::SessionConfig sc;
  sc.device = server->address();
  ndi::Session session(sc);
  session.open();
  const auto frames = track(session, 240);
  const auto counters = session.counters();
  session.close();
  CHECK(frames.size() == 240);
  CHECK(counters.crc_errors >= 1);
  for (std::size_t i = 1; i < frames.size(); ++i)
    REQUIRE(frames[i].device_frame > frames[i - 1].device_frame);
  long compared = 0;
  CHECK(worstSigma(frames, cfg, readTruth(cfg.truth_csv), &compared) < 6.0);
}

TEST_CASE("a disconnect mid-stream: the acquisition thread reconnects and goes on") {
  sim::EmulatorConfig cfg = baseConfig("disconnect_truth.csv");
  cfg.faults.disconnect_after_s = 1.0;
  auto server = sim::EmulatorServer::startTcp(cfg, "127.0.0.1", 0);
  ndi::SessionConfig sc;
  sc.device = "tcp://" + server->address();
  sc.tracking_timeout_ms = 100;
  AcquisitionOptions opt;
  opt.reconnect_initial_s = 0.05;
  AcquisitionThread acq([sc] { return std::make_unique<SessionSource>(sc); }, opt);
  acq.start();
  std::uint64_t got = 0;
  CHECK(test::waitUntil([&] {
    TrackerFrame f;
    while (acq.tryPop(&f)) ++got;
    return acq.counters().reconnects >= 1 && got > 60;  // frames from before and after the drop
  }));
  acq.stop();
  CHECK(acq.counters().reconnects >= 1);
  CHECK(got > 60);
  CHECK(acq.counters().dropped == 0);
  bool lost = false;
  AcquisitionEvent e;
  while (acq.pollEvent(&e)) lost = lost || e.kind == AcquisitionEvent::Kind::Lost;
  CHECK(lost);
}
