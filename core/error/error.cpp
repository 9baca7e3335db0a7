#include "core/error/error.h"

namespace romscope {

namespace {

struct KindRow {
  ErrorKind kind;
  const char* name;
  int exit_code;
};

// The one exit-code table (docs/errors.md). 0 is success; these codes are documented and
// scripts depend on them: change them only together with the docs.
constexpr KindRow kKinds[] = {
    {ErrorKind::Input, "input", 1},
    {ErrorKind::Usage, "usage", 2},
    {ErrorKind::Device, "device", 1},
    {ErrorKind::Store, "store", 1},
    {ErrorKind::Calibration, "calibration", 1},
    {ErrorKind::Grade, "grade", 1},
    {ErrorKind::Stream, "stream", 1},
    {ErrorKind::Signing, "signing", 1},
    {ErrorKind::Display, "display", 1},
    {ErrorKind::Internal, "internal", 1},
};

const KindRow& row(ErrorKind kind) {
  for (const KindRow& r : kKinds)
    if (r.kind == kind) return r;
  return kKinds[sizeof kKinds / sizeof kKinds[0] - 1];  // not reached: every kind has a row
}

}  // namespace

int exitCode(ErrorKind kind) {
  return row(kind).exit_code;
}

const char* kindName(ErrorKind kind) {
  return row(kind).name;
}

}  // namespace romscope
