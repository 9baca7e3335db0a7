// romscope sim: the built-in Polaris emulator (core/sim) served on a pseudo-terminal or TCP until
// Ctrl-C / SIGTERM or --seconds.
//
// Options (SimOptions, wired in main.cpp):
//   --pty                serve on a new pseudo-terminal; its slave path is the first stdout line
//   --tcp [HOST:PORT]    serve on TCP (default 127.0.0.1:8765; port 0 picks a free one); the
//                        bound HOST:PORT is the first stdout line. Without --pty, TCP is used.
//   --joint J, --side S  the simulated subject's exam (default elbow, right)
//   --carriers FILE      carrier JSON; the carriers named "proximal" and "distal" are used
//   --seed N             random seed of the subject and of the faults
//   --seconds S          stop after S seconds (0, the default: run until SIGINT/SIGTERM)
//   --truth FILE         ground-truth CSV per reported frame
//   --noise-mm X         white marker noise, 3D RMS mm (default 0.25)
//   --distortion-mm X    smooth systematic distortion amplitude, mm (default 0)
//   --corrupt P, --line-noise P, --stall P, --stall-ms MS, --disconnect-after S   faults
//   --broken-bx          a firmware that mishandles BX: every BX reply has a wrong CRC (TX works)
//   --misalign-deg X     each carrier strapped on 0.5–1.5·X off its segment's anatomical axes,
//                        about a random axis drawn from --seed (default 25; 0 = aligned). The
//                        truth stays the rotation between the anatomical frames.
//   --write-static DIR   write DIR/markerset.json and DIR/static.trc: this subject (same --joint,
//                        --side, --seed, --misalign-deg, --carriers) standing at the anatomical
//                        zero with skin markers on its landmarks (2 mm palpation error), for
//                        `romscope calibrate`; then serve if --pty/--tcp is given, else exit
//   --pointer FILE       the examiner holds this pointer (pointer JSON), its tip (tip_mm, else
//                        the definition's origin) in a divot, rotating it about two axes
//   --calibration-session  before the exam the examiner calibrates with the pointer (the
//                        default stylus, ExamConfig::defaultPointer, without --pointer): the
//                        pivot, then the tip held 1.5 s on each landmark of the joint in
//                        calibrationLandmarks order (2 mm palpation error), the functional
//                        movement, then the exam (its timetable is printed to stderr); later
//                        rounds of the repeating exam are the exam alone
// Exit codes: 0 ok, 1 runtime failure (bad carrier file, cannot listen, …), 2 usage (bad joint,
// side, TCP address or option value). A final counters line goes to stderr.
#include "app/sim_command.h"

#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "app/session/signal_guard.h"
#include "core/calibration/pointer_file.h"
#include "core/error/error.h"
#include "core/io/carrier_json.h"
#include "core/io/input_error.h"
#include "core/io/marker_set.h"
#include "core/io/trc.h"
#include "core/joints/catalogue.h"
#include "core/sim/emulated_subject.h"
#include "core/sim/polaris_emulator.h"

namespace romscope::app {
namespace {

// "HOST:PORT" (HOST may be "[v6]") → host, port; false when malformed.
bool parseHostPort(const std::string& text, std::string* host, int* port) {
  const auto colon = text.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 >= text.size()) return false;
  *host = text.substr(0, colon);
  if (host->size() > 2 && host->front() == '[' && host->back() == ']')
    *host = host->substr(1, host->size() - 2);
  const std::string digits = text.substr(colon + 1);
  if (digits.size() > 5 || digits.find_first_not_of("0123456789") != std::string::npos)
    return false;
  *port = std::stoi(digits);
  return !host->empty() && *port <= 65535;
}

void printCounters(const sim::EmulatorCounters& c) {
  std::fprintf(
      stderr,
      "romscope sim: %llu commands, %llu bad CRC, %llu unknown, %llu frames reported, "
      "%llu corrupted, %llu noise bursts, %llu stalls, %llu disconnects\n",
      static_cast<unsigned long long>(c.commands), static_cast<unsigned long long>(c.bad_crc),
      static_cast<unsigned long long>(c.unknown),
      static_cast<unsigned long long>(c.frames_reported),
      static_cast<unsigned long long>(c.corrupted), static_cast<unsigned long long>(c.noise_bursts),
      static_cast<unsigned long long>(c.stalls), static_cast<unsigned long long>(c.disconnects));
}

void writeTextFile(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
  if (!out) throw InputError(p.string(), "cannot be written");
}

// The calibration inputs of this subject: what a static trial with landmark markers records.
void writeStaticTrial(const ExamConfig& exam, const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir, "cannot be created: " + ec.message());
  const ExamStaticTrial t = examStaticTrial(exam);
  const std::filesystem::path d(dir);
  writeTextFile(d / "markerset.json", markerSetToJson(t.marker_set).dump(2) + "\n");
  writeTrc(d / "static.trc", t.trial);
  const ExamSimulator sim(exam);
  std::fprintf(stderr,
               "romscope sim: wrote %s/{markerset.json,static.trc}: %zu landmarks; carriers "
               "strapped on %.1f° (proximal) and %.1f° (distal) off the anatomy\n",
               dir.c_str(), t.marker_set.landmarks.size(), sim.misalignmentDeg(kProximalCarrier),
               sim.misalignmentDeg(kDistalCarrier));
}

