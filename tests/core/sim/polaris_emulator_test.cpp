// Tests core/sim/polaris_emulator.cpp in-process (pure core: bytes in, bytes out, explicit time):
// the Combined API as docs/combined-api.md describes it, tools from uploaded .rom files, the frame
// counter, ground truth and the fault injection.
#include "core/sim/polaris_emulator.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <unistd.h>

#include <Eigen/Geometry>
#include <doctest/doctest.h>

#include "core/geometry/rotation.h"
#include "core/ndi/codec.h"
#include "core/ndi/crc.h"
#include "core/ndi/rom_file.h"

using namespace romscope;
using namespace romscope::sim;
namespace fs = std::filesystem;

namespace {

std::string str(const std::vector<std::uint8_t>& v) {
  return std::string(v.begin(), v.end());
}

// A host talking to the emulator at an explicit emulated time.
struct Host {
  PolarisEmulator emu;
  double t = 0;
  explicit Host(EmulatorConfig cfg = quietConfig()) : emu(std::move(cfg)) {}

  static EmulatorConfig quietConfig() {
    EmulatorConfig cfg;
    cfg.phantom_rate_hz = 0;
    return cfg;
  }
  // raw reply bytes to raw command bytes
  std::string raw(const std::string& bytes) {
    std::vector<std::uint8_t> out;
    emu.receive(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(bytes.data()),
                                              bytes.size()),
                t, &out);
    return str(out);
  }
  // one command in the CRC form, the reply through a ReplyFramer
  ndi::ReplyFrame ask(std::string_view mnemonic, std::string_view params = "",
                      ndi::CommandForm form = ndi::CommandForm::Crc) {
    const std::string r = raw(ndi::formatCommand(mnemonic, params, form));
    ndi::ReplyFramer framer;
    framer.feed(
        std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(r.data()), r.size()));
    auto frame = framer.next();
    REQUIRE(frame);
    CHECK(framer.buffered() == 0);
    return *frame;
  }
  std::string text(std::string_view mnemonic, std::string_view params = "") {
    const auto f = ask(mnemonic, params);
    REQUIRE(f.type == ndi::ReplyFrame::Type::Ascii);
    return f.text;
  }
  TrackerFrame bx(std::uint16_t options) {
    char p[8];
    std::snprintf(p, sizeof p, "%04X", options);
    const auto f = ask("BX", p);
    REQUIRE(f.type == ndi::ReplyFrame::Type::Binary);
    TrackerFrame frame;
    std::string error;
    REQUIRE_MESSAGE(ndi::parseBx(f.body, options, &frame, &error), error);
    return frame;
  }
  TrackerFrame tx(std::uint16_t options) {
    char p[8];
    std::snprintf(p, sizeof p, "%04X", options);
    TrackerFrame frame;
    std::string error;
    REQUIRE_MESSAGE(ndi::parseTx(text("TX", p), options, &frame, &error), error);
    return frame;
  }
  std::uint8_t loadTool(const CarrierDefinition& def) {
    const auto handle = ndi::parsePhrq(text("PHRQ", "*********1****"));
    REQUIRE(handle);
    for (const auto& chunk : ndi::pvwrChunks(*handle, ndi::makeRom(def, def.name)))
      REQUIRE(text("PVWR", chunk) == "OKAY");
    char hh[4];
    std::snprintf(hh, sizeof hh, "%02X", *handle);
    REQUIRE(text("PINIT", hh) == "OKAY");
    REQUIRE(text("PENA", std::string(hh) + "D") == "OKAY");
    return *handle;
  }
};

// a 3-marker tool that matches neither of the exam's carriers
const CarrierDefinition kBeacon{"beacon", {{0, 0, 0}, {310, 0, 0}, {90, 230, 0}}};

std::uint32_t frameNumber(Host& h) {
  const TrackerFrame f = h.bx(0x0001);
  REQUIRE(f.tool_count >= 1);
  return f.tools[0].frame;
}

}  // namespace

