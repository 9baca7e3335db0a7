#pragma once
// Internal to core/ndi (not part of the public API): poll-based reads and writes on a
// non-blocking file descriptor, shared by the serial, TCP and generic fd transports, so the
// waiting, EINTR, EAGAIN and hang-up rules are written once.
//
// Timeouts: timeout_ms < 0 waits without limit, 0 looks once without waiting, > 0 waits up to
// that many milliseconds (measured on steady_clock, so EINTR does not stretch it).
// Status mapping: data → Ok; nothing before the deadline → Timeout; end of file, hang-up, EIO
// (a pty whose other side closed, a USB adapter unplugged), ECONNRESET, EPIPE, ENXIO, ENODEV →
// Closed; anything else → Error with the errno text.
#include <chrono>
#include <cstdint>
#include <span>
#include <string>

#include <climits>

#include "core/ndi/transport.h"

namespace romscope::ndi::detail {

// A deadline for one call; timeout_ms < 0 means none.
class Deadline {
 public:
  using Clock = std::chrono::steady_clock;
  explicit Deadline(int timeout_ms)
      : unlimited_(timeout_ms < 0), end_(Clock::now() + std::chrono::milliseconds(timeout_ms)) {}
  // What to hand poll(): -1 without limit, otherwise the milliseconds left, rounded up so that
  // poll does not wake a fraction of a millisecond early and spin.
  int pollMs() const {
    if (unlimited_) return -1;
    const auto left = end_ - Clock::now();
    if (left <= Clock::duration::zero()) return 0;
    const auto ms = std::chrono::ceil<std::chrono::milliseconds>(left).count();
    return ms > INT_MAX ? INT_MAX : static_cast<int>(ms);
  }
  bool expired() const { return !unlimited_ && Clock::now() >= end_; }

 private:
  bool unlimited_;
  Clock::time_point end_;
};

// "No such file or directory" for ENOENT, thread-safe.
std::string errnoText(int err);

// Owns one file descriptor; closes it on destruction.
class UniqueFd {
 public:
  UniqueFd() = default;
  explicit UniqueFd(int fd) : fd_(fd) {}
  UniqueFd(UniqueFd&& other) noexcept : fd_(other.release()) {}
  UniqueFd& operator=(UniqueFd&& other) noexcept;
  UniqueFd(const UniqueFd&) = delete;
  UniqueFd& operator=(const UniqueFd&) = delete;
  ~UniqueFd() { reset(); }
  int get() const { return fd_; }
  int release();
  void reset(int fd = -1);
  explicit operator bool() const { return fd_ >= 0; }

 private:
  int fd_ = -1;
};

// How an fd behaves, decided once when a transport takes it.
struct FdKind {
  bool is_socket = false;  // writes use send(MSG_NOSIGNAL): a closed peer must not raise SIGPIPE
  bool is_tty = false;     // read() == 0 without POLLHUP is not end of file on a tty (VMIN 0)
};
FdKind classifyFd(int fd);
// Sets O_NONBLOCK and FD_CLOEXEC; returns errno or 0.
int makeNonBlocking(int fd);

// Waits up to timeout_ms for the first byte, then returns what one read() gives.
IoResult readSome(int fd, FdKind kind, std::span<std::uint8_t> buffer, int timeout_ms);
// Writes every byte, waiting for room with poll; on Timeout/Closed/Error, bytes = what went out.
IoResult writeAll(int fd, FdKind kind, std::span<const std::uint8_t> bytes, int timeout_ms);
// Reads and drops whatever is already buffered, without waiting.
void drainInput(int fd);
// Waits (bounded) until the kernel's output queue of a tty is empty (TIOCOUTQ); false on timeout.
bool waitOutputDrained(int fd, int timeout_ms);

// A transport over an owned, connected fd. The serial and TCP transports derive from it.
// read() and write() may be called at the same time from two threads (one reader, one writer);
// everything else wants one thread at a time.
class FdTransport : public Transport {
 public:
  FdTransport(UniqueFd fd, std::string description);
  IoResult write(std::span<const std::uint8_t> bytes, int timeout_ms) override;
  IoResult read(std::span<std::uint8_t> buffer, int timeout_ms) override;
  void discardInput() override;
  std::string describe() const override { return description_; }

 protected:
  int fd() const { return fd_.get(); }
  UniqueFd fd_;
  FdKind kind_;
  std::string description_;
};

// termios2 (transport_serial_termios2.cpp, kept apart because <asm/termbits.h> clashes with
// <termios.h>): sets input and output speed to any integer rate with BOTHER via TCSETS2 and reads
// it back. Returns 0 or the errno; *actual_baud gets the rate the driver reports.
int setArbitraryBaud(int fd, int baud, int* actual_baud);

}  // namespace romscope::ndi::detail
