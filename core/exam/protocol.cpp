#include "core/exam/protocol.h"

#include <algorithm>

namespace romscope {
namespace {

int trialsDone(const std::vector<Measurement>& measurements, Side side, const std::string& slug,
               ExamMode mode) {
  return static_cast<int>(
      std::count_if(measurements.begin(), measurements.end(), [&](const Measurement& m) {
        return m.side == side && m.direction == slug && m.mode == mode;
      }));
}

// The neck and the waist are midline: their "sides" only name directions, so a bilateral exam
// of them is the one side.
std::vector<Side> protocolSides(const ProtocolSpec& spec) {
  const bool midline = spec.joint == Joint::Neck || spec.joint == Joint::Waist;
  if (spec.protocol == Protocol::Unilateral || midline) return {spec.side};
  return {spec.side, otherSide(spec.side)};
}

}  // namespace

std::vector<ProtocolItem> protocolChecklist(const ProtocolSpec& spec,
                                            const std::vector<Measurement>& measurements) {
  std::vector<ExamMode> modes;
  if (spec.active) modes.push_back(ExamMode::Active);
  if (spec.passive) modes.push_back(ExamMode::Passive);
  std::vector<ProtocolItem> out;
  for (Side side : protocolSides(spec))
    for (const Direction& d : jointDirections(jointPreset(spec.joint, side, AngleMode::Isb)))
      for (ExamMode mode : modes)
        out.push_back({side, d, mode, trialsDone(measurements, side, d.slug, mode), spec.trials});
  return out;
}

std::vector<ProtocolItem> protocolMissing(const ProtocolSpec& spec,
                                          const std::vector<Measurement>& measurements) {
  std::vector<ProtocolItem> out = protocolChecklist(spec, measurements);
  std::erase_if(out, [](const ProtocolItem& item) { return item.complete(); });
  return out;
}

std::optional<Measurement> bestTrial(const std::vector<Measurement>& measurements, Side side,
                                     const std::string& direction_slug, ExamMode mode) {
  const Measurement* best = nullptr;
  for (const Measurement& m : measurements) {
    if (m.side != side || m.direction != direction_slug || m.mode != mode) continue;
    // ties: the earlier trial
    const double reading = storedReadingDeg(m), best_reading = best ? storedReadingDeg(*best) : 0;
    if (!best || reading > best_reading || (reading == best_reading && m.trial < best->trial))
      best = &m;
  }
  if (!best) return std::nullopt;
  return *best;
}

}  // namespace romscope