TEST_CASE("golden replies: INIT, bad CRC, unknown command, BX before TSTART") {
  Host h;
  CHECK(h.raw("INIT:E3A5\r") == "OKAYA896\r");
  CHECK(h.raw("INIT:0000\r") == "ERROR046802\r");
  CHECK(h.raw("INIT:\r") == "ERROR046802\r");  // ':' form without CRC
  CHECK(h.raw(ndi::formatCommand("FROB", "")) == "ERROR016BC2\r");
  CHECK(h.raw("!!!\r") == "ERROR016BC2\r");
  CHECK(h.raw("BX:080100EC\r") == "ERROR0C4E42\r");
  CHECK(h.raw("TX:0801C19B\r") == "ERROR0C4E42\r");
  CHECK(h.raw("\r") == "");  // an empty line is ignored
  CHECK(h.emu.counters().bad_crc == 2);
  CHECK(h.emu.counters().unknown == 2);
  CHECK(h.emu.counters().commands == 7);
}

TEST_CASE("both command forms get the same replies") {
  Host h;
  CHECK(h.raw("INIT \r") == "OKAYA896\r");
  CHECK(h.raw("INIT\r") == "OKAYA896\r");
  CHECK(h.raw("init:E3A5\r") == "ERROR04" + ndi::crcHex(ndi::crc16("ERROR04")) + "\r");
  CHECK(h.raw(ndi::formatCommand("VER", "4", ndi::CommandForm::Space)) ==
        h.raw(ndi::formatCommand("VER", "4")));
  CHECK(h.raw("beep 1\r") == "1D4C1\r");
  CHECK(h.raw("BEEP:18404\r") == "1D4C1\r");
  CHECK(h.raw("APIREV \r") == ndi::formatAsciiReply("G.001.005"));
}

TEST_CASE("commands before INIT, parameters and their errors") {
  Host h;
  CHECK(h.text("PHRQ", "*********1****") == "ERROR10");
  CHECK(h.text("TSTART") == "ERROR10");
  REQUIRE(h.text("INIT") == "OKAY");
  CHECK(h.text("BEEP", "0") == "ERROR23");
  CHECK(h.text("BEEP", "x") == "ERROR07");
  CHECK(h.text("IRATE", "3") == "ERROR23");
  CHECK(h.text("PINIT", "02") == "ERROR08");  // no such handle
  CHECK(h.text("PENA", "02Q") == "ERROR08");
  CHECK(h.text("TX", "08G1") == "ERROR07");
  CHECK(h.text("TSTART", "81") == "ERROR07");
  CHECK(h.text("GET", "No.Such.Thing") == "ERROR34");
  CHECK(h.text("GETINFO", "No.Such.Thing") == "ERROR34");
  CHECK(h.text("SET", "Device.Type=x") == "ERROR39");
  CHECK(h.text("SET", "Param.Tracking.Illuminator Rate=7") == "ERROR36");
  CHECK(h.text("SET", "Param.Tracking.Illuminator Rate=fast") == "ERROR35");
  CHECK(h.text("PVWR", "0200004E") == "ERROR07");
}

TEST_CASE("identification: VER, GET, GETINFO, SFLIST") {
  EmulatorConfig cfg = Host::quietConfig();
  cfg.serial_number = "P6-04321";
  Host h(cfg);
  const ndi::VersionInfo v = ndi::parseVersion(h.text("VER", "4"));
  CHECK(v.firmware == "Polaris Spectra Control Firmware");
  CHECK(v.serial == "P6-04321");
  CHECK(v.freeze_tag == "Polaris Spectra Rev 007.000");
  const std::string ver0 = h.text("VER", "0");
  CHECK(ver0.find("Freeze Tag: Polaris Spectra Rev 007.000\n") != std::string::npos);
  CHECK(ver0.back() == '\n');
  CHECK(h.text("VER", "5") == "007");
  CHECK(h.text("GETINFO", "Features.Firmware.Version")
            .rfind("Features.Firmware.Version=007.000;", 0) == 0);
  const auto get = ndi::parseGet(h.text("GET", "Param.Tracking.*"));
  REQUIRE(get.size() == 2);
  CHECK(get[0].first == "Param.Tracking.Illuminator Rate");
  CHECK(get[0].second == "0");  // 20 Hz, the Spectra default
  CHECK(ndi::parseGet(h.text("GET", "Device.*")).size() == 2);
  CHECK(h.text("SFLIST", "03") ==
        "15-240000-153200-095000+057200+039800+056946+024303+029773+999999+999999011");
}