// The calibration session's timetable, for whoever follows it by hand.
void printSchedule(const CalibrationSchedule& s) {
  std::fprintf(stderr,
               "romscope sim: calibration session: pivot %.1f–%.1f s; landmarks %.1f–%.1f s:",
               s.pivot.start_s, s.pivot.end_s(), s.landmarks.start_s, s.landmarks.end_s());
  for (const auto& h : s.holds)
    std::fprintf(stderr, " %s %.1f–%.1f", h.key.c_str(), h.hold.start_s, h.hold.end_s());
  if (s.functional_joint)
    std::fprintf(stderr, "; functional %.1f–%.1f s", s.functional.start_s, s.functional.end_s());
  std::fprintf(stderr, "; exam %.1f–%.1f s\n", s.exam.start_s, s.exam.end_s());
}

// The emulator's configuration: the one emulated subject of this seed (as the visualiser,
// measure and record serve it), the faults, and the carriers or pointer files given.
sim::EmulatorConfig emulatorConfig(const SimOptions& o, Joint joint, Side side) {
  sim::EmulatorConfig cfg;
  cfg.exam = emulatedExam({joint, side, o.seed, o.misalign_deg, o.reach_percent / 100.0, o.noise_mm,
                           std::nullopt, std::nullopt});
  cfg.seed = o.seed;
  cfg.truth_csv = o.truth_csv;
  cfg.systematic_distortion_mm = o.distortion_mm;
  cfg.faults.corrupt_reply_probability = o.corrupt;
  cfg.faults.line_noise_probability = o.line_noise;
  cfg.faults.stall_probability = o.stall;
  cfg.faults.stall_ms = o.stall_ms;
  cfg.faults.disconnect_after_s = o.disconnect_after;
  cfg.faults.broken_bx = o.broken_bx;
  if (!o.carriers_path.empty()) {
    const auto carriers = loadCarriersJson(o.carriers_path);
    const CarrierDefinition* proximal = nullptr;
    const CarrierDefinition* distal = nullptr;
    for (const auto& c : carriers) {
      if (c.name == "proximal") proximal = &c;
      if (c.name == "distal") distal = &c;
    }
    if (!proximal || !distal)
      throw InputError(o.carriers_path,
                       "the emulator needs carriers named \"proximal\" and \"distal\"");
    cfg.exam.proximal = *proximal;
    cfg.exam.distal = *distal;
  }
  if (!o.pointer_path.empty()) {
    const PointerDefinition p = loadPointer(o.pointer_path);
    cfg.exam.pointer = p.carrier;
    cfg.exam.pointer_tip_mm = p.tip_mm.value_or(Eigen::Vector3d::Zero());
  }
  cfg.exam.calibration_session = o.calibration_session;
  return cfg;
}

}  // namespace

int runSim(const SimOptions& o) {
  const auto joint = parseJoint(o.joint);
  const auto side = parseSide(o.side);
  if (!joint || !side)
    throw UsageError("unknown joint \"" + o.joint + "\" or side \"" + o.side + "\"");
  std::string host;
  int port = 0;
  if (!o.pty) {
    const std::string address = o.tcp.empty() ? "127.0.0.1:8765" : o.tcp;
    if (!parseHostPort(address, &host, &port))
      throw UsageError("--tcp wants HOST:PORT (port 0–65535), not \"" + address + "\"");
  }
  if (!(o.misalign_deg >= 0 && o.misalign_deg <= 90))
    throw UsageError("--misalign-deg must be 0–90");
  if (o.seconds < 0 || o.noise_mm < 0 || o.distortion_mm < 0 || o.stall_ms < 0 ||
      o.disconnect_after < 0 || o.corrupt < 0 || o.corrupt > 1 || o.line_noise < 0 ||
      o.line_noise > 1 || o.stall < 0 || o.stall > 1)
    throw UsageError(
        "--seconds, --noise-mm, --distortion-mm, --stall-ms and --disconnect-after must be ≥ 0, "
        "probabilities in [0, 1]");

  // errors end through the one guard (app/command_guard.h)
  const sim::EmulatorConfig cfg = emulatorConfig(o, *joint, *side);
  if (o.calibration_session) printSchedule(ExamSimulator(cfg.exam).schedule());
  if (!o.write_static.empty()) {
    writeStaticTrial(cfg.exam, o.write_static);
    if (!o.pty && o.tcp.empty()) return kExitOk;
  }
  const std::unique_ptr<sim::EmulatorServer> server =
      o.pty ? sim::EmulatorServer::startPty(cfg) : sim::EmulatorServer::startTcp(cfg, host, port);

  const SignalGuard signals;  // SIGINT / SIGTERM stop the server, restored on every way out
  std::printf("%s\n", server->address().c_str());
  std::fflush(stdout);
  std::fprintf(stderr, "romscope sim: %s %s exam on %s%s; Ctrl-C stops\n",
               std::string(sideName(*side)).c_str(), std::string(jointName(*joint)).c_str(),
               o.pty ? "pseudo-terminal " : "tcp://", server->address().c_str());

  const auto start = std::chrono::steady_clock::now();
  while (!signals.stopRequested()) {
    if (o.seconds > 0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >=
            o.seconds)
      break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  server->stop();
  printCounters(server->counters());
  return kExitOk;
}

}  // namespace romscope::app
