// Tests core/sim/emulator_server.cpp: the emulator served on a real pseudo-terminal and on TCP
// loopback, reached through romscope's own transports; clients coming and going; the disconnect
// fault on both links; stop() joining promptly.
#include <chrono>
#include <string>
#include <thread>

#include <doctest/doctest.h>

#include "core/ndi/codec.h"
#include "core/ndi/rom_file.h"
#include "core/ndi/transport.h"
#include "core/sim/polaris_emulator.h"

using namespace romscope;
using namespace std::chrono_literals;

namespace {

using Clock = std::chrono::steady_clock;

// One command, one CRC-checked reply (nullopt on timeout or link loss).
std::optional<ndi::ReplyFrame> ask(ndi::Transport& t, std::string_view mnemonic,
                                   std::string_view params = "", int timeout_ms = 2000) {
  const std::string cmd = ndi::formatCommand(mnemonic, params);
  const auto w = t.write(
      std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(cmd.data()), cmd.size()),
      timeout_ms);
  if (!w.ok()) return std::nullopt;
  ndi::ReplyFramer framer;
  const auto until = Clock::now() + std::chrono::milliseconds(timeout_ms);
  std::uint8_t buf[4096];
  while (Clock::now() < until) {
    if (auto f = framer.next()) return f;
    const int left = static_cast<int>(
        std::chrono::duration_cast<std::chrono::milliseconds>(until - Clock::now()).count());
    const auto r = t.read(buf, std::max(left, 1));
    if (r.status == ndi::IoResult::Status::Closed || r.status == ndi::IoResult::Status::Error)
      return std::nullopt;
    if (r.ok()) framer.feed(std::span<const std::uint8_t>(buf, r.bytes));
  }
  return framer.next();
}

std::string text(ndi::Transport& t, std::string_view mnemonic, std::string_view params = "") {
  const auto f = ask(t, mnemonic, params);
  REQUIRE(f);
  REQUIRE(f->type == ndi::ReplyFrame::Type::Ascii);
  return f->text;
}

// INIT, a beacon tool (matches no carrier, keeps the illuminators on), TSTART
void startTracking(ndi::Transport& t) {
  REQUIRE(text(t, "INIT") == "OKAY");
  const auto handle = ndi::parsePhrq(text(t, "PHRQ", "*********1****"));
  REQUIRE(handle);
  const CarrierDefinition beacon{"beacon", {{0, 0, 0}, {310, 0, 0}, {90, 230, 0}}};
  for (const auto& chunk : ndi::pvwrChunks(*handle, ndi::makeRom(beacon, "beacon")))
    REQUIRE(text(t, "PVWR", chunk) == "OKAY");
  char hh[4];
  std::snprintf(hh, sizeof hh, "%02X", *handle);
  REQUIRE(text(t, "PINIT", hh) == "OKAY");
  REQUIRE(text(t, "PENA", std::string(hh) + "D") == "OKAY");
  REQUIRE(text(t, "TSTART") == "OKAY");
}

sim::EmulatorConfig quiet() {
  sim::EmulatorConfig cfg;
  cfg.phantom_rate_hz = 0;
  return cfg;
}