TEST_CASE(
    "a .rom of the distal carrier is tracked as a transform; the proximal markers as strays") {
  Host h;
  REQUIRE(h.text("INIT") == "OKAY");
  const ExamConfig exam;  // the emulator's default subject
  const std::uint8_t handle = h.loadTool(exam.distal);
  CHECK((handle == 0x01 || handle == 0x02));
  const auto phsr = ndi::parsePhsr(h.text("PHSR", "00"));
  REQUIRE(phsr);
  REQUIRE(phsr->size() == 1);
  CHECK((*phsr)[0].handle == handle);
  CHECK((*phsr)[0].status == 0x31);
  REQUIRE(h.text("TSTART") == "OKAY");
  for (double at : {0.5, 1.0, 4.0, 9.0}) {
    h.t = at;
    const TrackerFrame f = h.bx(0x1801);
    const SimFrame& sim = h.emu.lastSimFrame();
    REQUIRE(f.tool_count == 1);
    const TrackedTool& tool = f.tools[0];
    CHECK(tool.handle == handle);
    REQUIRE(tool.valid());
    CHECK(tool.port_status == 0x31);
    CHECK(tool.error_mm < 0.5);
    const Eigen::Matrix3d R = Eigen::Quaterniond(tool.q[0], tool.q[1], tool.q[2], tool.q[3])
                                  .normalized()
                                  .toRotationMatrix();
    CHECK(rotationAngleBetween(R, sim.carrier_rotation[kDistalCarrier]) * kDegPerRad < 1.0);
    const Eigen::Vector3d t(tool.t_mm[0], tool.t_mm[1], tool.t_mm[2]);
    CHECK((t - sim.carrier_translation[kDistalCarrier]).norm() < 1.5);
    // the proximal carrier's markers, and only those, are the strays
    int visible = 0;
    for (int i = 0; i < sim.carrier_count[kProximalCarrier]; ++i)
      visible += sim.carrier_visible[kProximalCarrier][static_cast<std::size_t>(i)] ? 1 : 0;
    REQUIRE(f.stray_count == visible);
    for (int s = 0; s < f.stray_count; ++s) {
      const StrayMarker& m = f.strays[static_cast<std::size_t>(s)];
      CHECK_FALSE(m.out_of_volume);
      double nearest = 1e9;
      for (int i = 0; i < sim.carrier_count[kProximalCarrier]; ++i)
        nearest =
            std::min(nearest, (sim.carrier_markers[kProximalCarrier][static_cast<std::size_t>(i)] -
                               Eigen::Vector3d(m.x_mm, m.y_mm, m.z_mm))
                                  .norm());
      CHECK(nearest < 0.01);
    }
    // TX reports the same frame
    const TrackerFrame ft = h.tx(0x1801);
    REQUIRE(ft.tool_count == 1);
    CHECK(ft.tools[0].frame == tool.frame);
    CHECK(std::abs(ft.tools[0].t_mm[0] - tool.t_mm[0]) < 0.01);
    CHECK(ft.stray_count == f.stray_count);
  }
  CHECK(h.emu.lastTruthClinicalDeg() == h.emu.lastSimFrame().truth_clinical_deg);
}

