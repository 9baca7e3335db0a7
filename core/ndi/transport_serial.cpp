// Serial transport (termios): a USB-serial adapter, an on-board UART or a pseudo-terminal.
// The fd stays O_NONBLOCK for its whole life and every wait is a poll (fd_io.h).
#include <cerrno>
#include <cstdlib>
#include <fcntl.h>
#include <stdexcept>
#include <string>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <termios.h>
#include <unistd.h>
#include <utility>

#include "core/error/error.h"
#include "core/ndi/fd_io.h"
#include "core/ndi/transport.h"

namespace romscope::ndi {
namespace {

using detail::errnoText;
using detail::UniqueFd;

// Rates with a termios B-constant; anything else goes through termios2 (BOTHER).
speed_t standardSpeed(int baud) {
  switch (baud) {
    case 50:
      return B50;
    case 75:
      return B75;
    case 110:
      return B110;
    case 134:
      return B134;
    case 150:
      return B150;
    case 200:
      return B200;
    case 300:
      return B300;
    case 600:
      return B600;
    case 1200:
      return B1200;
    case 1800:
      return B1800;
    case 2400:
      return B2400;
    case 4800:
      return B4800;
    case 9600:
      return B9600;
    case 19200:
      return B19200;
    case 38400:
      return B38400;
    case 57600:
      return B57600;
    case 115200:
      return B115200;
    case 230400:
      return B230400;
    case 460800:
      return B460800;
    case 500000:
      return B500000;
    case 576000:
      return B576000;
    case 921600:
      return B921600;
    case 1000000:
      return B1000000;
    case 1152000:
      return B1152000;
    case 1500000:
      return B1500000;
    case 2000000:
      return B2000000;
    case 2500000:
      return B2500000;
    case 3000000:
      return B3000000;
    case 3500000:
      return B3500000;
    case 4000000:
      return B4000000;
    default:
      return 0;  // B0 ("hang up") is never a rate we set
  }
}

// Whether fd is a pseudo-terminal. Decided by the device number, which the kernel fixes
// (Documentation/admin-guide/devices.txt) and which does not depend on the path the user typed
// (a symlink such as /tmp/ndi-emulator → /dev/pts/3 is still recognised): UNIX98 pty slaves
// (/dev/pts/N) are majors 136–143, UNIX98 masters 128–135, /dev/ptmx is 5:2, and the legacy BSD
// ptys are majors 2 (masters) and 3 (slaves). Real serial ports are other majors (ttyS 4,
// ttyUSB 188, ttyACM 166, …).
bool isPseudoTerminal(int fd) {
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISCHR(st.st_mode)) return false;
  const unsigned maj = major(st.st_rdev);
  const unsigned min = minor(st.st_rdev);
  return (maj >= 136 && maj <= 143) || (maj >= 128 && maj <= 135) || maj == 2 || maj == 3 ||
         (maj == 5 && min == 2);
}

// A driver may only get close to an odd rate (an FTDI chip gives 1200000 for 1228739); a UART
// link tolerates a few percent of mismatch, so anything within 3 % counts as set.
bool closeEnough(int wanted, int actual) {
  return std::abs(static_cast<long long>(actual) - wanted) * 100 <= 3LL * wanted;
}

class SerialTransport final : public detail::FdTransport {
 public:
  SerialTransport(UniqueFd fd, std::string path, const termios& saved, bool is_pty)
      : FdTransport(std::move(fd), path), path_(std::move(path)), saved_(saved), is_pty_(is_pty) {}

  ~SerialTransport() override {
    // Bounded: close() on a tty waits for unsent output (up to 30 s on a serial port), so a
    // stuck line is flushed instead. Then the settings found at open are put back.
    if (!detail::waitOutputDrained(fd(), 500)) ::tcflush(fd(), TCOFLUSH);
    ::tcsetattr(fd(), TCSANOW, &saved_);
  }

  // A pty cannot carry a break (Linux accepts tcsendbreak on it and does nothing), so there it
  // is refused rather than pretended.
  bool sendBreak() override { return !is_pty_ && ::tcsendbreak(fd(), 0) == 0; }

