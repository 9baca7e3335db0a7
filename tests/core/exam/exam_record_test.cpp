// Tests core/exam/exam_record.cpp: the names and parsers of the exam record's enums.
#include "core/exam/exam_record.h"

#include <doctest/doctest.h>

using namespace romscope;

TEST_CASE("exam modes and protocols round-trip through their names") {
  for (ExamMode m : {ExamMode::Active, ExamMode::Passive})
    CHECK(parseExamMode(examModeName(m)) == m);
  CHECK(examModeName(ExamMode::Passive) == "passive");
  CHECK(parseExamMode("Active") == ExamMode::Active);
  CHECK_FALSE(parseExamMode("resisted"));
  for (Protocol p : {Protocol::Unilateral, Protocol::Bilateral})
    CHECK(parseProtocol(protocolName(p)) == p);
  CHECK(protocolName(Protocol::Bilateral) == "bilateral");
  CHECK(parseProtocol("BILATERAL") == Protocol::Bilateral);
  CHECK_FALSE(parseProtocol("both"));
}

TEST_CASE("muscle grades: M0–M5 or 0–5, nothing else") {
  CHECK(parseMuscleGrade("M4") == 4);
  CHECK(parseMuscleGrade("m0") == 0);
  CHECK(parseMuscleGrade("5") == 5);
  CHECK_FALSE(parseMuscleGrade("M6"));
  CHECK_FALSE(parseMuscleGrade("6"));
  CHECK_FALSE(parseMuscleGrade("-1"));
  CHECK_FALSE(parseMuscleGrade("M"));
  CHECK_FALSE(parseMuscleGrade("M44"));
  CHECK_FALSE(parseMuscleGrade(""));
  CHECK_FALSE(parseMuscleGrade("4+"));
  CHECK(muscleGradeName(3) == "M3");
  for (int g = 0; g <= 5; ++g) CHECK(parseMuscleGrade(muscleGradeName(g)) == g);
}