TEST_CASE("tools: no enabled tool → no strays; unknown geometry → MISSING; errors of PINIT") {
  Host h;
  REQUIRE(h.text("INIT") == "OKAY");
  REQUIRE(h.text("TSTART") == "OKAY");
  h.t = 1;
  TrackerFrame f = h.bx(0x1801);
  CHECK(f.tool_count == 0);
  CHECK(f.stray_count == 0);  // the illuminators fire only with a tool loaded
  REQUIRE(h.text("TSTOP") == "OKAY");
  CHECK(h.text("PHSR", "00") == "00");

  const std::uint8_t beacon = h.loadTool(kBeacon);
  REQUIRE(h.text("TSTART") == "OKAY");
  h.t = 2;
  f = h.bx(0x1801);
  REQUIRE(f.tool_count == 1);
  CHECK(f.tools[0].handle == beacon);
  CHECK(f.tools[0].status == 0x02);
  CHECK(f.stray_count == 8);  // both carriers' markers
  REQUIRE(h.text("TSTOP") == "OKAY");

  const auto empty = ndi::parsePhrq(h.text("PHRQ", "*********1****"));
  REQUIRE(empty);
  char hh[4];
  std::snprintf(hh, sizeof hh, "%02X", *empty);
  CHECK(h.text("PINIT", hh) == "ERROR13");  // nothing uploaded
  CHECK(h.text("PENA", std::string(hh) + "D") == "ERROR0E");
  std::vector<std::uint8_t> junk(752, 0x5A);
  for (const auto& chunk : ndi::pvwrChunks(*empty, junk)) REQUIRE(h.text("PVWR", chunk) == "OKAY");
  CHECK(h.text("PINIT", hh) == "ERROR40");
  CHECK(h.text("PHF", hh) == "OKAY");
  CHECK(h.text("PHF", hh) == "ERROR08");
  // out of handles
  int got = 1;  // the beacon
  for (;;) {
    const std::string r = h.text("PHRQ", "*********1****");
    if (r == "ERROR2D") break;
    REQUIRE(ndi::parsePhrq(r));
    REQUIRE(++got <= kMaxTools);
  }
  CHECK(got == kMaxTools);
  // INIT frees them all
  REQUIRE(h.text("INIT") == "OKAY");
  CHECK(h.text("PHSR", "00") == "00");
}

TEST_CASE("frame counter: 60 Hz ticks in emulated time, repeats within a frame") {
  Host h;
  REQUIRE(h.text("INIT") == "OKAY");
  h.loadTool(kBeacon);
  REQUIRE(h.text("SET", "Param.Tracking.Illuminator Rate=2") == "OKAY");
  CHECK(ndi::parseGet(h.text("GET", "Param.Tracking.Illuminator Rate"))[0].second == "2");
  h.t = 10;
  REQUIRE(h.text("TSTART", "80") == "OKAY");
  CHECK(frameNumber(h) == 0);
  h.t = 10.005;
  CHECK(frameNumber(h) == 0);  // polled twice within one frame: the same frame again
  h.t = 11.0;
  const std::uint32_t one_second = frameNumber(h);
  CHECK(one_second == 60);
  h.t = 11.004;
  CHECK(frameNumber(h) == one_second);
  h.t = 13.0;
  CHECK(frameNumber(h) == 180);

  SUBCASE("the counter runs on outside tracking; TSTART:80 zeroes it") {
    REQUIRE(h.text("TSTOP") == "OKAY");
    h.t = 20;
    REQUIRE(h.text("TSTART") == "OKAY");
    CHECK(frameNumber(h) == 600);  // 7 s stopped: 420 ticks more
    h.t = 20.5;
    CHECK(frameNumber(h) == 630);
    REQUIRE(h.text("TSTART", "80") == "OKAY");
    CHECK(frameNumber(h) == 0);
  }
  SUBCASE("IRATE changes the frame rate, not the 60 Hz count; the count is kept") {
    REQUIRE(h.text("IRATE", "0") == "OKAY");  // 20 Hz: steps of 3
    h.t = 14.0;
    CHECK(frameNumber(h) == 240);
    h.t = 14.06;
    CHECK(frameNumber(h) == 243);
    REQUIRE(h.text("IRATE", "1") == "OKAY");  // 30 Hz: steps of 2
    h.t = 15.06;
    CHECK(frameNumber(h) == 303);
    h.t = 15.1;
    CHECK(frameNumber(h) == 305);
  }
}

