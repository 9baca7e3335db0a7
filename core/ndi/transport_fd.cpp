// The poll-based I/O shared by every transport (fd_io.h), the generic fd transport, the
// pseudo-terminal pair for the emulator, and the COMM baud-code table.
#include <array>
#include <cerrno>
#include <chrono>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <stdexcept>
#include <stdlib.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <system_error>
#include <termios.h>
#include <thread>
#include <unistd.h>
#include <utility>

#include <climits>

#include "core/error/error.h"
#include "core/ndi/fd_io.h"
#include "core/ndi/transport.h"

namespace romscope::ndi {
namespace detail {
namespace {

bool meansClosed(int err) {
  switch (err) {
    case EIO:           // pty whose other side closed; tty after an unplug
    case ECONNRESET:    // peer reset
    case EPIPE:         // write after the peer shut down
    case ENXIO:         // device gone
    case ENODEV:        // device gone
    case ENOTCONN:      // socket no longer connected
    case ESHUTDOWN:     // socket shut down
    case ECONNABORTED:  // connection aborted
    case ETIMEDOUT:     // keepalive gave up on the peer
      return true;
    default:
      return false;
  }
}

IoResult result(IoResult::Status status, std::size_t bytes, std::string error = {}) {
  IoResult r;
  r.status = status;
  r.bytes = bytes;
  r.error = std::move(error);
  return r;
}

IoResult fromErrno(int err, const char* what, std::size_t bytes) {
  const auto status = meansClosed(err) ? IoResult::Status::Closed : IoResult::Status::Error;
  return result(status, bytes, std::string(what) + ": " + errnoText(err));
}

}  // namespace

std::string errnoText(int err) {
  return std::system_category().message(err);
}

UniqueFd& UniqueFd::operator=(UniqueFd&& other) noexcept {
  if (this != &other) reset(other.release());
  return *this;
}

int UniqueFd::release() {
  return std::exchange(fd_, -1);
}

void UniqueFd::reset(int fd) {
  const int old = std::exchange(fd_, fd);
  // close() is not retried on EINTR: on Linux the descriptor is gone either way.
  if (old >= 0) ::close(old);
}

FdKind classifyFd(int fd) {
  FdKind kind;
  struct stat st {};
  if (::fstat(fd, &st) == 0) kind.is_socket = S_ISSOCK(st.st_mode);
  kind.is_tty = ::isatty(fd) == 1;
  return kind;
}

int makeNonBlocking(int fd) {
  const int fl = ::fcntl(fd, F_GETFL);
  if (fl < 0) return errno;
  if (!(fl & O_NONBLOCK) && ::fcntl(fd, F_SETFL, fl | O_NONBLOCK) < 0) return errno;
  const int fdf = ::fcntl(fd, F_GETFD);
  if (fdf < 0) return errno;
  if (!(fdf & FD_CLOEXEC) && ::fcntl(fd, F_SETFD, fdf | FD_CLOEXEC) < 0) return errno;
  return 0;
}

IoResult readSome(int fd, FdKind kind, std::span<std::uint8_t> buffer, int timeout_ms) {
  if (buffer.empty()) return result(IoResult::Status::Ok, 0);
  const Deadline deadline(timeout_ms);
  for (;;) {
    pollfd p{fd, POLLIN, 0};
    const int r = ::poll(&p, 1, deadline.pollMs());
    if (r < 0) {
      if (errno == EINTR) continue;
      return fromErrno(errno, "poll", 0);
    }
    if (r == 0) return result(IoResult::Status::Timeout, 0);
    if (p.revents & POLLNVAL) return result(IoResult::Status::Error, 0, "poll: fd is not open");
    const ssize_t n = ::read(fd, buffer.data(), buffer.size());
    if (n > 0) return result(IoResult::Status::Ok, static_cast<std::size_t>(n));
    if (n == 0) {
      // On a tty in non-canonical mode with VMIN 0 an empty read is "nothing yet", not end of
      // file; a real hang-up comes with POLLHUP. Sockets and pipes: 0 is end of file.
      if (kind.is_tty && !(p.revents & POLLHUP)) {
        if (deadline.expired()) return result(IoResult::Status::Timeout, 0);
        continue;
      }
      return result(IoResult::Status::Closed, 0, "end of file");
    }
    const int err = errno;
    if (err == EAGAIN || err == EWOULDBLOCK || err == EINTR) {
      if (deadline.expired()) return result(IoResult::Status::Timeout, 0);
      continue;
    }
    return fromErrno(err, "read", 0);
  }
}

IoResult writeAll(int fd, FdKind kind, std::span<const std::uint8_t> bytes, int timeout_ms) {
  const Deadline deadline(timeout_ms);
  std::size_t done = 0;
  bool hung_up = false;  // poll said POLLHUP/POLLERR without POLLOUT before this attempt
  while (done < bytes.size()) {
    const auto* data = bytes.data() + done;
    const std::size_t len = bytes.size() - done;
    const ssize_t n = kind.is_socket ? ::send(fd, data, len, MSG_NOSIGNAL) : ::write(fd, data, len);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      hung_up = false;
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK) return fromErrno(errno, "write", done);
    // No room (EAGAIN, or a zero-byte write): wait for some.
    if (hung_up) return result(IoResult::Status::Closed, done, "write: peer hung up");
    for (;;) {
      pollfd p{fd, POLLOUT, 0};
      const int r = ::poll(&p, 1, deadline.pollMs());
      if (r < 0) {
        if (errno == EINTR) continue;
        return fromErrno(errno, "poll", done);
      }
      if (r == 0) return result(IoResult::Status::Timeout, done);
      if (p.revents & POLLNVAL)
        return result(IoResult::Status::Error, done, "poll: fd is not open");
      hung_up = !(p.revents & POLLOUT) && (p.revents & (POLLHUP | POLLERR));
      break;
    }
  }
  return result(IoResult::Status::Ok, done);
}

void drainInput(int fd) {
  std::array<std::uint8_t, 4096> scratch{};
  // Bounded, so a peer that floods us cannot keep this loop going for ever.
  for (int i = 0; i < 256; ++i) {
    const ssize_t n = ::read(fd, scratch.data(), scratch.size());
    if (n > 0) continue;
    if (n < 0 && errno == EINTR) continue;
    break;
  }
}

bool waitOutputDrained(int fd, int timeout_ms) {
  const Deadline deadline(timeout_ms);
  for (;;) {
    int queued = 0;
    if (::ioctl(fd, TIOCOUTQ, &queued) != 0 || queued <= 0) return true;
    if (deadline.expired()) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

FdTransport::FdTransport(UniqueFd fd, std::string description)
    : fd_(std::move(fd)), description_(std::move(description)) {
  if (!fd_) throw Error(ErrorKind::Device, description_ + ": no file descriptor");
  if (const int err = makeNonBlocking(fd_.get()); err != 0) {
    throw Error(ErrorKind::Device,
                description_ + ": cannot make it non-blocking: " + errnoText(err));
  }
  kind_ = classifyFd(fd_.get());
}

IoResult FdTransport::write(std::span<const std::uint8_t> bytes, int timeout_ms) {
  return writeAll(fd_.get(), kind_, bytes, timeout_ms);
}

IoResult FdTransport::read(std::span<std::uint8_t> buffer, int timeout_ms) {
  return readSome(fd_.get(), kind_, buffer, timeout_ms);
}

void FdTransport::discardInput() {
  drainInput(fd_.get());
}

}  // namespace detail

// ---- COMM baud codes (docs/combined-api.md §1.3)
// ------------------------------------------------------

namespace {
struct BaudCode {
  char code;
  int baud;
};
constexpr std::array<BaudCode, 9> kBaudCodes{{{'0', 9600},
                                              {'1', 14400},
                                              {'2', 19200},
                                              {'3', 38400},
                                              {'4', 57600},
                                              {'5', 115200},
                                              {'6', 921600},
                                              {'7', 1228739},
                                              {'A', 230400}}};
}  // namespace

char commBaudCode(int baud) {
  for (const auto& e : kBaudCodes) {
    if (e.baud == baud) return e.code;
  }
  return 0;
}

int commBaudRate(char code) {
  if (code == 'a') code = 'A';  // %X prints upper case; accept either
  for (const auto& e : kBaudCodes) {
    if (e.code == code) return e.baud;
  }
  return 0;
}

// ---- pseudo-terminal ------------------------------------------------------------------------

PseudoTerminal::PseudoTerminal(PseudoTerminal&& other) noexcept
    : master_fd(std::exchange(other.master_fd, -1)),
      slave_path(std::move(other.slave_path)),
      slave_hold_fd(std::exchange(other.slave_hold_fd, -1)) {}

PseudoTerminal& PseudoTerminal::operator=(PseudoTerminal&& other) noexcept {
  if (this != &other) {
    if (master_fd >= 0) ::close(master_fd);
    if (slave_hold_fd >= 0) ::close(slave_hold_fd);
    master_fd = std::exchange(other.master_fd, -1);
    slave_hold_fd = std::exchange(other.slave_hold_fd, -1);
    slave_path = std::move(other.slave_path);
  }
  return *this;
}

PseudoTerminal::~PseudoTerminal() {
  if (slave_hold_fd >= 0) ::close(slave_hold_fd);
  if (master_fd >= 0) ::close(master_fd);
}

PseudoTerminal openPseudoTerminal(bool hold_slave_open) {
  detail::UniqueFd master(::posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC));
  if (!master) {
    throw Error(ErrorKind::Device,
                "cannot open a pseudo-terminal (posix_openpt): " + detail::errnoText(errno));
  }
  if (::grantpt(master.get()) != 0) {
    throw Error(ErrorKind::Device,
                "cannot open a pseudo-terminal (grantpt): " + detail::errnoText(errno));
  }
  if (::unlockpt(master.get()) != 0) {
    throw Error(ErrorKind::Device,
                "cannot open a pseudo-terminal (unlockpt): " + detail::errnoText(errno));
  }
  std::array<char, 128> name{};
  if (const int err = ::ptsname_r(master.get(), name.data(), name.size()); err != 0) {
    throw Error(ErrorKind::Device,
                "cannot open a pseudo-terminal (ptsname_r): " + detail::errnoText(err));
  }
  // Raw, so no byte of the protocol is translated, echoed or taken as a signal. On Linux the
  // termios calls on a master act on the slave's settings (the master's own line discipline is
  // raw from the start), so this makes the client side raw even before a client opens it, and
  // a client that restores "its" saved termios on close restores these.
  termios tio{};
  if (::tcgetattr(master.get(), &tio) == 0) {
    ::cfmakeraw(&tio);
    tio.c_cflag |= CLOCAL | CREAD;
    ::tcsetattr(master.get(), TCSANOW, &tio);
  }
  PseudoTerminal pty;
  pty.slave_path = name.data();
  if (hold_slave_open) {
    pty.slave_hold_fd = ::open(name.data(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (pty.slave_hold_fd < 0) {
      throw Error(ErrorKind::Device,
                  "cannot open " + pty.slave_path + ": " + detail::errnoText(errno));
    }
  }
  pty.master_fd = master.release();
  return pty;
}

std::unique_ptr<Transport> fdTransport(int fd, std::string description) {
  detail::UniqueFd owned(fd);
  if (detail::classifyFd(fd).is_socket) {
    // An accepted TCP socket: small replies must not wait for Nagle. Fails harmlessly (and is
    // ignored) on a Unix socket.
    const int one = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  }
  return std::make_unique<detail::FdTransport>(std::move(owned), std::move(description));
}

}  // namespace romscope::ndi