  // Changes the host side's rate at once (TCSANOW), after waiting (up to 1 s) for bytes already
  // written to leave the kernel. True when the driver reports the rate (or one within 3 %).
  // On a pty every rate is accepted and stored, and has no effect on the data.
  bool setBaudRate(int baud) override {
    if (baud <= 0) return false;
    detail::waitOutputDrained(fd(), 1000);
    if (const speed_t speed = standardSpeed(baud); speed != 0) {
      termios tio{};
      if (::tcgetattr(fd(), &tio) != 0) return false;
      tio.c_cflag &= ~CIBAUD;  // input speed follows output speed
      if (::cfsetspeed(&tio, speed) != 0) return false;
      if (::tcsetattr(fd(), TCSANOW, &tio) != 0) return false;
      termios back{};
      if (::tcgetattr(fd(), &back) != 0 || ::cfgetospeed(&back) != speed) return false;
    } else {
      int actual = 0;
      if (detail::setArbitraryBaud(fd(), baud, &actual) != 0) return false;
      if (!closeEnough(baud, actual)) return false;
    }
    baud_ = baud;
    return true;
  }

  bool canBreak() const override { return !is_pty_; }
  bool canChangeBaud() const override { return true; }
  void discardInput() override { ::tcflush(fd(), TCIFLUSH); }
  std::string describe() const override { return path_ + " at " + std::to_string(baud_) + " baud"; }

 private:
  std::string path_;
  termios saved_;
  bool is_pty_;
  int baud_ = 9600;
};

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw Error(ErrorKind::Device, "serial port " + path + ": " + what);
}

}  // namespace

std::unique_ptr<Transport> openSerial(const std::string& path) {
  if (path.empty()) throw Error(ErrorKind::Device, "serial port: no path given");
  UniqueFd fd(::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC));
  if (!fd) {
    const int err = errno;
    std::string msg = "cannot open serial port " + path + ": " + errnoText(err);
    if (err == EACCES || err == EPERM) {
      msg +=
          " (add your user to the dialout group: sudo usermod -aG dialout $USER, then log in "
          "again)";
    } else if (err == EBUSY) {
      msg += " (it is in use by another program)";
    }
    throw Error(ErrorKind::Device, msg);
  }
  if (::isatty(fd.get()) != 1) fail(path, "not a serial port (not a terminal device)");

  // Two advisory locks, both tied to this open file description: flock (what other romscope
  // instances and most Linux tools check) and an OFD write lock, which conflicts with the classic
  // fcntl lock that ndicapi-based programs (Plus, scikit-surgerynditracker) take. A file system
  // that supports neither is not an error.
  if (::flock(fd.get(), LOCK_EX | LOCK_NB) != 0 && errno == EWOULDBLOCK) {
    fail(path, "is in use by another program");
  }
  struct flock lk {};
  lk.l_type = F_WRLCK;
  lk.l_whence = SEEK_SET;
  if (::fcntl(fd.get(), F_OFD_SETLK, &lk) != 0 && (errno == EAGAIN || errno == EACCES)) {
    fail(path, "is in use by another program");
  }

  termios saved{};
  if (::tcgetattr(fd.get(), &saved) != 0)
    fail(path, "cannot read its settings: " + errnoText(errno));
  termios tio = saved;
  ::cfmakeraw(&tio);  // no echo, no canonical mode, no signals, 8 bits, no parity, VMIN 1
  tio.c_cflag &= ~(CSIZE | PARENB | CSTOPB | CRTSCTS | CIBAUD);
  tio.c_cflag |= CS8 | CLOCAL | CREAD;
  tio.c_iflag &= ~(IXON | IXOFF | IXANY);
  // VMIN 1 keeps "no data" an EAGAIN on this non-blocking fd, so read() == 0 means hang-up.
  tio.c_cc[VMIN] = 1;
  tio.c_cc[VTIME] = 0;
  if (::cfsetspeed(&tio, B9600) != 0 || ::tcsetattr(fd.get(), TCSANOW, &tio) != 0) {
    fail(path, "cannot set 9600 8N1 raw: " + errnoText(errno));
  }
  ::tcflush(fd.get(), TCIOFLUSH);  // nothing from before this session
  const bool pty = isPseudoTerminal(fd.get());
  return std::make_unique<SerialTransport>(std::move(fd), path, saved, pty);
}

}  // namespace romscope::ndi