TEST_CASE("COMM, RESET and break") {
  Host h;
  CHECK(h.emu.baudRate() == 9600);
  CHECK(h.raw("COMM:500000048\r") == "OKAYA896\r");
  CHECK(h.emu.baudRate() == 115200);
  CHECK(h.text("COMM", "A0000") == "OKAY");
  CHECK(h.emu.baudRate() == 230400);
  CHECK(h.text("COMM", "Z0000") == "ERROR06");
  CHECK(h.text("COMM", "50300") == "ERROR06");
  CHECK(h.text("COMM", "5000") == "ERROR07");
  CHECK(h.emu.baudRate() == 230400);
  REQUIRE(h.text("INIT") == "OKAY");
  h.loadTool(kBeacon);
  REQUIRE(h.text("TSTART") == "OKAY");
  CHECK(h.emu.tracking());

  for (const char* cmd : {"RESET\r", "RESET 0\r", "RESET 1\r", "break"}) {
    CAPTURE(cmd);
    if (std::string(cmd) == "break") {
      std::vector<std::uint8_t> out;
      h.emu.receiveBreak(h.t, &out);
      CHECK(str(out) == "RESETBE6F\r");
    } else {
      CHECK(h.raw(cmd) == "RESETBE6F\r");
    }
    CHECK(h.emu.baudRate() == 9600);
    CHECK_FALSE(h.emu.tracking());
    CHECK(h.text("PHSR", "00") == "ERROR10");  // INIT needed again, and the tools are gone
    REQUIRE(h.text("INIT") == "OKAY");
    CHECK(h.text("PHSR", "00") == "00");
    REQUIRE(h.text("COMM", "50000") == "OKAY");
  }
  CHECK(h.text("RESET", "2") == "ERROR07");
}

TEST_CASE("ground truth CSV: one row per reported frame") {
  const fs::path path =
      fs::temp_directory_path() / ("romscope_emu_truth_" + std::to_string(::getpid()) + ".csv");
  EmulatorConfig cfg = Host::quietConfig();
  cfg.truth_csv = path.string();
  {
    Host h(cfg);
    REQUIRE(h.text("INIT") == "OKAY");
    h.loadTool(kBeacon);
    REQUIRE(h.text("SET", "Param.Tracking.Illuminator Rate=2") == "OKAY");
    REQUIRE(h.text("TSTART", "80") == "OKAY");
    for (int k = 0; k < 10; ++k) {
      h.t = 0.1 * k;
      h.bx(0x1801);
      h.bx(0x1801);  // the same frame again: no new row
    }
  }
  std::ifstream in(path);
  std::string header, line;
  std::getline(in, header);
  CHECK(header ==
        "frame,time_s,flexion_extension_deg,varus_valgus_deg,pronation_supination_deg,"
        "r11,r12,r13,r21,r22,r23,r31,r32,r33");
  int rows = 0;
  while (std::getline(in, line)) {
    ++rows;
    CHECK(std::count(line.begin(), line.end(), ',') == 13);
  }
  CHECK(rows == 10);
  fs::remove(path);
}

