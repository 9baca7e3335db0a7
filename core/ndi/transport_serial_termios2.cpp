// Arbitrary serial rates (14400, 1228739, …) through Linux's termios2 / BOTHER. This file is its
// own translation unit because <asm/termbits.h> defines a struct termios of its own that clashes
// with glibc's <termios.h>; nothing here may include <termios.h>.
#include <asm/termbits.h>
#include <cerrno>
#include <sys/ioctl.h>

#include "core/ndi/fd_io.h"

namespace romscope::ndi::detail {

int setArbitraryBaud(int fd, int baud, int* actual_baud) {
  if (baud <= 0) return EINVAL;
  struct termios2 tio {};
  if (::ioctl(fd, TCGETS2, &tio) != 0) return errno;
  // CIBAUD 0: the input speed follows the output speed.
  tio.c_cflag &= ~(CBAUD | CIBAUD);
  tio.c_cflag |= BOTHER;
  tio.c_ospeed = static_cast<speed_t>(baud);
  tio.c_ispeed = static_cast<speed_t>(baud);
  if (::ioctl(fd, TCSETS2, &tio) != 0) return errno;
  struct termios2 back {};
  if (::ioctl(fd, TCGETS2, &back) != 0) return errno;
  if (actual_baud) *actual_baud = static_cast<int>(back.c_ospeed);
  return 0;
}

}  // namespace romscope::ndi::detail
