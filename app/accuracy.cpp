// romscope accuracy: the seed paper's Table 1 protocol in simulation
// (core/measure/accuracy_study.h).
#include <cstdio>

#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "core/measure/accuracy_study.h"

namespace romscope::app {
namespace {

nlohmann::json errorsJson(const SolverErrors& e) {
  return {{"mean_deg", e.mean_deg}, {"variance_deg2", e.variance_deg2}, {"max_deg", e.max_deg}};
}

void printJson(const AccuracyReport& r) {
  nlohmann::json groups = nlohmann::json::array();
  for (const auto& g : r.groups) {
    nlohmann::json trials = nlohmann::json::array();
    for (const auto& t : g.trials)
      trials.push_back({{"target_deg", t.target_deg},
                        {"closed_form_deg", t.closed_form_deg},
                        {"gauss_newton_deg", t.gauss_newton_deg}});
    groups.push_back({{"name", g.name},
                      {"motion", g.motion},
                      {"trials", static_cast<int>(g.trials.size())},
                      {"solver", "closed_form"},
                      {"mean_deg", g.closed_form.mean_deg},
                      {"variance_deg2", g.closed_form.variance_deg2},
                      {"max_deg", g.closed_form.max_deg},
                      {"gauss_newton", errorsJson(g.gauss_newton)},
                      {"max_solver_difference_deg", g.max_solver_difference_deg},
                      {"predicted_frame_sd_deg", g.predicted_frame_sd_deg},
                      {"observed_frame_sd_deg", g.observed_frame_sd_deg},
                      {"predicted_reading_sd_deg", g.predicted_reading_sd_deg},
                      {"readings", trials}});
  }
  const nlohmann::json out = {
      {"protocol",
       "virtual protractor, single carrier, sequence ZYX (paper mode); neutral and each "
       "reading = mean of a still window"},
      {"noise_model", r.noise_model},
      {"noise_rms3d_mm", r.config.noise_rms3d_mm},
      {"rate_hz", r.config.rate_hz},
      {"window_s", r.config.window_s},
      {"seed", r.config.seed},
      {"phantom", r.config.phantom.name},
      {"paper_max_deg", {{"A", 0.29}, {"B", 0.22}, {"C", 0.21}}},
      {"groups", groups}};
  std::printf("%s\n", out.dump(2).c_str());
}

void printTable(const AccuracyReport& r) {
  std::printf("romscope accuracy: the seed paper's protractor protocol (Table 1), in simulation\n");
  std::printf("  noise model: %s\n", r.noise_model.c_str());
  std::printf(
      "  phantom: 4-marker carrier, single-carrier Z-Y-X (paper mode); neutral and readings "
      "from %.1f s still windows at %.0f Hz; %d trials per group\n\n",
      r.config.window_s, r.config.rate_hz, r.config.trials_per_group);
  std::printf(
      "  group  motion                                    |error|, closed form        |error|, "
      "Gauss-Newton       paper max\n");
  std::printf(
      "                                                   mean    var     max         mean    var  "
      "   max\n");
  const double paper[3] = {0.29, 0.22, 0.21};
  for (std::size_t k = 0; k < 3; ++k) {
    const auto& g = r.groups[k];
    std::printf("  %-5s  %-40s  %.4f° %.5f %.4f°     %.4f° %.5f %.4f°     %.2f°\n", g.name.c_str(),
                g.motion.c_str(), g.closed_form.mean_deg, g.closed_form.variance_deg2,
                g.closed_form.max_deg, g.gauss_newton.mean_deg, g.gauss_newton.variance_deg2,
                g.gauss_newton.max_deg, paper[k]);
  }
  std::printf("\n  per-frame angle SD: predicted (first-order propagation) vs observed\n");
  for (const auto& g : r.groups)
    std::printf(
        "  %-5s  predicted %.4f°  observed %.4f°  (ratio %.3f)   one reading: predicted SD %.4f°   "
        "solvers differ by at most %.1e°\n",
        g.name.c_str(), g.predicted_frame_sd_deg, g.observed_frame_sd_deg,
        g.observed_frame_sd_deg / g.predicted_frame_sd_deg, g.predicted_reading_sd_deg,
        g.max_solver_difference_deg);
}

}  // namespace

int runAccuracy(const AccuracyOptions& o) {
  if (!(o.noise_mm >= 0) || o.noise_mm > 10) {
    std::fprintf(stderr, "romscope accuracy: --noise-mm must be between 0 and 10\n");
    return kExitUsage;
  }
  AccuracyConfig config;
  config.noise_rms3d_mm = o.noise_mm;
  config.trials_per_group = o.trials;
  config.seed = o.seed;
  const AccuracyReport report = runAccuracyStudy(config);
  if (o.json)
    printJson(report);
  else
    printTable(report);
  return kExitOk;
}

}  // namespace romscope::app
