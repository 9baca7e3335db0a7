#include "core/joints/vocabulary.h"

#include <algorithm>
#include <array>
#include <vector>

namespace romscope {
namespace {

struct JointTerms {
  std::string_view english;  // jointName()
  std::string_view short_zh;
  std::string_view long_zh;
};

// In allJoints() order.
constexpr std::array<JointTerms, 8> kJoints = {{{"neck", "颈", "颈部"},
                                                {"waist", "腰", "腰部"},
                                                {"shoulder", "肩", "肩关节"},
                                                {"elbow", "肘", "肘关节"},
                                                {"wrist", "腕", "腕关节"},
                                                {"hip", "髋", "髋关节"},
                                                {"knee", "膝", "膝关节"},
                                                {"ankle", "踝", "踝关节"}}};

// Terms whose Chinese is the same at every joint. Flexion and extension are the general words;
// directionLabel() names them per joint (kSagittal below).
constexpr std::array kGeneral = {
    // joints (short), sides
    Term{"neck", "颈"},
    Term{"waist", "腰"},
    Term{"shoulder", "肩"},
    Term{"elbow", "肘"},
    Term{"wrist", "腕"},
    Term{"hip", "髋"},
    Term{"knee", "膝"},
    Term{"ankle", "踝"},
    Term{"right", "右"},
    Term{"left", "左"},
    // directions of motion (ClinicalAngle::positive / negative)
    Term{"flexion", "屈曲"},
    Term{"extension", "伸展"},
    Term{"varus", "内翻"},
    Term{"valgus", "外翻"},
    Term{"pronation", "旋前"},
    Term{"supination", "旋后"},
    Term{"right lateral flexion", "右侧屈"},
    Term{"left lateral flexion", "左侧屈"},
    Term{"right rotation", "右旋"},
    Term{"left rotation", "左旋"},
    Term{"adduction", "内收"},
    Term{"abduction", "外展"},
    Term{"internal rotation", "内旋"},
    Term{"external rotation", "外旋"},
    Term{"ulnar deviation", "尺偏"},
    Term{"radial deviation", "桡偏"},
    Term{"inversion", "内翻"},
    Term{"eversion", "外翻"},
    Term{"dorsiflexion", "背屈"},
    Term{"plantarflexion", "跖屈"},
    // the shoulder's ISB angles (Y-X-Y): elevation and its plane
    Term{"elevation", "上举"},
    Term{"toward flexion plane", "偏前屈平面"},
    Term{"behind abduction plane", "偏后伸平面"},
    // segments (core/joints/segment.h)
    Term{"pelvis", "骨盆"},
    Term{"thorax", "胸廓"},
    Term{"head", "头部"},
    Term{"humerus", "肱骨"},
    Term{"forearm", "前臂"},
    Term{"hand", "手"},
    Term{"femur", "股骨"},
    Term{"tibia", "胫骨"},
    Term{"foot", "足"},
};

// Angle (axis) names that are not "positive/negative" of two directions.
constexpr std::array kAxes = {
    Term{"lateral flexion", "侧屈"},        Term{"rotation", "旋转"},
    Term{"carrying angle", "提携角"},       Term{"axial rotation", "轴向旋转"},
    Term{"plane of elevation", "上举平面"}, Term{"elevation", "上举"},
};

// Flexion and extension as each joint's examination names them: palmar flexion / dorsal
// extension at the wrist, forward flexion / backward extension where the whole limb or the trunk
// swings in the sagittal plane.
struct SagittalTerms {
  Joint joint;
  std::string_view flexion;
  std::string_view extension;
};
constexpr std::array kSagittal = {
    SagittalTerms{Joint::Wrist, "掌屈", "背伸"}, SagittalTerms{Joint::Shoulder, "前屈", "后伸"},
    SagittalTerms{Joint::Hip, "前屈", "后伸"},   SagittalTerms{Joint::Neck, "前屈", "后伸"},
    SagittalTerms{Joint::Waist, "前屈", "后伸"},
};

std::string spaced(std::string_view slug) {
  std::string out(slug);
  std::replace(out.begin(), out.end(), '_', ' ');
  return out;
}

template <std::size_t N>
const Term* find(const std::array<Term, N>& terms, std::string_view english) {
  const auto it =
      std::find_if(terms.begin(), terms.end(), [&](const Term& t) { return t.english == english; });
  return it != terms.end() ? &*it : nullptr;
}

// The Chinese of one direction at one joint, or nullptr when the vocabulary lacks it.
std::string_view chineseDirection(Joint joint, std::string_view english) {
  for (const SagittalTerms& s : kSagittal) {
    if (s.joint != joint) continue;
    if (english == "flexion") return s.flexion;
    if (english == "extension") return s.extension;
  }
  const Term* t = find(kGeneral, english);
  return t ? t->chinese : std::string_view();
}

}  // namespace

std::string_view jointLabel(Joint joint, Language language) {
  const JointTerms& t = kJoints[static_cast<std::size_t>(joint)];
  return language == Language::Chinese ? t.long_zh : t.english;
}

std::string_view jointShortLabel(Joint joint, Language language) {
  const JointTerms& t = kJoints[static_cast<std::size_t>(joint)];
  return language == Language::Chinese ? t.short_zh : t.english;
}

std::string_view sideLabel(Side side, Language language) {
  if (language == Language::Chinese) return side == Side::Right ? "右" : "左";
  return sideName(side);
}

std::string directionLabel(Joint joint, std::string_view direction, Language language) {
  const std::string english = spaced(direction);
  if (language == Language::English) return english;
  const std::string_view zh = chineseDirection(joint, english);
  return zh.empty() ? std::string(direction) : std::string(zh);
}

std::string axisLabel(Joint joint, std::string_view axis, Language language) {
  if (language == Language::English) return std::string(axis);
  if (const Term* t = find(kAxes, axis)) return std::string(t->chinese);
  // "adduction/abduction", "internal/external rotation": each side of the slash is a direction
  const std::size_t slash = axis.find('/');
  if (slash == std::string_view::npos) return std::string(axis);
  std::string first(axis.substr(0, slash));
  const std::string second(axis.substr(slash + 1));
  // "internal/external rotation": the first word shares the second's noun
  if (const std::size_t space = second.rfind(' ');
      space != std::string::npos && first.find(' ') == std::string::npos)
    first += second.substr(space);
  const std::string_view a = chineseDirection(joint, first), b = chineseDirection(joint, second);
  if (a.empty() || b.empty()) return std::string(axis);
  return std::string(a) + "/" + std::string(b);
}

std::string segmentLabel(std::string_view segment, Language language) {
  if (language == Language::English) return std::string(segment);
  const Term* t = find(kGeneral, segment);
  return t ? std::string(t->chinese) : std::string(segment);
}

std::span<const Term> clinicalTerms() {
  return kGeneral;
}

std::span<const Term> everyClinicalTerm() {
  static const std::vector<Term> all = [] {
    std::vector<Term> v(kGeneral.begin(), kGeneral.end());
    v.insert(v.end(), kAxes.begin(), kAxes.end());
    for (const SagittalTerms& s : kSagittal) {
      v.push_back({"flexion", s.flexion});
      v.push_back({"extension", s.extension});
    }
    for (const JointTerms& j : kJoints) v.push_back({j.english, j.long_zh});
    return v;
  }();
  return all;
}

}  // namespace romscope
