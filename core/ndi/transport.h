#pragma once
// Byte transports to a tracker: a serial port (termios; a pseudo-terminal works as one) or TCP
// (Vega, port 8765). Every read has a timeout (poll). The session (session.h) is written against
// this interface, so the emulator and a real Polaris enter through the same door.
#include <cstdint>
#include <memory>
#include <span>
#include <string>

namespace romscope::ndi {

struct IoResult {
  enum class Status { Ok, Timeout, Closed, Error } status = Status::Ok;
  std::size_t bytes = 0;
  std::string error;  // for Error: what failed, with errno text
  bool ok() const { return status == Status::Ok; }
};

class Transport {
 public:
  virtual ~Transport() = default;
  // timeout_ms: < 0 waits without limit, 0 looks once, > 0 waits up to that long (poll).
  // Status: Closed = the other end went away (EOF, hang-up, EIO, reset); Timeout = nothing in
  // time; Error = anything else, with errno text. read() and write() may run at the same time
  // on two threads; the other members want one thread at a time.
  // Writes all bytes (or fails; bytes then says how many went out).
  virtual IoResult write(std::span<const std::uint8_t> bytes, int timeout_ms) = 0;
  // Reads what is available, waiting up to timeout_ms for the first byte.
  virtual IoResult read(std::span<std::uint8_t> buffer, int timeout_ms) = 0;
  // Serial only; false where it cannot be done (TCP, and a pty cannot carry a break).
  virtual bool sendBreak() { return false; }
  virtual bool setBaudRate(int /*baud*/) { return false; }
  virtual bool canBreak() const { return false; }
  virtual bool canChangeBaud() const { return false; }
  virtual void discardInput() {}
  virtual std::string describe() const = 0;  // "/dev/ttyUSB0 at 115200", "tcp://host:8765"
};

// Raw 8N1, no flow control, 9600 baud at open. Throws std::runtime_error naming the path
// (EACCES adds the dialout-group hint; a port locked by another program — flock, or the fcntl
// lock ndicapi takes — gives "… is in use by another program"). The settings found at open are
// restored when the transport is destroyed. On a pty canBreak() is false (detected by device
// number, so symlinks to /dev/pts/N count) and any baud rate is accepted and ignored.
std::unique_ptr<Transport> openSerial(const std::string& path);
// Connects with a timeout; TCP_NODELAY. Throws std::runtime_error naming host:port.
std::unique_ptr<Transport> openTcp(const std::string& host, int port, int timeout_ms = 3000);

// The NDI COMM baud code for a rate (0 9600 … 5 115200, 6 921600, 7 1228739, A 230400); 0 if none.
char commBaudCode(int baud);
int commBaudRate(char code);  // inverse; 0 if unknown

// A pseudo-terminal pair for the emulator: the device side (master fd, owned) and the path a
// client opens as a serial port. Both sides are raw (8 bits through, no echo) from the start.
// Linux behaviour of the master (as a transport): before any client opens the slave, reads time
// out; once the last client has closed it, the master reads Closed (EIO, POLLHUP) at once, and
// goes back to normal when a client opens it again. With hold_slave_open the pair keeps one
// slave fd open itself (slave_hold_fd; it never reads it), so the master behaves like a serial
// line that is always there: clients may come and go (probe, close, reopen) and the master only
// ever times out; bytes the device writes while no client is there wait for the next one.
struct PseudoTerminal {
  int master_fd = -1;
  std::string slave_path;
  int slave_hold_fd = -1;  // only with hold_slave_open; closed with the pair
  PseudoTerminal() = default;
  PseudoTerminal(PseudoTerminal&&) noexcept;
  PseudoTerminal& operator=(PseudoTerminal&&) noexcept;
  ~PseudoTerminal();
};
PseudoTerminal openPseudoTerminal(bool hold_slave_open = false);  // throws std::runtime_error
// Wraps an already-connected fd (socket or pty master) as a transport; takes ownership.
std::unique_ptr<Transport> fdTransport(int fd, std::string description);

}  // namespace romscope::ndi
