#include "core/measure/angle_batch.h"

#include <algorithm>
#include <string>

#include "core/io/parallel.h"
#include "core/measure/angle_csv.h"
#include "core/measure/trial_setup.h"

namespace romscope {
namespace {

// One thread's share of a round: its copy of the pipeline, its block's text and ROM.
struct Worker {
  MeasurementPipeline pipeline;
  std::string rows;
  AngleBatchTotals totals;
};

void processBlock(Worker& w, const TrcData& trial, const AngleBatchColumns& c, std::size_t begin,
                  std::size_t end) {
  MeasurementPipeline& p = w.pipeline;
  const JointPreset* preset = p.config().preset ? &*p.config().preset : nullptr;
  const bool two = p.twoCarrier();
  p.resetRom();
  w.rows.clear();
  for (std::size_t f = begin; f < end; ++f) {
    const CarrierObservation d = observeCarrier(trial, f, *c.distal);
    AngleFrame a;
    if (two) {
      const CarrierObservation prox = observeCarrier(trial, f, *c.proximal);
      a = p.process(d, &prox, trial.frame_numbers[f], trial.times_s[f]);
    } else {
      a = p.process(d, nullptr, trial.frame_numbers[f], trial.times_s[f]);
    }
    w.totals.valid += a.valid ? 1 : 0;
    ++w.totals.reasons[static_cast<std::size_t>(a.reason)];
    appendAngleCsvRow(w.rows, preset, two, trial.frame_numbers[f], trial.times_s[f], a);
  }
}

}  // namespace

AngleBatchTotals processTrialAngles(MeasurementPipeline& pipeline, const TrcData& trial,
                                    const AngleBatchColumns& columns,
                                    const std::function<void(std::string_view)>& write,
                                    const AngleBatchOptions& options) {
  const std::size_t frames = trial.frameCount();
  const std::size_t block = std::max<std::size_t>(1, options.block_frames);
  const std::size_t blocks = (frames + block - 1) / block;
  const std::size_t threads = std::min<std::size_t>(workerThreads(options.threads), blocks);
  std::vector<Worker> workers(threads, Worker{pipeline, {}, {}});
  for (Worker& w : workers) w.rows.reserve(block * 256);
  for (std::size_t first = 0; first < blocks; first += threads) {
    const std::size_t round = std::min(threads, blocks - first);
    runInParallel(round, [&](std::size_t t) {
      const std::size_t b = first + t;
      processBlock(workers[t], trial, columns, b * block, std::min(frames, (b + 1) * block));
    });
    for (std::size_t t = 0; t < round; ++t) {  // in frame order
      write(workers[t].rows);
      pipeline.mergeRom(workers[t].pipeline.rom());
    }
  }
  AngleBatchTotals totals;
  for (const Worker& w : workers) {
    totals.valid += w.totals.valid;
    for (std::size_t r = 0; r < totals.reasons.size(); ++r)
      totals.reasons[r] += w.totals.reasons[r];
  }
  return totals;
}

}  // namespace romscope
