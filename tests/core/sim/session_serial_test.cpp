// The driver's serial-only paths (core/ndi/session.cpp) against the in-process emulator through a
// transport that behaves like a real serial line: a break resets the device, and bytes only get
// through when host and device use the same baud rate.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <thread>
#include <unistd.h>

#include <doctest/doctest.h>

#include "core/ndi/rom_file.h"
#include "core/ndi/session.h"
#include "core/sim/exam_model.h"
#include "core/sim/polaris_emulator.h"

using namespace romscope;

namespace {

// The line runs on an emulated clock of its own: every read moves it on by kReadStep_s, and a read
// that finds nothing steps it on until a reply is due or its timeout (in emulated time) is spent.
// Nothing waits for real time, so the driver's timeouts run out alike on any load.
class EmulatedSerialLine : public ndi::Transport {
 public:
  static constexpr double kReadStep_s = 0.001;
  EmulatedSerialLine(sim::PolarisEmulator* device, std::set<int> host_cannot)
      : device_(device), host_cannot_(std::move(host_cannot)) {}

  ndi::IoResult write(std::span<const std::uint8_t> bytes, int) override {
    // at mismatched rates the device sees garbage: nothing it can answer
    if (host_baud_ == device_->baudRate()) device_->receive(bytes, now_, &pending_);
    return {ndi::IoResult::Status::Ok, bytes.size(), {}};
  }
  ndi::IoResult read(std::span<std::uint8_t> buffer, int timeout_ms) override {
    const double until = now_ + timeout_ms / 1000.0;
    for (;;) {
      now_ += kReadStep_s;
      device_->advance(now_, &pending_);
      if (!pending_.empty()) {
        const std::size_t n = std::min(buffer.size(), pending_.size());
        std::copy_n(pending_.begin(), n, buffer.begin());
        pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(n));
        return {ndi::IoResult::Status::Ok, n, {}};
      }
      if (now_ >= until) return {ndi::IoResult::Status::Timeout, 0, {}};
    }
  }
  bool sendBreak() override {
    ++breaks;
    pending_.clear();
    device_->receiveBreak(now_, &pending_);
    return true;
  }
  bool setBaudRate(int baud) override {
    if (host_cannot_.count(baud)) return false;
    host_baud_ = baud;
    return true;
  }
  bool canBreak() const override { return true; }
  bool canChangeBaud() const override { return true; }
  void discardInput() override { pending_.clear(); }
  std::string describe() const override {
    return "emulated serial line at " + std::to_string(host_baud_);
  }
  int breaks = 0;

 private:
  sim::PolarisEmulator* device_;
  std::set<int> host_cannot_;
  std::vector<std::uint8_t> pending_;
  int host_baud_ = 9600;
  double now_ = 0;  // emulated seconds
};

}  // namespace

TEST_CASE("serial session: break → RESET → INIT, then COMM to the fastest rate, then tracking") {
  sim::PolarisEmulator device(sim::EmulatorConfig{});
  EmulatedSerialLine* line = nullptr;
  ndi::Session session({}, [&] {
    auto t = std::make_unique<EmulatedSerialLine>(&device, std::set<int>{});
    line = t.get();
    return t;
  });
  session.open();
  CHECK(line->breaks == 1);
  CHECK(session.log().front() == "reset by serial break");
  CHECK(session.baudRate() == 1228739);
  CHECK(device.baudRate() == 1228739);
  CHECK(device.tracking());
  TrackerFrame f;
  bool got = false;
  for (int i = 0; i < 200 && !got; ++i) got = session.poll(&f);
  CHECK(got);
  session.close();
  CHECK(device.baudRate() == 9600);  // COMM:00000 on close: the next session opens at 9600
  CHECK_FALSE(device.tracking());
}

TEST_CASE("serial session: when the host cannot follow the device to a rate, it falls back") {
  sim::PolarisEmulator device(sim::EmulatorConfig{});
  ndi::Session session({}, [&] {
    return std::make_unique<EmulatedSerialLine>(&device, std::set<int>{1228739, 921600});
  });
  session.open();
  CHECK(session.baudRate() == 230400);
  CHECK(device.baudRate() == 230400);
  bool fell_back = false;
  for (const auto& l : session.log())
    fell_back = fell_back || l.find("could not use 1228739") != std::string::npos;
  CHECK(fell_back);
}

TEST_CASE("serial session: the driver reads each tool's marker information (option 0x0002)") {
  const CarrierDefinition distal = ExamConfig::defaultDistalCarrier();
  const std::filesystem::path rom = std::filesystem::temp_directory_path() /
                                    ("romscope_h4_distal_" + std::to_string(::getpid()) + ".rom");
  {
    const std::vector<std::uint8_t> bytes = ndi::makeRom(distal, "distal");
    std::ofstream(rom, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()),
               static_cast<std::streamsize>(bytes.size()));
  }
  sim::PolarisEmulator device(sim::EmulatorConfig{});
  ndi::SessionConfig config;
  config.tool_roms = {rom};
  ndi::Session session(
      config, [&] { return std::make_unique<EmulatedSerialLine>(&device, std::set<int>{}); });
  session.open();
  TrackerFrame f;
  int checked = 0;
  // poll() is false until the device has a new frame (20 Hz here), so allow many polls
  for (int i = 0; i < 100000 && checked < 5; ++i) {
    if (!session.poll(&f) || f.tool_count < 1 || !f.tools[0].valid()) continue;
    const TrackedTool& t = f.tools[0];
    REQUIRE(t.has_marker_info);
    const TrackedTool& sent = device.lastFrame().tools[0];  // what the emulator reported
    for (int m = 0; m < kMaxToolMarkers; ++m) CHECK(t.markerInfo(m) == sent.markerInfo(m));
    int used = 0;
    for (int m = 0; m < kMaxToolMarkers; ++m) used += t.markerInfo(m) == kMarkerUsed ? 1 : 0;
    CHECK(used >= 3);
    CHECK(used <= static_cast<int>(distal.markers_mm.size()));
    ++checked;
  }
  CHECK(checked == 5);
  session.close();
  std::filesystem::remove(rom);
}
