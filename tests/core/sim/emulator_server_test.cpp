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
#include "support/manual_clock.h"
#include "support/wait_until.h"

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

// true once the server thread has read the clock four times more: it reads it before and after
// each poll, so a whole turn of its loop (poll, read, act) has begun and ended since the call; it
// has seen the time set and the bytes written before it
bool seenBy(const test::ManualClock& clock) {
  const auto before = clock.reads();
  return test::waitUntil([&] { return clock.reads() >= before + 4; });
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

// The fault timers run on a test clock (EmulatorConfig::clock): time passes only when the test
// advances it, so the fault fires at the step the test chose however loaded the machine is.
TEST_CASE("tcp: the disconnect fault closes the connection; the next client is accepted") {
  test::ManualClock clock;
  sim::EmulatorConfig cfg = quiet();
  cfg.faults.disconnect_after_s = 0.3;
  cfg.clock = clock.reader();
  auto server = sim::EmulatorServer::startTcp(cfg, "127.0.0.1", 0);
  const int port = std::stoi(server->address().substr(server->address().rfind(':') + 1));
  auto tcp = ndi::openTcp("127.0.0.1", port);
  startTracking(*tcp);
  clock.advance(0.29);  // not yet: the link stays up
  CHECK(seenBy(clock));
  CHECK(ask(*tcp, "BX", "0801"));
  CHECK(server->counters().disconnects == 0);
  clock.advance(0.02);  // 0.31 s of tracking: the fault fires
  CHECK(test::waitUntil([&] { return server->counters().disconnects == 1; }));
  std::uint8_t buf[64];
  const auto r = tcp->read(buf, 1000);
  CHECK(r.status == ndi::IoResult::Status::Closed);
  // the device is still tracking; a client arriving later gets its own countdown (counted from
  // the drop, 0.4 s > 0.3 s would close the new link at once)
  clock.advance(0.4);
  CHECK(seenBy(clock));
  auto again = ndi::openTcp("127.0.0.1", port);
  const auto bx = ask(*again, "BX", "0801");
  REQUIRE(bx);
  CHECK(bx->type == ndi::ReplyFrame::Type::Binary);  // still tracking: the device never noticed
  CHECK(server->counters().disconnects == 1);
  clock.advance(0.31);  // the new link's own 0.3 s
  CHECK(test::waitUntil([&] { return server->counters().disconnects == 2; }));
  server->stop();
}

TEST_CASE("pty: the disconnect fault is a silent link for link_down_s, then it is back") {
  test::ManualClock clock;
  sim::EmulatorConfig cfg = quiet();
  cfg.faults.disconnect_after_s = 0.3;
  cfg.faults.link_down_s = 0.6;
  cfg.clock = clock.reader();
  auto server = sim::EmulatorServer::startPty(cfg);
  auto serial = ndi::openSerial(server->address());
  startTracking(*serial);
  clock.advance(0.31);
  CHECK(test::waitUntil([&] { return server->counters().disconnects == 1; }));
  CHECK_FALSE(ask(*serial, "BX", "0801", 150));  // silence
  clock.advance(0.5);                            // 0.5 of the 0.6 s down: still silent
  CHECK(seenBy(clock));
  serial->discardInput();
  CHECK_FALSE(ask(*serial, "BX", "0801", 150));
  clock.advance(0.2);  // past link_down_s: the link is back
  CHECK(seenBy(clock));
  serial->discardInput();
  const auto back = ask(*serial, "BX", "0801");  // still tracking: the device never noticed
  REQUIRE(back);
  CHECK(back->type == ndi::ReplyFrame::Type::Binary);
  CHECK(server->counters().disconnects == 1);
  server->stop();
}

TEST_CASE("stop() joins promptly with a client connected and mid-command") {
  test::ManualClock clock;
  sim::EmulatorConfig cfg = quiet();
  cfg.clock = clock.reader();
  auto server = sim::EmulatorServer::startTcp(cfg, "127.0.0.1", 0);
  const int port = std::stoi(server->address().substr(server->address().rfind(':') + 1));
  auto tcp = ndi::openTcp("127.0.0.1", port);
  const std::string half = "INIT:E3";
  CHECK(tcp->write(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(half.data()),
                                                 half.size()),
                   100)
            .ok());
  CHECK(seenBy(clock));  // the server holds the half command
  CHECK(stopSeconds(*server) < 0.2);
  server.reset();  // destructor after stop
  auto pty = sim::EmulatorServer::startPty(quiet());
  pty.reset();  // the destructor stops and joins
}
