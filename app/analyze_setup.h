#pragma once
// `romscope analyze`'s options mapped onto the core setup (core/measure/trial_setup.h): which
// carriers, and where the neutral comes from (the first frames, a static trial, or none with a
// calibration read from the anatomical zero).
#include <optional>
#include <vector>

#include "app/angle_choice.h"
#include "app/commands.h"
#include "core/io/trc.h"
#include "core/measure/trial_setup.h"

namespace romscope::app {

struct AnalyzeSetup {
  TrialSetup trial;  // config, columns, the neutral window, the gates and why
  // the neutral: frames [0, trial.neutral_frames) of the static trial (or of the motion);
  // synthetic observations from the calibration's static pose; or none needed.
  std::optional<TrcData> static_trial;
  std::optional<std::pair<CarrierObservation, CarrierObservation>> calibrated_neutral;
};

AnalyzeSetup setupAnalyze(const AnalyzeOptions& options, const TrcData& motion,
                          const AngleChoice& angles);

}  // namespace romscope::app
