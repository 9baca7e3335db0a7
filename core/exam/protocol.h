#pragma once
// The exam protocol: which sides, directions and modes an exam needs, how many trials each, what
// is still missing, and the best of N trials (all are kept).
#include <optional>
#include <string>
#include <vector>

#include "core/exam/direction.h"
#include "core/exam/exam_record.h"

namespace romscope {

struct ProtocolSpec {
  Joint joint = Joint::Elbow;
  Side side = Side::Right;  // the side examined, or the injured side
  Protocol protocol = Protocol::Unilateral;
  bool active = true;
  bool passive = true;
  int trials = 3;  // per side, direction and mode (docs/clinical-rom.md §6: ≥ 3)
};

struct ProtocolItem {
  Side side = Side::Right;
  Direction direction;
  ExamMode mode = ExamMode::Active;
  int done = 0;
  int required = 0;
  bool complete() const { return done >= required; }
};

// Every (side, direction, mode) the protocol asks for, injured side first, with its trial count.
std::vector<ProtocolItem> protocolChecklist(const ProtocolSpec& spec,
                                            const std::vector<Measurement>& measurements);
// Those not yet complete.
std::vector<ProtocolItem> protocolMissing(const ProtocolSpec& spec,
                                          const std::vector<Measurement>& measurements);
// The trial with the largest reading (storedReadingDeg) of (side, direction, mode); nullopt when
// none was taken.
std::optional<Measurement> bestTrial(const std::vector<Measurement>& measurements, Side side,
                                     const std::string& direction_slug, ExamMode mode);

}  // namespace romscope
