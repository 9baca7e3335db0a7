// Transports: a pseudo-terminal pair (fdTransport on the master ↔ openSerial on the slave), TCP
// on the loopback, and the COMM baud-code table. Timings are behaviour checks with generous
// slack, not benchmarks.
#include "core/ndi/transport.h"

#include <algorithm>
#include <arpa/inet.h>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <fcntl.h>
#include <filesystem>
#include <functional>
#include <netinet/in.h>
#include <poll.h>
#include <span>
#include <stdexcept>
#include <string>
#include <sys/socket.h>
#include <sys/wait.h>
#include <termios.h>
#include <thread>
#include <unistd.h>
#include <utility>
#include <vector>

#include <doctest/doctest.h>

#include "core/error/error.h"
#include "support/error_of.h"
#include "support/wait_until.h"

namespace ndi = romscope::ndi;
using Status = ndi::IoResult::Status;
using Clock = std::chrono::steady_clock;
using romscope::Error;
using romscope::test::errorOf;  // a transport that cannot open throws a device Error

namespace {

std::vector<std::uint8_t> bytesOf(const std::string& s) {
  return {s.begin(), s.end()};
}

// Every byte value, repeated: catches any translation (CR/LF, XON/XOFF, ^C, 0x00, 0xFF).
std::vector<std::uint8_t> pattern(std::size_t n, unsigned seed = 0) {
  std::vector<std::uint8_t> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = static_cast<std::uint8_t>((i * 7 + seed + i / 256));
  return v;
}

// Reads until n bytes came or a read does not return Ok.
std::vector<std::uint8_t> readExactly(ndi::Transport& t, std::size_t n, int timeout_ms = 3000) {
  std::vector<std::uint8_t> out;
  std::vector<std::uint8_t> buf(4096);
  while (out.size() < n) {
    const std::size_t want = std::min(buf.size(), n - out.size());
    const auto r = t.read(std::span(buf.data(), want), timeout_ms);
    if (!r.ok()) break;
    out.insert(out.end(), buf.begin(), buf.begin() + static_cast<std::ptrdiff_t>(r.bytes));
  }
  return out;
}

long msSince(Clock::time_point t0) {
  return static_cast<long>(
      std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - t0).count());
}

// The device side of a pty as a transport; the PseudoTerminal keeps the path (and the hold fd).
std::unique_ptr<ndi::Transport> masterOf(ndi::PseudoTerminal& pty) {
  return ndi::fdTransport(std::exchange(pty.master_fd, -1), "pty master " + pty.slave_path);
}

// A listening TCP socket on the loopback, port chosen by the kernel.
struct Listener {
  int fd = -1;
  int port = 0;
  explicit Listener(int family = AF_INET, int backlog = 4) {
    fd = ::socket(family, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (fd < 0) return;
    sockaddr_storage ss{};
    socklen_t len = 0;
    if (family == AF_INET) {
      auto* a = reinterpret_cast<sockaddr_in*>(&ss);
      a->sin_family = AF_INET;
      a->sin_addr.s_addr = htonl(INADDR_LOOPBACK);
      len = sizeof *a;
    } else {
      auto* a = reinterpret_cast<sockaddr_in6*>(&ss);
      a->sin6_family = AF_INET6;
      a->sin6_addr = in6addr_loopback;
      len = sizeof *a;
    }
    if (::bind(fd, reinterpret_cast<sockaddr*>(&ss), len) != 0 || ::listen(fd, backlog) != 0) {
      ::close(fd);
      fd = -1;
      return;
    }
    len = sizeof ss;
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&ss), &len);
    port = family == AF_INET ? ntohs(reinterpret_cast<sockaddr_in*>(&ss)->sin_port)
                             : ntohs(reinterpret_cast<sockaddr_in6*>(&ss)->sin6_port);
  }
  ~Listener() {
    if (fd >= 0) ::close(fd);
  }
  int accept() const { return ::accept4(fd, nullptr, nullptr, SOCK_CLOEXEC); }
};

}  // namespace

