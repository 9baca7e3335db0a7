#include "core/error/error.h"

#include <set>
#include <string>

#include <doctest/doctest.h>

#include "core/calibration/calibration_error.h"
#include "core/grading/grade.h"
#include "core/io/input_error.h"
#include "core/io/output_file.h"
#include "core/ndi/session.h"
#include "core/records/store.h"
#include "core/sign/signing_key.h"
#include "core/stream/igtl_server.h"

using romscope::Error;
using romscope::ErrorKind;

namespace {
constexpr ErrorKind kAllKinds[] = {ErrorKind::Input,   ErrorKind::Usage,       ErrorKind::Device,
                                   ErrorKind::Store,   ErrorKind::Calibration, ErrorKind::Grade,
                                   ErrorKind::Stream,  ErrorKind::Signing,     ErrorKind::Display,
                                   ErrorKind::Internal};

ErrorKind kindOf(const Error& error) {
  return error.kind();
}
}  // namespace

TEST_CASE("error: a usage error exits 2, every other kind 1 (the documented codes)") {
  for (ErrorKind kind : kAllKinds) {
    CAPTURE(romscope::kindName(kind));
    CHECK(romscope::exitCode(kind) == (kind == ErrorKind::Usage ? 2 : 1));
  }
}

TEST_CASE("error: each kind has its own name") {
  std::set<std::string> names;
  for (ErrorKind kind : kAllKinds) names.insert(romscope::kindName(kind));
  CHECK(names.size() == std::size(kAllKinds));
  CHECK(std::string(romscope::kindName(ErrorKind::Input)) == "input");
  CHECK(std::string(romscope::kindName(ErrorKind::Usage)) == "usage");
  CHECK(std::string(romscope::kindName(ErrorKind::Stream)) == "stream");
  CHECK(std::string(romscope::kindName(ErrorKind::Internal)) == "internal");
}

TEST_CASE("error: the message names the source and the line it carries") {
  const Error plain(ErrorKind::Device, "no reply");
  CHECK(std::string(plain.what()) == "no reply");
  CHECK(plain.source().empty());
  CHECK(plain.line() == 0);

  const Error sourced(ErrorKind::Input, "a.trc", "no markers");
  CHECK(std::string(sourced.what()) == "a.trc: no markers");
  CHECK(sourced.source() == "a.trc");

  const Error lined(ErrorKind::Input, "a.trc", 7, "3 columns, 6 expected");
  CHECK(std::string(lined.what()) == "a.trc:7: 3 columns, 6 expected");
  CHECK(lined.line() == 7);
  CHECK(lined.kind() == ErrorKind::Input);
}

TEST_CASE("error: a romscope::Error is still caught as std::runtime_error") {
  bool caught = false;
  try {
    throw Error(ErrorKind::Store, "locked");
  } catch (const std::runtime_error& e) {
    caught = std::string(e.what()) == "locked";
  }
  CHECK(caught);
}

TEST_CASE("vocabulary: each exception type has its kind") {
  CHECK(kindOf(romscope::InputError("a.trc", "bad")) == ErrorKind::Input);
  CHECK(kindOf(romscope::UsageError("bad")) == ErrorKind::Usage);
  CHECK(kindOf(romscope::OutputRefused("bad")) == ErrorKind::Usage);
  CHECK(kindOf(romscope::ndi::SessionError("bad")) == ErrorKind::Device);
  CHECK(kindOf(romscope::StoreError("bad")) == ErrorKind::Store);
  CHECK(kindOf(romscope::CalibrationError("bad")) == ErrorKind::Calibration);
  CHECK(kindOf(romscope::GradeError("bad")) == ErrorKind::Grade);
  CHECK(kindOf(romscope::IgtlError("bad")) == ErrorKind::Stream);
  CHECK(kindOf(romscope::sign::SigningError("bad")) == ErrorKind::Signing);
}

TEST_CASE("vocabulary: an input error keeps its source and line") {
  const romscope::InputError e("walk.trc", 12, "3 columns, 6 expected");
  CHECK(std::string(e.what()) == "walk.trc:12: 3 columns, 6 expected");
  CHECK(e.source() == "walk.trc");
  CHECK(e.line() == 12);
}
