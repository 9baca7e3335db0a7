#include "core/error/error.h"

namespace romscope {

const char* kindName(ErrorKind kind) {
  switch (kind) {
    case ErrorKind::Input:
      return "input";
    case ErrorKind::Usage:
      return "usage";
    case ErrorKind::Device:
      return "device";
    case ErrorKind::Store:
      return "store";
    case ErrorKind::Calibration:
      return "calibration";
    case ErrorKind::Grade:
      return "grade";
    case ErrorKind::Stream:
      return "stream";
    case ErrorKind::Signing:
      return "signing";
    case ErrorKind::Display:
      return "display";
    case ErrorKind::Internal:
      return "internal";
  }
  return "internal";  // not reached: every kind has a name
}

}  // namespace romscope
