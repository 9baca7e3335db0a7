// EmulatorServer: one thread serving a PolarisEmulator on a pseudo-terminal or a TCP listener.
//
// The thread polls with a 5 ms timeout (shorter when a stalled reply falls due earlier), so the
// emulated clock, stalled replies and the disconnect fault advance without host traffic and
// stop() is noticed within a few milliseconds. All descriptors are non-blocking and outgoing
// bytes wait in a buffer, so a host that stops reading can never block the thread.
//
// Disconnect fault (faults.disconnect_after_s):
// - TCP: the connection is closed (as a Vega dropping off the network) and the next client is
//   accepted.
// - pty: the device cannot make the client's open slave fail (a pty path cannot be reopened
//   once its master is closed, and a new pty would be a different path), so a pulled cable is
//   simulated by silence: for faults.link_down_s the thread reads and discards whatever the host
//   sends and writes nothing, pending output included. The driver sees timeouts, exactly as with
//   an unplugged USB-serial converter whose device node stays open, then the link comes back
//   with the device state unchanged (it never noticed).
// Serial pacing (config.pace_serial_output, pty only): what the device writes leaves at
// baudRate() / 10 bytes a second, with a few milliseconds of line time as burst allowance, so
// replies take as long as on a real line at the negotiated rate (a 120-byte BX: ~1 ms at
// 1228739 baud, ~10 ms at 115200, ~125 ms at 9600).
// The pty keeps a slave fd open itself (openPseudoTerminal(true)), so clients may come and go
// (probe, close, reopen) without the master reporting a hang-up.
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <fcntl.h>
#include <mutex>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <stdexcept>
#include <string>
#include <sys/socket.h>
#include <system_error>
#include <unistd.h>

#include "core/error/error.h"
#include "core/ndi/transport.h"
#include "core/sim/polaris_emulator.h"

namespace romscope::sim {
namespace {

constexpr int kPollMs = 5;

std::string errnoText(int err) {
  return std::system_category().message(err);
}

void setNonBlocking(int fd) {
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags >= 0) ::fcntl(fd, F_SETFL, flags | O_NONBLOCK);
}

}  // namespace

struct EmulatorServer::Impl {
  EmulatorConfig config;
  std::unique_ptr<PolarisEmulator> emulator;
  mutable std::mutex mutex;  // guards emulator
  std::atomic<bool> stopping{false};
  std::thread thread;
  std::string address;
  bool is_pty = false;
  double time_scale = 1.0;  // emulated seconds per real second
  ndi::PseudoTerminal pty;
  int listen_fd = -1;
  int client_fd = -1;
  std::vector<std::uint8_t> pending;  // bytes to the host not yet written
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
  double silent_until = -1;  // pty: a simulated cable pull until this time
  double credit = 0;         // pty pacing: bytes the line may carry now
  double credit_t = 0;       // when credit was last brought up to date

  ~Impl() {
    closeClient();
    if (listen_fd >= 0) ::close(listen_fd);
  }

  // the device's time (fault timers, frame counter): the injected clock where there is one
  double now() const { return config.clock ? config.clock() : lineNow(); }

