// Every number on the command line is checked (app/number_checks.h): NaN, infinities and values
// outside what the joint or the device allows are refused with exit 2 and a message naming the
// option and the allowed range, before anything runs (`measure --seconds nan` never ended,
// `--neutral-seconds 1e308` was accepted).
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "run_romscope.h"

namespace {

using romscope::test::Result;
using romscope::test::runRomscope;

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

struct Refusal {
  std::string args;     // the command line
  std::string option;   // the option the message must name
  std::string allowed;  // the range it must state
};

void checkRefused(const Refusal& c) {
  const Result r = runRomscope(c.args);
  CAPTURE(c.args);
  CAPTURE(r.err);
  CHECK(r.code == 2);
  CHECK(has(r.err, c.option));
  CHECK(has(r.err, c.allowed));
}

const std::string kMeasure = "measure --device sim --joint elbow --side right --output - ";

}  // namespace

TEST_CASE("numbers: NaN and infinities are refused, naming the option and its range") {
  const std::vector<Refusal> cases = {
      {kMeasure + "--seconds nan", "--seconds", "from 0 to 86400 s"},
      {kMeasure + "--seconds inf", "--seconds", "from 0 to 86400 s"},
      {kMeasure + "--neutral-seconds 1e308", "--neutral-seconds", "from 0.1 to 60 s"},
      {kMeasure + "--stillness-deg nan", "--stillness-deg", "from 0.1 to 90°"},
      {kMeasure + "--max-residual-mm -inf", "--max-residual-mm", "from 0.01 to 100 mm"},
      {kMeasure + "--replay-speed nan", "--replay-speed", "from 0 to 1000"},
      {kMeasure + "--reach-percent nan", "--reach-percent", "from 5 to 100%"},
      {kMeasure + "--misalign-deg nan", "--misalign-deg", "from 0 to 90°"},
      {kMeasure + "--igtl 18944 --igtl-rate inf", "--igtl-rate", "from 0 to 1000 Hz"},
      {"record --device sim --seconds nan --output x.rsrec", "--seconds", "from 0.1 to 86400 s"},
      {"pivot --device sim --pointer p.json --seconds nan --output p2.json", "--seconds",
       "from 0.5 to 3600 s"},
      {"demo --speed nan", "--speed", "from 0 to 100"},
      {"accuracy --window-s nan", "--window-s", "from 0.05 to 60 s"},
      {"accuracy --noise-model white --noise-mm inf", "--noise-mm", "from 0 to 10 mm"},
      {"accuracy --jitter-tau-s nan", "--jitter-tau-s", "from 0 to 10 s"},
      {"synth --noise-mm nan --output-dir d", "--noise-mm", "from 0 to 10 mm"},
      {"sim --pty --corrupt nan", "--corrupt", "from 0 to 1"},
      {"sim --pty --seconds inf", "--seconds", "from 0 to 86400 s"},
      {"analyze x.trc --joint elbow --side right --noise-mm nan --output -", "--noise-mm",
       "from 0 to 10 mm"},
      {"calibrate s.trc --markerset m.json --still-mm nan --output c.json", "--still-mm",
       "from 0.1 to 100 mm"},
  };
  for (const Refusal& c : cases) checkRefused(c);
}

TEST_CASE("numbers: values past what the device or the joint allows are refused") {
  const std::vector<Refusal> cases = {
      {kMeasure + "--seconds -1", "--seconds", "from 0 to 86400 s"},
      {kMeasure + "--neutral-seconds 0", "--neutral-seconds", "from 0.1 to 60 s"},
      {kMeasure + "--seed -1", "--seed", "from 0 to 4294967295"},
      {"sim --pty --stall 1.5", "--stall", "from 0 to 1"},
      {"sim --pty --stall-ms 1e9", "--stall-ms", "from 0 to 60000 ms"},
      {"--screenshot x.png --frames 1e300", "--frames", "from 1 to 100000"},
      {"bench render --frames 0", "--frames", "from 1 to 1000000"},
      {"accuracy --trials 1e9", "--trials", "from 1 to 1000"},
  };
  for (const Refusal& c : cases) checkRefused(c);
}

TEST_CASE("numbers: values at the ends of their range still run") {
  const Result r = runRomscope("demo --speed 0 --seed 4294967295");
  CAPTURE(r.err);
  CHECK(r.code == 0);
  CHECK(has(r.out, "supination"));
  const Result grade = runRomscope(
      "grade --joint wrist --rom flexion=180,extension=-180,"
      "radial_deviation=0,ulnar_deviation=0 --sd flexion=90");
  CAPTURE(grade.err);
  CHECK(grade.code == 0);
}
