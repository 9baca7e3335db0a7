#include "app/angle_choice.h"

namespace romscope::app {

AngleChoice chooseAngles(const std::optional<std::string>& sequence,
                         const std::optional<std::string>& joint,
                         const std::optional<std::string>& side, const std::string& mode) {
  AngleChoice out;
  if (sequence) {
    const auto seq = parseEulerSequence(*sequence);
    if (!seq)
      throw UsageError("invalid --sequence \"" + *sequence +
                       "\": give three axes from X, Y, Z with no two neighbours equal (e.g. ZYX, "
                       "ZXY, YXY)");
    out.sequence = *seq;
    return out;
  }
  if (!joint || !side) throw UsageError("give --sequence SEQ or --joint J --side S");
  const auto j = parseJoint(*joint);
  if (!j)
    throw UsageError("unknown --joint \"" + *joint +
                     "\" (neck, waist, shoulder, elbow, wrist, hip, knee, ankle)");
  const auto s = parseSide(*side);
  if (!s) throw UsageError("unknown --side \"" + *side + "\" (left or right)");
  const auto m = parseAngleMode(mode);
  if (!m) throw UsageError("unknown --mode \"" + mode + "\" (isb or paper)");
  out.preset = jointPreset(*j, *s, *m);
  out.sequence = out.preset->sequence;
  return out;
}

}  // namespace romscope::app
