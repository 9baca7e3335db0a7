#include "core/error/error.h"

#include <set>
#include <string>

#include <doctest/doctest.h>

using romscope::Error;
using romscope::ErrorKind;

namespace {
constexpr ErrorKind kAllKinds[] = {ErrorKind::Input,   ErrorKind::Usage,       ErrorKind::Device,
                                   ErrorKind::Store,   ErrorKind::Calibration, ErrorKind::Grade,
                                   ErrorKind::Stream,  ErrorKind::Signing,     ErrorKind::Display,
                                   ErrorKind::Internal};
}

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
