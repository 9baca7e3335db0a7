// analyze, convert and export write exactly what they wrote before they were made fast (issue 22):
// every case of tests/data/io/golden/cases.txt is run as a user runs it, and its output file and
// its standard error (with the exit code) are compared byte for byte with expected/, which
// make_expected.sh wrote with the implementation before the change. The inputs cover gaps, NaN
// cells, a 0 0 0 sample, a row without markers, displaced markers (flagged frames), one and two
// carriers, a calibration (both zeros), a marker set, C3D in and out, and a recording's export.
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "support/run_romscope.h"

namespace fs = std::filesystem;

namespace {

const fs::path kGolden = fs::path(ROMSCOPE_TEST_DATA_DIR) / "io" / "golden";

struct GoldenCase {
  std::string name, args;
};

std::vector<GoldenCase> goldenCases() {
  std::ifstream in(kGolden / "cases.txt");
  REQUIRE_MESSAGE(in, "cannot read ", (kGolden / "cases.txt").string());
  std::vector<GoldenCase> out;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    const std::size_t tab = line.find('\t');
    REQUIRE_MESSAGE(tab != std::string::npos, "cases.txt: no tab in '", line, "'");
    out.push_back({line.substr(0, tab), line.substr(tab + 1)});
  }
  return out;
}

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

// The first byte where two texts differ, with the line it is on, for the failure message.
std::string firstDifference(const std::string& got, const std::string& want) {
  std::size_t i = 0;
  while (i < got.size() && i < want.size() && got[i] == want[i]) ++i;
  const std::size_t line_start = want.rfind('\n', i == 0 ? 0 : i - 1);
  const std::size_t from = line_start == std::string::npos ? 0 : line_start + 1;
  const auto lineAt = [&](const std::string& s) {
    return s.substr(from, s.find('\n', from) - from);
  };
  std::ostringstream m;
  m << "first difference at byte " << i << " (sizes " << got.size() << " and " << want.size()
    << ")\n  got:  " << lineAt(got) << "\n  want: " << lineAt(want);
  return m.str();
}

}  // namespace

TEST_CASE("analyze, convert and export write byte for byte what they wrote before (golden)") {
  const std::vector<GoldenCase> cases = goldenCases();
  REQUIRE(cases.size() >= 10);
  const fs::path out = romscope::test::scratchDir() / "golden";
  fs::create_directories(out);
  for (const GoldenCase& c : cases) {
    CAPTURE(c.name);
    fs::remove(out / c.name);
    const std::string args = replaceAll(c.args, "@OUT@", out.string());
    const romscope::test::Result r =
        romscope::test::runRomscope(args, "cd '" + kGolden.string() + "' &&");
    const std::string err =
        "exit " + std::to_string(r.code) + "\n" + replaceAll(r.err, out.string(), "@OUT@");
    const std::string want_err = romscope::test::slurp(kGolden / "expected" / (c.name + ".err"));
    const bool same_err = err == want_err;  // (not the whole texts in the failure message)
    CHECK_MESSAGE(same_err, "standard error: ", firstDifference(err, want_err));
    const std::string got = romscope::test::slurp(out / c.name);
    const std::string want = romscope::test::slurp(kGolden / "expected" / c.name);
    REQUIRE_MESSAGE(!want.empty(), "no expected/", c.name);
    const bool same = got == want;
    CHECK_MESSAGE(same, c.name, ": ", firstDifference(got, want));
  }
}
