// Tests core/acquisition/recording_player.cpp, the one replay door: frames come out in order,
// each once, when the play head reaches them; pause, speed, seek with its lead-in and jump flag.
#include "core/acquisition/recording_player.h"

#include <doctest/doctest.h>

using namespace romscope;

namespace {

// 61 frames at 10 Hz: 0 … 6 s, device frame numbers 100 …
Recording tenHertz() {
  Recording r;
  for (int i = 0; i <= 60; ++i) {
    TrackerFrame f{};
    f.device_frame = 100 + i;
    f.host_time_ns = 5'000'000'000LL + i * 100'000'000LL;
    r.frames.push_back(f);
  }
  return r;
}

std::vector<long> drain(RecordingPlayer& p) {
  std::vector<long> out;
  TrackerFrame f{};
  while (p.nextDue(&f)) out.push_back(static_cast<long>(f.device_frame));
  return out;
}

}  // namespace

TEST_CASE("frames come out when the play head reaches them, each once, in order") {
  RecordingPlayer p(tenHertz());
  CHECK(p.duration() == doctest::Approx(6.0));
  CHECK(drain(p) == std::vector<long>{100});  // the first frame is due at 0
  p.advance(0.25);
  CHECK(drain(p) == std::vector<long>{101, 102});
  CHECK(drain(p).empty());
  p.setSpeed(2.0);
  p.advance(0.5);  // 1 s of the recording
  CHECK(drain(p) == std::vector<long>{103, 104, 105, 106, 107, 108, 109, 110, 111, 112});
  p.setPaused(true);
  p.advance(10);
  CHECK(drain(p).empty());
  CHECK(p.position() == doctest::Approx(1.25));
  p.setPaused(false);
  p.advance(100);  // clamps at the end
  CHECK(p.position() == doctest::Approx(6.0));
  CHECK(drain(p).size() == 48);
  CHECK(p.finished());
  CHECK(p.played() == 61);
  CHECK_FALSE(p.takeJump());
}

TEST_CASE("seek: the play head jumps, replay resumes 2 s before it, the jump is told once") {
  RecordingPlayer p(tenHertz());
  p.advanceTo(6.0);
  CHECK(drain(p).size() == 61);
  p.seek(4.0);
  CHECK(p.position() == doctest::Approx(4.0));
  CHECK(p.takeJump());
  CHECK_FALSE(p.takeJump());
  const std::vector<long> again = drain(p);
  REQUIRE(again.size() == 21);  // 2.0 s … 4.0 s
  CHECK(again.front() == 120);
  CHECK(again.back() == 140);
  p.seek(-3);  // clamps: from the start
  CHECK(drain(p) == std::vector<long>{100});
  p.seek(1.0, 0.0);
  CHECK(drain(p) == std::vector<long>{110});
}

TEST_CASE("an empty recording plays nothing") {
  RecordingPlayer p{Recording{}};
  CHECK(p.duration() == 0);
  CHECK(p.finished());
  p.advance(1);
  p.seek(3);
  TrackerFrame f{};
  CHECK_FALSE(p.nextDue(&f));
}