TEST_SUITE("transport") {
  TEST_CASE("transport: COMM baud codes round trip (docs/combined-api.md §1.3)") {
    const std::vector<std::pair<char, int>> table{{'0', 9600},   {'1', 14400},   {'2', 19200},
                                                  {'3', 38400},  {'4', 57600},   {'5', 115200},
                                                  {'6', 921600}, {'7', 1228739}, {'A', 230400}};
    for (const auto& entry : table) {
      const char code = entry.first;  // not a structured binding: clang 14 cannot capture those
      const int baud = entry.second;
      CAPTURE(code);
      CHECK(ndi::commBaudCode(baud) == code);
      CHECK(ndi::commBaudRate(code) == baud);
      CHECK(ndi::commBaudRate(ndi::commBaudCode(baud)) == baud);
    }
    CHECK(ndi::commBaudCode(4800) == 0);
    CHECK(ndi::commBaudCode(0) == 0);
    CHECK(ndi::commBaudRate('8') == 0);
    CHECK(ndi::commBaudRate('B') == 0);
    CHECK(ndi::commBaudRate(0) == 0);
  }

  TEST_CASE("transport: pseudo-terminal pair, move semantics") {
    ndi::PseudoTerminal a = ndi::openPseudoTerminal();
    REQUIRE(a.master_fd >= 0);
    CHECK(a.slave_path.rfind("/dev/pts/", 0) == 0);
    const int fd = a.master_fd;
    ndi::PseudoTerminal b(std::move(a));
    CHECK(a.master_fd == -1);
    CHECK(b.master_fd == fd);
    ndi::PseudoTerminal c;
    c = std::move(b);
    CHECK(b.master_fd == -1);
    CHECK(c.master_fd == fd);
    CHECK(::fcntl(fd, F_GETFD) >= 0);  // still open, owned by c
  }

  TEST_CASE("transport: the pty's client side is raw before any client configures it") {
    ndi::PseudoTerminal pty = ndi::openPseudoTerminal();
    const int s = ::open(pty.slave_path.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC);
    REQUIRE(s >= 0);
    termios t{};
    REQUIRE(::tcgetattr(s, &t) == 0);
    CHECK((t.c_lflag & (ECHO | ICANON | ISIG | IEXTEN)) == 0);
    CHECK((t.c_iflag & (ICRNL | INLCR | IGNCR | IXON | ISTRIP)) == 0);
    CHECK((t.c_oflag & OPOST) == 0);
    CHECK((t.c_cflag & CSIZE) == CS8);
    ::close(s);
  }

  TEST_CASE("transport: bytes flow both ways through a pty, unaltered") {
    ndi::PseudoTerminal pty = ndi::openPseudoTerminal();
    auto serial = ndi::openSerial(pty.slave_path);
    auto device = masterOf(pty);
    CHECK(serial->describe() == pty.slave_path + " at 9600 baud");

    const auto cmd = bytesOf("INIT:E3A5\r");
    REQUIRE(serial->write(cmd, 1000).ok());
    CHECK(readExactly(*device, cmd.size()) == cmd);

    const auto reply = bytesOf("OKAYA896\r");
    REQUIRE(device->write(reply, 1000).ok());
    CHECK(readExactly(*serial, reply.size()) == reply);

    const auto all = pattern(512);  // each byte value at least twice
    auto w = serial->write(all, 1000);
    REQUIRE(w.ok());
    CHECK(w.bytes == all.size());
    CHECK(readExactly(*device, all.size()) == all);
    REQUIRE(device->write(all, 1000).ok());
    CHECK(readExactly(*serial, all.size()) == all);

    // An empty read or write is a no-op.
    std::vector<std::uint8_t> none;
    CHECK(serial->read(std::span(none.data(), 0), 1000).ok());
    CHECK(serial->write({}, 1000).ok());
  }

  TEST_CASE("transport: 64 KiB each way through a pty, in chunks") {
    ndi::PseudoTerminal pty = ndi::openPseudoTerminal();
    auto serial = ndi::openSerial(pty.slave_path);
    auto device = masterOf(pty);
    constexpr std::size_t kSize = 64 * 1024;
    constexpr std::size_t kChunk = 1000;  // not a power of two, so chunks straddle buffers

    for (int direction = 0; direction < 2; ++direction) {
      CAPTURE(direction);
      ndi::Transport& from = direction == 0 ? *device : *serial;
      ndi::Transport& to = direction == 0 ? *serial : *device;
      const auto data = pattern(kSize, static_cast<unsigned>(direction));
      std::atomic<bool> writer_ok{true};
      // The pty holds only a few KiB, so the writer must run while the reader drains it.
      std::thread writer([&] {
        for (std::size_t off = 0; off < kSize; off += kChunk) {
          const std::size_t n = std::min(kChunk, kSize - off);
          if (!from.write(std::span(data.data() + off, n), 5000).ok()) {
            writer_ok = false;
            return;
          }
        }
      });
      const auto got = readExactly(to, kSize, 5000);
      writer.join();
      CHECK(writer_ok.load());
      REQUIRE(got.size() == kSize);
      CHECK(got == data);
    }
  }

  TEST_CASE("transport: read timeouts come back as Timeout in about the time asked") {
    ndi::PseudoTerminal pty = ndi::openPseudoTerminal();
    auto serial = ndi::openSerial(pty.slave_path);
    auto device = masterOf(pty);
    std::vector<std::uint8_t> buf(64);

    auto t0 = Clock::now();
    auto r = serial->read(buf, 150);
    long ms = msSince(t0);
    CHECK(r.status == Status::Timeout);
    CHECK(r.bytes == 0);
    CHECK(ms >= 140);
    CHECK(ms < 150 + 1000);

    t0 = Clock::now();
    r = device->read(buf, 150);
    ms = msSince(t0);
    CHECK(r.status == Status::Timeout);
    CHECK(ms >= 140);
    CHECK(ms < 150 + 1000);

    t0 = Clock::now();
    r = serial->read(buf, 0);  // look once, no wait
    CHECK(r.status == Status::Timeout);
    CHECK(msSince(t0) < 100);

    // Data that is already there comes back at once even with a long timeout.
    REQUIRE(device->write(bytesOf("x"), 1000).ok());
    t0 = Clock::now();
    r = serial->read(buf, 5000);
    CHECK(r.ok());
    CHECK(r.bytes == 1);
    CHECK(msSince(t0) < 1000);
  }

  TEST_CASE("transport: a write with no reader times out and says how much went out") {
    ndi::PseudoTerminal pty = ndi::openPseudoTerminal();
    auto serial = ndi::openSerial(pty.slave_path);
    auto device = masterOf(pty);
    const auto big = pattern(4 * 1024 * 1024);
    const auto t0 = Clock::now();
    const auto w = device->write(big, 200);
    const long ms = msSince(t0);
    CHECK(w.status == Status::Timeout);
    CHECK(w.bytes > 0);
    CHECK(w.bytes < big.size());
    CHECK(ms >= 190);
    CHECK(ms < 200 + 1000);
    MESSAGE("a pty took " << w.bytes << " bytes before it was full");
    // What went out is intact and in order.
    CHECK(readExactly(*serial, w.bytes, 1000) ==
          std::vector(big.begin(), big.begin() + static_cast<std::ptrdiff_t>(w.bytes)));
  }

  TEST_CASE("transport: closing the master makes the serial side read Closed, not hang") {
    ndi::PseudoTerminal pty = ndi::openPseudoTerminal();
    auto serial = ndi::openSerial(pty.slave_path);
    auto device = masterOf(pty);

    ndi::IoResult r;
    long ms = 0;
    std::atomic<bool> reading{false};
    std::thread reader([&] {
      std::vector<std::uint8_t> buf(64);
      const auto t0 = Clock::now();
      reading = true;
      r = serial->read(buf, 5000);
      ms = msSince(t0);
    });
    // whether the close comes before or during the read, the read must say Closed
    REQUIRE(romscope::test::waitUntil([&] { return reading.load(); }));
    device.reset();  // closes the master fd
    reader.join();
    CHECK(r.status == Status::Closed);
    CHECK(ms < 4000);

    // Afterwards it stays Closed, at once, for reads and writes.
    std::vector<std::uint8_t> buf(64);
    const auto t0 = Clock::now();
    CHECK(serial->read(buf, 2000).status == Status::Closed);
    CHECK(serial->write(bytesOf("INIT:E3A5\r"), 2000).status == Status::Closed);
    CHECK(msSince(t0) < 1000);
  }

  TEST_CASE("transport: pty master before, during and after a client (plain and held)") {
    std::vector<std::uint8_t> buf(64);
    SUBCASE("plain: Timeout before the first client, Closed once it has gone, fine again") {
      ndi::PseudoTerminal pty = ndi::openPseudoTerminal(false);
      auto device = masterOf(pty);
      CHECK(device->read(buf, 50).status == Status::Timeout);
      {
        auto serial = ndi::openSerial(pty.slave_path);
        CHECK(device->read(buf, 50).status == Status::Timeout);
      }
      const auto t0 = Clock::now();
      CHECK(device->read(buf, 2000).status == Status::Closed);
      CHECK(msSince(t0) < 1000);
      auto again = ndi::openSerial(pty.slave_path);
      CHECK(device->read(buf, 50).status == Status::Timeout);
      REQUIRE(again->write(bytesOf("VER:065EE\r"), 1000).ok());
      CHECK(readExactly(*device, 10) == bytesOf("VER:065EE\r"));
    }
    SUBCASE("held: clients come and go, the master only ever times out") {
      ndi::PseudoTerminal pty = ndi::openPseudoTerminal(true);
      CHECK(pty.slave_hold_fd >= 0);
      auto device = masterOf(pty);
      for (int round = 0; round < 3; ++round) {
        CAPTURE(round);
        auto serial = ndi::openSerial(pty.slave_path);
        REQUIRE(serial->write(bytesOf("INIT:E3A5\r"), 1000).ok());
        CHECK(readExactly(*device, 10) == bytesOf("INIT:E3A5\r"));
        REQUIRE(device->write(bytesOf("OKAYA896\r"), 1000).ok());
        CHECK(readExactly(*serial, 9) == bytesOf("OKAYA896\r"));
        serial.reset();
        CHECK(device->read(buf, 50).status == Status::Timeout);
      }
    }
  }

  TEST_CASE("transport: baud rates on a pty are accepted and change nothing") {
    ndi::PseudoTerminal pty = ndi::openPseudoTerminal();
    auto serial = ndi::openSerial(pty.slave_path);
    auto device = masterOf(pty);
    CHECK(serial->canChangeBaud());
    // Observed on Linux 6.x: a pty stores any rate (B-constant or termios2 BOTHER) and reports it
    // back unchanged, so every rate "succeeds"; the data path is not affected.
    for (const int baud : {115200, 921600, 1228739, 14400, 230400, 19200, 9600}) {
      CAPTURE(baud);
      CHECK(serial->setBaudRate(baud));
      CHECK(serial->describe() == pty.slave_path + " at " + std::to_string(baud) + " baud");
      const auto msg = bytesOf("COMM:50000\r" + std::to_string(baud));
      REQUIRE(serial->write(msg, 1000).ok());
      CHECK(readExactly(*device, msg.size()) == msg);
      REQUIRE(device->write(msg, 1000).ok());
      CHECK(readExactly(*serial, msg.size()) == msg);
    }
    // The rate is really stored in the tty (checked through a second, plain fd).
    REQUIRE(serial->setBaudRate(115200));
    const int s = ::open(pty.slave_path.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC);
    REQUIRE(s >= 0);
    termios t{};
    REQUIRE(::tcgetattr(s, &t) == 0);
    CHECK(::cfgetospeed(&t) == B115200);
    CHECK(::cfgetispeed(&t) == B115200);
    // An odd rate goes in through termios2: the tty then holds BOTHER ("rate in c_ospeed",
    // 0010000 in <asm/termbits.h>, which glibc 2.36 does not name) instead of a B-constant.
    REQUIRE(serial->setBaudRate(1228739));
    REQUIRE(::tcgetattr(s, &t) == 0);
    CHECK((t.c_cflag & CBAUD) == 0010000);
    CHECK((t.c_cflag & CIBAUD) == 0);      // input speed follows output speed
    REQUIRE(serial->setBaudRate(115200));  // and back to a B-constant
    REQUIRE(::tcgetattr(s, &t) == 0);
    CHECK((t.c_cflag & CBAUD) == B115200);
    ::close(s);
    // Nonsense stays nonsense; the rate in force does not change.
    CHECK_FALSE(serial->setBaudRate(0));
    CHECK_FALSE(serial->setBaudRate(-9600));
    CHECK(serial->describe() == pty.slave_path + " at 115200 baud");
  }

  TEST_CASE("transport: no break on a pty; the device side cannot break or change baud") {
    ndi::PseudoTerminal pty = ndi::openPseudoTerminal();
    auto serial = ndi::openSerial(pty.slave_path);
    auto device = masterOf(pty);
    CHECK_FALSE(serial->canBreak());
    CHECK_FALSE(serial->sendBreak());
    CHECK_FALSE(device->canBreak());
    CHECK_FALSE(device->sendBreak());
    CHECK_FALSE(device->canChangeBaud());
    CHECK_FALSE(device->setBaudRate(115200));
    CHECK(device->describe() == "pty master " + pty.slave_path);
  }

  TEST_CASE("transport: a pty reached through a symlink is still known as a pty") {
    ndi::PseudoTerminal pty = ndi::openPseudoTerminal();
    const auto link = std::filesystem::temp_directory_path() /
                      ("romscope-transport-test-" + std::to_string(::getpid()));
    std::filesystem::remove(link);
    std::filesystem::create_symlink(pty.slave_path, link);
    {
      auto serial = ndi::openSerial(link.string());
      CHECK_FALSE(serial->canBreak());
      CHECK(serial->describe() == link.string() + " at 9600 baud");
    }
    std::filesystem::remove(link);
  }

  TEST_CASE("transport: discardInput drops what is waiting") {
    ndi::PseudoTerminal pty = ndi::openPseudoTerminal();
    auto serial = ndi::openSerial(pty.slave_path);
    const int master_fd = pty.master_fd;  // still open: the device transport owns it
    auto device = masterOf(pty);
    // a second descriptor on the slave, only to poll it: the tty has delivered the bytes once
    // poll() says so (the event, not a guessed time)
    const int slave_watch = ::open(pty.slave_path.c_str(), O_RDONLY | O_NOCTTY | O_NONBLOCK);
    REQUIRE(slave_watch >= 0);
    auto readable = [](int fd) {
      pollfd p{fd, POLLIN, 0};
      return ::poll(&p, 1, 10000) == 1 && (p.revents & POLLIN);
    };
    std::vector<std::uint8_t> buf(64);

    REQUIRE(device->write(bytesOf("stale reply\r"), 1000).ok());
    REQUIRE(readable(slave_watch));
    serial->discardInput();
    CHECK(serial->read(buf, 100).status == Status::Timeout);
    ::close(slave_watch);

    REQUIRE(serial->write(bytesOf("stale command\r"), 1000).ok());
    REQUIRE(readable(master_fd));
    device->discardInput();
    CHECK(device->read(buf, 100).status == Status::Timeout);

    REQUIRE(device->write(bytesOf("fresh\r"), 1000).ok());
    CHECK(readExactly(*serial, 6) == bytesOf("fresh\r"));
  }

  TEST_CASE("transport: the settings found at open are restored at close") {
    ndi::PseudoTerminal pty = ndi::openPseudoTerminal(true);
    const int s = pty.slave_hold_fd;
    termios before{};
    REQUIRE(::tcgetattr(s, &before) == 0);
    before.c_lflag |= ECHO | ICANON;
    before.c_iflag |= ICRNL;
    ::cfsetspeed(&before, B38400);
    REQUIRE(::tcsetattr(s, TCSANOW, &before) == 0);
    REQUIRE(::tcgetattr(s, &before) == 0);
    {
      auto serial = ndi::openSerial(pty.slave_path);
      termios during{};
      REQUIRE(::tcgetattr(s, &during) == 0);
      CHECK((during.c_lflag & (ECHO | ICANON)) == 0);
      CHECK((during.c_iflag & ICRNL) == 0);
      CHECK(::cfgetospeed(&during) == B9600);
      CHECK((during.c_cflag & CLOCAL) != 0);
      REQUIRE(serial->setBaudRate(1228739));  // a termios2 rate, then back to saved
    }
    termios after{};
    REQUIRE(::tcgetattr(s, &after) == 0);
    CHECK(after.c_lflag == before.c_lflag);
    CHECK(after.c_iflag == before.c_iflag);
    CHECK(after.c_cflag == before.c_cflag);
    CHECK(::cfgetospeed(&after) == B38400);
  }

  TEST_CASE("transport: openSerial errors name the path") {
    const std::string missing = "/dev/romscope-no-such-port-42";
    const auto msg = errorOf<Error>([&] { ndi::openSerial(missing); });
    CHECK(msg.find(missing) != std::string::npos);
    CHECK(msg.find("No such file or directory") != std::string::npos);

    const auto not_tty = errorOf<Error>([] { ndi::openSerial("/dev/null"); });
    CHECK(not_tty.find("/dev/null") != std::string::npos);
    CHECK(not_tty.find("not a serial port") != std::string::npos);

    CHECK_THROWS_AS(ndi::openSerial(""), std::runtime_error);
  }

  TEST_CASE("transport: a port already open elsewhere is reported as in use") {
    // flock works on ptys (it locks the devpts inode per open file description), so a second
    // open of the same slave, even from this process, is refused.
    ndi::PseudoTerminal pty = ndi::openPseudoTerminal();
    auto first = ndi::openSerial(pty.slave_path);
    const auto msg = errorOf<Error>([&] { ndi::openSerial(pty.slave_path); });
    CHECK(msg.find(pty.slave_path) != std::string::npos);
    CHECK(msg.find("is in use by another program") != std::string::npos);
    // The failed attempt must not have disturbed the first one's lock or data path.
    CHECK(errorOf<Error>([&] { ndi::openSerial(pty.slave_path); }).find("in use") !=
          std::string::npos);
    auto device = masterOf(pty);
    REQUIRE(first->write(bytesOf("APIREV:\r"), 1000).ok());
    CHECK(readExactly(*device, 8) == bytesOf("APIREV:\r"));
    first.reset();
    CHECK_NOTHROW(ndi::openSerial(pty.slave_path));
  }

  TEST_CASE("transport: an ndicapi-style fcntl lock also counts as in use") {
    ndi::PseudoTerminal pty = ndi::openPseudoTerminal();
    // Another process (ndicapi takes a classic POSIX write lock): fork, lock, wait.
    int ready[2];
    int done[2];
    REQUIRE(::pipe(ready) == 0);
    REQUIRE(::pipe(done) == 0);
    const pid_t child = ::fork();
    REQUIRE(child >= 0);
    if (child == 0) {
      const int fd = ::open(pty.slave_path.c_str(), O_RDWR | O_NOCTTY);
      struct flock lk {};
      lk.l_type = F_WRLCK;
      lk.l_whence = SEEK_SET;
      const char ok = (fd >= 0 && ::fcntl(fd, F_SETLK, &lk) == 0) ? 'y' : 'n';
      (void)!::write(ready[1], &ok, 1);
      char c;
      (void)!::read(done[0], &c, 1);
      ::_exit(0);
    }
    char ok = 0;
    REQUIRE(::read(ready[0], &ok, 1) == 1);
    CHECK(ok == 'y');
    const auto msg = errorOf<Error>([&] { ndi::openSerial(pty.slave_path); });
    CHECK(msg.find("is in use by another program") != std::string::npos);
    (void)!::write(done[1], "x", 1);
    int status = 0;
    ::waitpid(child, &status, 0);
    for (const int fd : {ready[0], ready[1], done[0], done[1]}) ::close(fd);
    CHECK_NOTHROW(ndi::openSerial(pty.slave_path));
  }

  TEST_CASE("transport: TCP on the loopback, both ways, and a peer close reads Closed") {
    Listener server;
    REQUIRE(server.fd >= 0);
    auto client = ndi::openTcp("127.0.0.1", server.port, 2000);
    const int accepted = server.accept();
    REQUIRE(accepted >= 0);
    auto peer = ndi::fdTransport(accepted, "peer");
    CHECK(client->describe() == "tcp://127.0.0.1:" + std::to_string(server.port));
    CHECK_FALSE(client->canBreak());
    CHECK_FALSE(client->sendBreak());
    CHECK_FALSE(client->canChangeBaud());
    CHECK_FALSE(client->setBaudRate(115200));

    const auto cmd = bytesOf("INIT:E3A5\r");
    REQUIRE(client->write(cmd, 1000).ok());
    CHECK(readExactly(*peer, cmd.size()) == cmd);
    const auto reply = bytesOf("OKAYA896\r");
    REQUIRE(peer->write(reply, 1000).ok());
    CHECK(readExactly(*client, reply.size()) == reply);

    // 256 KiB each way, with a writer thread (more than the socket buffers hold at once).
    constexpr std::size_t kSize = 256 * 1024;
    for (int direction = 0; direction < 2; ++direction) {
      CAPTURE(direction);
      ndi::Transport& from = direction == 0 ? *peer : *client;
      ndi::Transport& to = direction == 0 ? *client : *peer;
      const auto data = pattern(kSize, static_cast<unsigned>(direction + 3));
      std::atomic<bool> writer_ok{true};
      std::thread writer([&] { writer_ok = from.write(data, 5000).ok(); });
      const auto got = readExactly(to, kSize, 5000);
      writer.join();
      CHECK(writer_ok.load());
      CHECK(got == data);
    }

    std::vector<std::uint8_t> buf(64);
    auto t0 = Clock::now();
    CHECK(client->read(buf, 150).status == Status::Timeout);
    const long ms = msSince(t0);
    CHECK(ms >= 140);
    CHECK(ms < 150 + 1000);

    peer.reset();  // the device goes away
    t0 = Clock::now();
    CHECK(client->read(buf, 3000).status == Status::Closed);
    CHECK(msSince(t0) < 1000);
    // Writing to the gone peer ends in Closed (EPIPE/ECONNRESET), without SIGPIPE killing us.
    // The first writes may still succeed (the peer's reset has not come back yet): write until
    // one fails, within the deadline.
    Status last = Status::Ok;
    CHECK(romscope::test::waitUntil([&] {
      last = client->write(bytesOf("TX:0801\r"), 1000).status;
      return last != Status::Ok;
    }));
    CHECK(last == Status::Closed);
  }

  TEST_CASE("transport: the device side sees a TCP client leave as Closed") {
    Listener server;
    REQUIRE(server.fd >= 0);
    auto client = ndi::openTcp("localhost", server.port, 2000);
    const int accepted = server.accept();
    REQUIRE(accepted >= 0);
    auto peer = ndi::fdTransport(accepted, "peer");
    client.reset();
    std::vector<std::uint8_t> buf(64);
    CHECK(peer->read(buf, 3000).status == Status::Closed);
  }

  TEST_CASE("transport: TCP over IPv6 loopback, where there is one") {
    Listener server(AF_INET6);
    if (server.fd < 0) {
      MESSAGE("no IPv6 loopback here; skipped");
      return;
    }
    auto client = ndi::openTcp("::1", server.port, 2000);
    CHECK(client->describe() == "tcp://[::1]:" + std::to_string(server.port));
    auto bracketed = ndi::openTcp("[::1]", server.port, 2000);
    CHECK(bracketed->describe() == client->describe());
    auto peer = ndi::fdTransport(server.accept(), "peer");
    REQUIRE(client->write(bytesOf("BEEP:1\r"), 1000).ok());
    CHECK(readExactly(*peer, 7) == bytesOf("BEEP:1\r"));
  }

  TEST_CASE("transport: connecting to a closed port fails fast and names it") {
    int port = 0;
    {
      Listener probe;  // take a free port, then close it so nothing listens there
      REQUIRE(probe.fd >= 0);
      port = probe.port;
    }
    const auto t0 = Clock::now();
    const auto msg = errorOf<Error>([&] { ndi::openTcp("127.0.0.1", port, 3000); });
    CHECK(msSince(t0) < 1000);
    CHECK(msg.find("cannot connect to tcp://127.0.0.1:" + std::to_string(port)) !=
          std::string::npos);
    CHECK(msg.find("refused") != std::string::npos);

    CHECK(errorOf<Error>([] { ndi::openTcp("127.0.0.1", 0); }).find("tcp://127.0.0.1:0") !=
          std::string::npos);
    CHECK(errorOf<Error>([] { ndi::openTcp("127.0.0.1", 70000); }).find("out of range") !=
          std::string::npos);
    CHECK_THROWS_AS(ndi::openTcp("", 8765), std::runtime_error);
  }

  TEST_CASE("transport: a connect that gets no answer ends with its timeout") {
    // A listener whose accept queue is full drops further SYNs (Linux), so a connect to it gets
    // no answer at all, like a device that is switched off: the loopback stand-in for a
    // non-routable address.
    Listener server(AF_INET, 0);
    REQUIRE(server.fd >= 0);
    std::vector<int> fillers;
    bool stalled = false;
    for (int i = 0; i < 16 && !stalled; ++i) {
      const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
      REQUIRE(fd >= 0);
      fillers.push_back(fd);
      sockaddr_in a{};
      a.sin_family = AF_INET;
      a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
      a.sin_port = htons(static_cast<std::uint16_t>(server.port));
      if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0) continue;
      pollfd p{fd, POLLOUT, 0};
      stalled = ::poll(&p, 1, 100) == 0;
    }
    REQUIRE(stalled);
    const int timeout_ms = 300;
    const auto t0 = Clock::now();
    const auto msg = errorOf<Error>([&] { ndi::openTcp("127.0.0.1", server.port, timeout_ms); });
    const long ms = msSince(t0);
    CHECK(msg == "cannot connect to tcp://127.0.0.1:" + std::to_string(server.port) +
                     ": timed out after 300 ms");
    CHECK(ms >= timeout_ms - 10);
    CHECK(ms < timeout_ms + 2000);
    for (const int fd : fillers) ::close(fd);
  }

  TEST_CASE("transport: a connect to a non-routable address does not hang") {
    // Outcomes seen: with a network, the SYN goes nowhere and the timeout ends it; with none, it
    // fails at once ("Network is unreachable"); in a sandbox whose gateway answers every TCP
    // connect itself (a transparent proxy), it connects. Only "it does not hang" is portable.
    const int timeout_ms = 300;
    const auto t0 = Clock::now();
    std::string outcome;
    try {
      auto t = ndi::openTcp("10.255.255.1", 8765, timeout_ms);
      outcome = "connected (something on the path answers for every address)";
      CHECK(t->describe() == "tcp://10.255.255.1:8765");
    } catch (const std::runtime_error& e) {
      outcome = e.what();
      CHECK(outcome.find("cannot connect to tcp://10.255.255.1:8765: ") == 0);
    }
    const long ms = msSince(t0);
    MESSAGE("10.255.255.1: " << outcome << " after " << ms << " ms");
    CHECK(ms < timeout_ms + 2000);
  }
}