TEST_CASE("corrupted replies fail their CRC at the framer at the configured rate") {
  EmulatorConfig cfg = Host::quietConfig();
  cfg.faults.corrupt_reply_probability = 0.2;
  Host h(cfg);
  // INIT etc. may be corrupted too: send them until they pass
  auto until_ok = [&](std::string_view m, std::string_view p) {
    for (int k = 0; k < 50; ++k) {
      const std::string r = h.raw(ndi::formatCommand(m, p));
      if (r == ndi::formatAsciiReply("OKAY")) return;
    }
    FAIL("no clean OKAY");
  };
  until_ok("INIT", "");
  // a PHRQ whose reply was corrupted still took a handle: use the first one read cleanly
  std::optional<std::uint8_t> handle;
  for (int k = 0; k < 5 && !handle; ++k) {
    const std::string r = h.raw(ndi::formatCommand("PHRQ", "*********1****"));
    ndi::ReplyFramer framer;
    framer.feed(
        std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(r.data()), r.size()));
    if (auto f = framer.next()) handle = ndi::parsePhrq(f->text);
  }
  REQUIRE(handle);
  char hh[4];
  std::snprintf(hh, sizeof hh, "%02X", *handle);
  for (const auto& chunk : ndi::pvwrChunks(*handle, ndi::makeRom(kBeacon, "b")))
    until_ok("PVWR", chunk);
  until_ok("PINIT", hh);
  until_ok("PENA", std::string(hh) + "D");
  until_ok("TSTART", "");
  const auto before = h.emu.counters().corrupted;
  const int n = 2000;
  ndi::ReplyFramer framer;
  for (int k = 0; k < n; ++k) {
    h.t += 1.0 / 60;
    const std::string r = h.raw(ndi::formatCommand(k % 2 ? "TX" : "BX", "1801"));
    framer.feed(
        std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(r.data()), r.size()));
  }
  int good = 0;
  while (framer.next()) ++good;
  const auto corrupted = h.emu.counters().corrupted - before;
  CHECK(framer.counters().crc_errors == corrupted);
  CHECK(good + corrupted == n);
  CHECK(corrupted > 0.16 * n);
  CHECK(corrupted < 0.24 * n);
}

TEST_CASE("line noise, stalls and the disconnect fault") {
  SUBCASE("line noise comes before replies, which mostly survive it") {
    EmulatorConfig cfg = Host::quietConfig();
    cfg.faults.line_noise_probability = 0.3;
    Host h(cfg);
    std::string all;
    const int n = 1000;
    for (int k = 0; k < n; ++k) all += h.raw("BEEP:18404\r");
    const auto bursts = h.emu.counters().noise_bursts;
    CHECK(bursts > 0.25 * n);
    CHECK(bursts < 0.35 * n);
    CHECK(all.size() > 6u * n);
    ndi::ReplyFramer framer;
    framer.feed(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(all.data()),
                                              all.size()));
    int good = 0;
    while (auto f = framer.next()) good += f->text == "1" ? 1 : 0;
    CHECK(good >= n - static_cast<int>(bursts));
    CHECK(good <= n);
  }
  SUBCASE("a stalled reply comes later, and later replies wait behind it") {
    EmulatorConfig cfg = Host::quietConfig();
    cfg.faults.stall_probability = 1.0;
    cfg.faults.stall_ms = 200;
    Host h(cfg);
    h.t = 1.0;
    CHECK(h.raw("INIT:E3A5\r").empty());
    CHECK(h.emu.nextReleaseTime() == doctest::Approx(1.2));
    std::vector<std::uint8_t> out;
    h.emu.advance(1.1, &out);
    CHECK(out.empty());
    h.emu.advance(1.2, &out);
    CHECK(str(out) == "OKAYA896\r");
    CHECK(h.emu.counters().stalls == 1);
    CHECK(std::isinf(h.emu.nextReleaseTime()));
  }
  SUBCASE("disconnect_after_s counts from TSTART and re-arms after the drop") {
    EmulatorConfig cfg = Host::quietConfig();
    cfg.faults.disconnect_after_s = 1.0;
    Host h(cfg);
    REQUIRE(h.text("INIT") == "OKAY");
    h.t = 5;
    CHECK_FALSE(h.emu.wantsDisconnect(10));  // not tracking
    REQUIRE(h.text("TSTART") == "OKAY");
    CHECK_FALSE(h.emu.wantsDisconnect(5.5));
    CHECK(h.emu.wantsDisconnect(6.0));
    h.emu.linkDropped(6.0, 0.5);
    CHECK(h.emu.counters().disconnects == 1);
    CHECK_FALSE(h.emu.wantsDisconnect(7.0));
    CHECK(h.emu.wantsDisconnect(7.5));
  }
}

