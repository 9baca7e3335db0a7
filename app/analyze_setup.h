#pragma once
// What `romscope analyze` reads: which carriers, their layouts and TRC columns, the pipeline's
// configuration, and where the neutral comes from (the first frames, a static trial, or none
// with a calibration read from the anatomical zero).
#include <optional>
#include <vector>

#include "app/angle_choice.h"
#include "app/commands.h"
#include "core/io/marker_set.h"
#include "core/io/trc.h"
#include "core/measure/pipeline.h"

namespace romscope::app {

struct AnalyzeSetup {
  PipelineConfig config;
  std::vector<std::size_t> distal_cols, proximal_cols;  // columns of the motion file
  // The neutral: frames [0, neutral_frames) of neutral_trial (the motion itself or a static
  // trial); synthetic observations from the calibration's static pose; or none needed.
  std::optional<TrcData> static_trial;
  std::vector<std::size_t> static_distal_cols, static_proximal_cols;
  std::size_t neutral_frames = 0;
  std::optional<std::pair<CarrierObservation, CarrierObservation>> calibrated_neutral;
  std::string description;  // for the summary: "calibration CAL.json (anatomical zero)", …
};

AnalyzeSetup setupAnalyze(const AnalyzeOptions& options, const TrcData& motion,
                          const AngleChoice& angles);

CarrierObservation observe(const TrcData& trc, std::size_t frame,
                           const std::vector<std::size_t>& cols);

}  // namespace romscope::app
