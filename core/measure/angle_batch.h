#pragma once
// Every frame of a labeled trial through the pipeline and into the angle CSV, on every core
// (`romscope analyze`): frames in blocks, each block processed by a copy of the pipeline (after
// its neutral) and formatted by appendAngleCsvRow on its own thread; the blocks are written in
// order and their ROM captures merged in order, so rows, ROM and counts are exactly those of
// processing the frames one by one.
#include <array>
#include <cstddef>
#include <functional>
#include <string_view>
#include <vector>

#include "core/io/trc.h"
#include "core/measure/pipeline.h"

namespace romscope {

struct AngleBatchColumns {
  const std::vector<std::size_t>* distal = nullptr;
  const std::vector<std::size_t>* proximal = nullptr;  // two-carrier mode
};

struct AngleBatchTotals {
  long valid = 0;
  std::array<long, 7> reasons{};  // frames per InvalidReason
};

struct AngleBatchOptions {
  unsigned threads = 0;             // 0: one per core
  std::size_t block_frames = 8192;  // frames per block (a thread's share of one round)
};

// Processes every frame of trial with copies of pipeline, calls write(rows) for each block in
// frame order, and merges the blocks' ROM into pipeline.
AngleBatchTotals processTrialAngles(MeasurementPipeline& pipeline, const TrcData& trial,
                                    const AngleBatchColumns& columns,
                                    const std::function<void(std::string_view)>& write,
                                    const AngleBatchOptions& options = {});

}  // namespace romscope