  // the line's time (serial pacing): always the steady clock
  double lineNow() const {
    return time_scale *
           std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

  void closeClient() {
    if (client_fd >= 0) ::close(client_fd);
    client_fd = -1;
    pending.clear();
  }

  int pollTimeoutMs(double t) const {
    double due;
    {
      std::lock_guard<std::mutex> lock(mutex);
      due = emulator->nextReleaseTime();
    }
    if (!std::isfinite(due)) return kPollMs;
    const double ms = std::ceil((due - t) * 1000.0);
    return ms <= 0 ? 0 : ms < kPollMs ? static_cast<int>(ms) : kPollMs;
  }

  bool paced() const { return is_pty && config.pace_serial_output; }

  double bytesPerSecond() const {
    std::lock_guard<std::mutex> lock(mutex);
    return emulator->baudRate() / 10.0;
  }

  // pty pacing: brings the line's byte credit up to time t
  void updateCredit(double t) {
    const double bps = bytesPerSecond();
    credit = std::min(credit + (t - credit_t) * bps, 16.0 + 0.006 * bps);
    credit_t = t;
  }

  // Writes what it can (and, paced, what the line allows); false when the peer is gone.
  bool flush(int fd) {
    while (!pending.empty()) {
      std::size_t size = pending.size();
      if (paced()) {
        size = std::min(size, static_cast<std::size_t>(std::max(0.0, credit)));
        if (size == 0) return true;
      }
      const ssize_t n = is_pty ? ::write(fd, pending.data(), size)
                               : ::send(fd, pending.data(), size, MSG_NOSIGNAL);
      if (n > 0 && paced()) credit -= static_cast<double>(n);
      if (n > 0) {
        pending.erase(pending.begin(), pending.begin() + n);
        continue;
      }
      if (n < 0 && errno == EINTR) continue;
      if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return true;
      return false;
    }
    return true;
  }

  // Feeds host bytes (or just time) to the emulator and queues its replies.
  void feed(const std::uint8_t* data, std::size_t n, double t) {
    std::lock_guard<std::mutex> lock(mutex);
    if (n > 0)
      emulator->receive(std::span<const std::uint8_t>(data, n), t, &pending);
    else
      emulator->advance(t, &pending);
  }

  bool wantsDisconnect(double t) {
    std::lock_guard<std::mutex> lock(mutex);
    return emulator->wantsDisconnect(t);
  }

  void servePty() {
    const int fd = pty.master_fd;
    std::uint8_t buf[4096];
    credit_t = lineNow();
    while (!stopping.load(std::memory_order_relaxed)) {
      const double t = now();
      int timeout = pollTimeoutMs(t);
      bool can_write = !pending.empty();
      if (can_write && paced()) {
        updateCredit(lineNow());
        if (credit < 1) {  // wait for the line, not for POLLOUT (the pty is always writable)
          can_write = false;
          const double ms = std::ceil((1 - credit) / bytesPerSecond() * 1000.0);
          timeout = std::min(timeout, std::max(1, static_cast<int>(ms)));
        }
      }
      pollfd p{fd, static_cast<short>(POLLIN | (can_write ? POLLOUT : 0)), 0};
      const int r = ::poll(&p, 1, timeout);
      if (r < 0 && errno != EINTR) break;
      const double t2 = now();
      const bool silent = t2 < silent_until;
      if (r > 0 && (p.revents & POLLIN)) {
        const ssize_t n = ::read(fd, buf, sizeof buf);
        if (n > 0 && !silent) feed(buf, static_cast<std::size_t>(n), t2);
      }
      if (r > 0 && (p.revents & (POLLHUP | POLLERR)) && !(p.revents & POLLIN)) {
        // no client holds the slave (cannot happen while we hold it ourselves): do not spin
        std::this_thread::sleep_for(std::chrono::milliseconds(kPollMs));
      }
      if (silent) {
        pending.clear();
        continue;
      }
      feed(nullptr, 0, t2);
      if (wantsDisconnect(t2)) {
        {
          std::lock_guard<std::mutex> lock(mutex);
          emulator->linkDropped(t2, config.faults.link_down_s);
        }
        silent_until = t2 + config.faults.link_down_s;
        pending.clear();
        continue;
      }
      if (paced()) updateCredit(lineNow());
      flush(fd);
    }
  }

  void serveTcp() {
    std::uint8_t buf[4096];
    while (!stopping.load(std::memory_order_relaxed)) {
      if (client_fd < 0) {
        pollfd p{listen_fd, POLLIN, 0};
        const int r = ::poll(&p, 1, kPollMs);
        feed(nullptr, 0, now());  // the device's clock runs with no client too
        if (r <= 0 || !(p.revents & POLLIN)) continue;
        const int fd = ::accept4(listen_fd, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
        if (fd < 0) continue;
        const int one = 1;
        ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
        client_fd = fd;
        std::lock_guard<std::mutex> lock(mutex);
        emulator->linkReset(now());
        continue;
      }
      const double t = now();
      pollfd p{client_fd, static_cast<short>(POLLIN | (pending.empty() ? 0 : POLLOUT)), 0};
      const int r = ::poll(&p, 1, pollTimeoutMs(t));
      if (r < 0 && errno != EINTR) break;
      const double t2 = now();
      if (r > 0 && (p.revents & (POLLIN | POLLHUP | POLLERR))) {
        const ssize_t n = ::recv(client_fd, buf, sizeof buf, 0);
        if (n > 0) {
          feed(buf, static_cast<std::size_t>(n), t2);
        } else if (n == 0 || (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) {
          closeClient();  // the client went away: accept the next one
          std::lock_guard<std::mutex> lock(mutex);
          emulator->linkReset(t2);
          continue;
        }
      }
      feed(nullptr, 0, t2);
      if (wantsDisconnect(t2)) {
        {
          std::lock_guard<std::mutex> lock(mutex);
          emulator->linkDropped(t2);
        }
        closeClient();
        continue;
      }
      if (!flush(client_fd)) {
        closeClient();
        std::lock_guard<std::mutex> lock(mutex);
        emulator->linkReset(t2);
      }
    }
  }
};

EmulatorServer::EmulatorServer() : impl_(std::make_unique<Impl>()) {}

EmulatorServer::~EmulatorServer() {
  stop();
}

std::unique_ptr<EmulatorServer> EmulatorServer::startPty(EmulatorConfig config) {
  std::unique_ptr<EmulatorServer> server(new EmulatorServer());
  Impl& impl = *server->impl_;
  impl.config = config;
  impl.time_scale = config.time_scale > 0 ? config.time_scale : 1.0;
  impl.emulator = std::make_unique<PolarisEmulator>(std::move(config));
  impl.is_pty = true;
  impl.pty = ndi::openPseudoTerminal(/*hold_slave_open=*/true);
  setNonBlocking(impl.pty.master_fd);
  impl.address = impl.pty.slave_path;
  impl.thread = std::thread([&impl] { impl.servePty(); });
  return server;
}

std::unique_ptr<EmulatorServer> EmulatorServer::startTcp(EmulatorConfig config,
                                                         const std::string& host, int port) {
  const std::string where = host + ":" + std::to_string(port);
  if (port < 0 || port > 65535) throw UsageError("bad TCP port in " + where);
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_PASSIVE;
  addrinfo* list = nullptr;
  const std::string service = std::to_string(port);
  if (const int e = ::getaddrinfo(host.c_str(), service.c_str(), &hints, &list); e != 0)
    throw Error(ErrorKind::Device, "cannot resolve " + where + ": " + ::gai_strerror(e));
  int fd = -1;
  std::string why = "no address";
  int bound_port = port;
  for (addrinfo* ai = list; ai; ai = ai->ai_next) {
    fd = ::socket(ai->ai_family, ai->ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC, ai->ai_protocol);
    if (fd < 0) {
      why = errnoText(errno);
      continue;
    }
    const int one = 1;
    ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    if (::bind(fd, ai->ai_addr, ai->ai_addrlen) == 0 && ::listen(fd, 4) == 0) {
      sockaddr_storage ss{};
      socklen_t len = sizeof ss;
      if (::getsockname(fd, reinterpret_cast<sockaddr*>(&ss), &len) == 0) {
        if (ss.ss_family == AF_INET)
          bound_port = ntohs(reinterpret_cast<sockaddr_in*>(&ss)->sin_port);
        else if (ss.ss_family == AF_INET6)
          bound_port = ntohs(reinterpret_cast<sockaddr_in6*>(&ss)->sin6_port);
      }
      break;
    }
    why = errnoText(errno);
    ::close(fd);
    fd = -1;
  }
  ::freeaddrinfo(list);
  if (fd < 0) throw Error(ErrorKind::Device, "cannot listen on " + where + ": " + why);

  std::unique_ptr<EmulatorServer> server(new EmulatorServer());
  Impl& impl = *server->impl_;
  impl.listen_fd = fd;
  impl.config = config;
  impl.time_scale = config.time_scale > 0 ? config.time_scale : 1.0;
  impl.emulator = std::make_unique<PolarisEmulator>(std::move(config));
  impl.address = host + ":" + std::to_string(bound_port);
  impl.thread = std::thread([&impl] { impl.serveTcp(); });
  return server;
}

void EmulatorServer::stop() {
  if (!impl_) return;
  impl_->stopping.store(true);
  if (impl_->thread.joinable()) impl_->thread.join();
}

const std::string& EmulatorServer::address() const {
  return impl_->address;
}

EmulatorCounters EmulatorServer::counters() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->emulator->counters();
}

}  // namespace romscope::sim