TEST_CASE("the exam repeats when it ends") {
  Host h;
  REQUIRE(h.text("INIT") == "OKAY");
  h.loadTool(ExamConfig::defaultDistalCarrier());
  REQUIRE(h.text("TSTART") == "OKAY");
  const double duration = ExamSimulator(ExamConfig{}).duration_s();
  h.t = 1.5 * duration;
  const TrackerFrame f = h.bx(0x0001);
  REQUIRE(f.tool_count == 1);
  CHECK(f.tools[0].valid());
  CHECK(h.emu.lastSimFrame().time_s < 0.6 * duration);
  CHECK(h.emu.lastSimFrame().time_s > 0.4 * duration);
}

TEST_CASE("systematic distortion moves every marker by a smooth field of about its amplitude") {
  EmulatorConfig cfg = Host::quietConfig();
  cfg.systematic_distortion_mm = 2.0;
  Host h(cfg);
  REQUIRE(h.text("INIT") == "OKAY");
  h.loadTool(kBeacon);
  REQUIRE(h.text("TSTART") == "OKAY");
  for (double at : {0.5, 3.0}) {
    h.t = at;
    const TrackerFrame f = h.bx(0x1801);
    const SimFrame& sim = h.emu.lastSimFrame();
    REQUIRE(f.stray_count == 8);
    std::vector<Eigen::Vector3d> shifts;
    for (int s = 0; s < f.stray_count; ++s) {
      const StrayMarker& m = f.strays[static_cast<std::size_t>(s)];
      const Eigen::Vector3d p(m.x_mm, m.y_mm, m.z_mm);
      Eigen::Vector3d best = Eigen::Vector3d::Constant(1e9);
      for (int c = 0; c < 2; ++c)
        for (int i = 0; i < sim.carrier_count[static_cast<std::size_t>(c)]; ++i) {
          const Eigen::Vector3d d =
              p - sim.carrier_markers[static_cast<std::size_t>(c)][static_cast<std::size_t>(i)];
          if (d.norm() < best.norm()) best = d;
        }
      CHECK(best.norm() > 0.05);
      CHECK(best.norm() < 3.0);
      shifts.push_back(best);
    }
    // smooth: markers a few cm apart are displaced almost alike
    for (const auto& d : shifts) CHECK((d - shifts[0]).norm() < 0.5);
  }
}

TEST_CASE("without repeat_exam the last pose holds") {
  EmulatorConfig cfg = Host::quietConfig();
  cfg.repeat_exam = false;
  Host h(cfg);
  REQUIRE(h.text("INIT") == "OKAY");
  h.loadTool(kBeacon);
  REQUIRE(h.text("TSTART") == "OKAY");
  const double duration = ExamSimulator(ExamConfig{}).duration_s();
  h.t = 2 * duration;
  h.bx(0x0001);
  CHECK(h.emu.lastSimFrame().time_s == doctest::Approx(duration).epsilon(0.01));
}

TEST_CASE("the measurement volume is the emulator's Spectra pyramid") {
  using romscope::sim::inMeasurementVolume;
  CHECK(inMeasurementVolume(Eigen::Vector3d(0, 0, -1500)));
  CHECK(inMeasurementVolume(Eigen::Vector3d(0.32 * 1500 - 1, 0.28 * 1500 - 1, -1500)));
  CHECK_FALSE(inMeasurementVolume(Eigen::Vector3d(0.32 * 1500 + 1, 0, -1500)));
  CHECK_FALSE(inMeasurementVolume(Eigen::Vector3d(0, 0.28 * 1500 + 1, -1500)));
  CHECK_FALSE(inMeasurementVolume(Eigen::Vector3d(0, 0, -900)));   // too near
  CHECK_FALSE(inMeasurementVolume(Eigen::Vector3d(0, 0, -2500)));  // too far
  CHECK_FALSE(inMeasurementVolume(Eigen::Vector3d(0, 0, 1500)));   // behind the tracker
}
