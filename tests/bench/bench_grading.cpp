// The grading target: `grade` under 1 ms. A shoulder (six directions, the most there is) with the
// contralateral side and a predicted SD on every direction, so each one's ±2 SD is looked up too;
// then the same result as JSON, and a stored exam's trials turned into a request.
#include <benchmark/benchmark.h>

#include "core/grading/exam_grading.h"
#include "core/grading/grade.h"
#include "core/grading/grade_json.h"

namespace {

using namespace romscope;

GradeRequest shoulder() {
  GradeRequest r;
  r.joint = Joint::Shoulder;
  r.injured.rom_deg = {{"flexion", 150.4},          {"extension", 30.6},
                       {"abduction", 120.2},        {"adduction", 20.5},
                       {"internal_rotation", 40.8}, {"external_rotation", 50.3}};
  for (const auto& entry : r.injured.rom_deg) r.injured.sd_deg[entry.first] = 1.5;
  r.injured.muscle["abduction"] = 4;
  r.contralateral = SideReadings{};
  r.contralateral->rom_deg = {{"flexion", 175},          {"extension", 50},
                              {"abduction", 175},        {"adduction", 45},
                              {"internal_rotation", 70}, {"external_rotation", 85}};
  return r;
}

void BM_Grade_Cn2016_Shoulder(benchmark::State& state) {
  const GradeRequest r = shoulder();
  for (auto _ : state) benchmark::DoNotOptimize(gradeCn2016(r));
}
BENCHMARK(BM_Grade_Cn2016_Shoulder)->Unit(benchmark::kMicrosecond);

void BM_Grade_Cn2016_Shoulder_Json(benchmark::State& state) {
  const GradeRequest r = shoulder();
  for (auto _ : state) benchmark::DoNotOptimize(gradeToJson(gradeCn2016(r)));
}
BENCHMARK(BM_Grade_Cn2016_Shoulder_Json)->Unit(benchmark::kMicrosecond);

void BM_Grade_Aaos_Shoulder(benchmark::State& state) {
  GradeRequest r = shoulder();
  r.standard = Standard::Aaos;
  for (auto _ : state) benchmark::DoNotOptimize(gradeAaos(r));
}
BENCHMARK(BM_Grade_Aaos_Shoulder)->Unit(benchmark::kMicrosecond);

// A bilateral shoulder exam: six directions × three passive trials × two sides.
void BM_Grade_FromExam_Shoulder(benchmark::State& state) {
  ExamRecord e;
  e.joint = Joint::Shoulder;
  e.protocol = Protocol::Bilateral;
  for (Side side : {Side::Right, Side::Left})
    for (const std::string& direction : gradedDirections(Joint::Shoulder))
      for (int trial = 1; trial <= 3; ++trial) {
        Measurement m;
        m.side = side;
        m.direction = direction;
        m.mode = ExamMode::Passive;
        m.trial = trial;
        m.min_deg = -20;
        m.max_deg = 60.0 + trial;
        m.rom_deg = m.max_deg;
        m.sd_deg = 1.2;
        e.measurements.push_back(m);
      }
  for (auto _ : state)
    benchmark::DoNotOptimize(gradeCn2016(gradeRequestFromExam(e, Standard::Cn2016)));
}
BENCHMARK(BM_Grade_FromExam_Shoulder)->Unit(benchmark::kMicrosecond);

}  // namespace