double stopSeconds(sim::EmulatorServer& server) {
  const auto t0 = Clock::now();
  server.stop();
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

TEST_CASE("pty: INIT round trip through openSerial; clients may close and reopen") {
  auto server = sim::EmulatorServer::startPty(quiet());
  REQUIRE(server->address().rfind("/dev/", 0) == 0);
  {
    auto serial = ndi::openSerial(server->address());
    CHECK(text(*serial, "INIT") == "OKAY");
    CHECK(text(*serial, "COMM", "50000") == "OKAY");
    CHECK(serial->setBaudRate(115200));  // a pty accepts and ignores it
    CHECK(ndi::parseVersion(text(*serial, "VER", "4")).freeze_tag == "Polaris Spectra Rev 007.000");
  }
  {
    auto again = ndi::openSerial(server->address());
    CHECK(text(*again, "INIT") == "OKAY");
    startTracking(*again);
    const auto bx = ask(*again, "BX", "1801");
    REQUIRE(bx);
    CHECK(bx->type == ndi::ReplyFrame::Type::Binary);
  }
  CHECK(server->counters().commands >= 10);
  CHECK(server->counters().frames_reported == 1);
  CHECK(stopSeconds(*server) < 0.2);
  server->stop();  // twice is fine
}

TEST_CASE("pty: replies leave at the emulated baud rate") {
  auto server = sim::EmulatorServer::startPty(quiet());
  auto serial = ndi::openSerial(server->address());
  auto timed = [&](std::string_view m, std::string_view p) {
    const auto t0 = Clock::now();
    const auto f = ask(*serial, m, p);
    REQUIRE(f);
    return std::make_pair(f->text.size() + 5,
                          std::chrono::duration<double>(Clock::now() - t0).count());
  };
  const auto [bytes_slow, slow] = timed("VER", "4");  // ~200 bytes at 9600 baud: ~0.2 s
  CHECK(bytes_slow > 150);
  CHECK(slow > 0.7 * (bytes_slow - 30) * 10 / 9600.0);
  REQUIRE(text(*serial, "COMM", "70000") == "OKAY");
  CHECK(serial->setBaudRate(1228739));
  const auto [bytes_fast, fast] = timed("VER", "4");
  CHECK(bytes_fast == bytes_slow);
  CHECK(fast < 0.05);
  server->stop();
}

TEST_CASE("tcp: port 0 picks a port; INIT round trip; the next client after a close") {
  auto server = sim::EmulatorServer::startTcp(quiet(), "127.0.0.1", 0);
  const std::string address = server->address();
  REQUIRE(address.rfind("127.0.0.1:", 0) == 0);
  const int port = std::stoi(address.substr(address.rfind(':') + 1));
  CHECK(port > 0);
  {
    auto tcp = ndi::openTcp("127.0.0.1", port);
    CHECK(text(*tcp, "INIT") == "OKAY");
    CHECK(text(*tcp, "BX", "0801") == "ERROR0C");
  }
  {
    auto tcp = ndi::openTcp("127.0.0.1", port);
    CHECK(text(*tcp, "INIT") == "OKAY");
  }
  CHECK(server->counters().commands == 3);
  CHECK(stopSeconds(*server) < 0.2);
}

TEST_CASE("tcp: the disconnect fault closes the connection; the next client is accepted") {
  sim::EmulatorConfig cfg = quiet();
  cfg.faults.disconnect_after_s = 0.3;
  auto server = sim::EmulatorServer::startTcp(cfg, "127.0.0.1", 0);
  const int port = std::stoi(server->address().substr(server->address().rfind(':') + 1));
  auto tcp = ndi::openTcp("127.0.0.1", port);
  startTracking(*tcp);
  CHECK(ask(*tcp, "BX", "0801"));
  std::this_thread::sleep_for(450ms);
  std::uint8_t buf[64];
  const auto r = tcp->read(buf, 1000);
  CHECK(r.status == ndi::IoResult::Status::Closed);
  CHECK(server->counters().disconnects == 1);
  // the device is still tracking; a client arriving later gets its own countdown
  std::this_thread::sleep_for(400ms);
  auto again = ndi::openTcp("127.0.0.1", port);
  CHECK(text(*again, "INIT") == "OKAY");
  CHECK(server->counters().disconnects == 1);
  server->stop();
}

TEST_CASE("pty: the disconnect fault is a silent link for link_down_s, then it is back") {
  sim::EmulatorConfig cfg = quiet();
  cfg.faults.disconnect_after_s = 0.3;
  cfg.faults.link_down_s = 0.6;
  auto server = sim::EmulatorServer::startPty(cfg);
  auto serial = ndi::openSerial(server->address());
  startTracking(*serial);
  const auto t0 = Clock::now();
  std::this_thread::sleep_for(400ms);
  CHECK(server->counters().disconnects == 1);
  CHECK_FALSE(ask(*serial, "BX", "0801", 150));  // silence
  std::this_thread::sleep_for(
      std::chrono::duration_cast<std::chrono::milliseconds>(t0 + 1100ms - Clock::now()));
  serial->discardInput();
  const auto back = ask(*serial, "BX", "0801");  // still tracking: the device never noticed
  REQUIRE(back);
  CHECK(back->type == ndi::ReplyFrame::Type::Binary);
  server->stop();
}

TEST_CASE("stop() joins promptly with a client connected and mid-command") {
  auto server = sim::EmulatorServer::startTcp(quiet(), "127.0.0.1", 0);
  const int port = std::stoi(server->address().substr(server->address().rfind(':') + 1));
  auto tcp = ndi::openTcp("127.0.0.1", port);
  const std::string half = "INIT:E3";
  CHECK(tcp->write(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(half.data()),
                                                 half.size()),
                   100)
            .ok());
  std::this_thread::sleep_for(20ms);
  CHECK(stopSeconds(*server) < 0.2);
  server.reset();  // destructor after stop
  auto pty = sim::EmulatorServer::startPty(quiet());
  pty.reset();  // the destructor stops and joins
}
