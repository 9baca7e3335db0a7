#include "core/grading/cn2016_tables.h"

#include <algorithm>
#include <initializer_list>

#include <climits>

namespace romscope::cn2016 {
namespace {

using Row = std::array<int, 5>;

// The C.7 loss matrix of the 9-band tables, best band first (docs/clinical-rom.md §1). The 5-band
// tables use rows 1, 3, 5, 7, 9.
constexpr Row kRows[9] = {
    {100, 75, 50, 25, 0},  {100, 77, 55, 32, 10}, {100, 80, 60, 40, 20},
    {100, 82, 65, 47, 30}, {100, 85, 70, 55, 40}, {100, 87, 75, 62, 50},
    {100, 90, 80, 70, 60}, {100, 92, 85, 77, 70}, {100, 95, 90, 85, 80},
};

// bounds: the lower edge of every band but the last, best first; rows: the matrix row of each.
std::vector<Band> bands(std::initializer_list<int> bounds, std::initializer_list<int> rows) {
  std::vector<Band> out;
  auto bound = bounds.begin();
  for (int row : rows) {
    Band b;
    b.lower_deg = bound != bounds.end() ? *bound++ : INT_MIN;
    b.loss_pct = kRows[row - 1];
    out.push_back(b);
  }
  return out;
}

std::vector<Band> nine(std::initializer_list<int> bounds) {
  return bands(bounds, {1, 2, 3, 4, 5, 6, 7, 8, 9});
}

std::vector<Band> five(std::initializer_list<int> bounds) {
  return bands(bounds, {1, 3, 5, 7, 9});
}

// Hip extension has 4 bands (≥11, 6–10, 1–5, 0); its middle rows are the uncertain ones.
std::vector<Band> hipExtension() {
  std::vector<Band> out = bands({11, 6, 1}, {1, 5, 7, 9});
  out[1].loss_pct = {100, 85, 70, 55, 20};
  out[2].loss_pct = {100, 90, 80, 70, 50};
  out[1].uncertain = out[2].uncertain = kHipExtensionChoice;
  return out;
}

// Shoulder and hip share the six directions; their bands differ.
std::vector<JointTable> makeTables() {
  std::vector<JointTable> t;
  t.push_back(
      {Joint::Shoulder,
       TableFrame::Neutral,
       false,
       {{"flexion", "extension", "前屈", nine({171, 151, 131, 111, 91, 71, 51, 31})},
        {"extension", "flexion", "后伸", five({41, 31, 21, 11})},
        {"abduction", "adduction", "外展", nine({171, 151, 131, 111, 91, 71, 51, 31})},
        {"adduction", "abduction", "内收", five({41, 31, 21, 11})},
        {"internal_rotation", "external_rotation", "内旋", nine({81, 71, 61, 51, 41, 31, 21, 11})},
        {"external_rotation", "internal_rotation", "外旋",
         nine({81, 71, 61, 51, 41, 31, 21, 11})}}});
  t.push_back({Joint::Elbow,
               TableFrame::ElbowNinety,
               false,
               {{"flexion", "extension", "屈曲", nine({41, 36, 31, 26, 21, 16, 11, 6})},
                {"extension", "flexion", "伸展", nine({81, 71, 61, 51, 41, 31, 21, 11})}}});
  t.push_back({Joint::Wrist,
               TableFrame::Neutral,
               false,
               {{"flexion", "extension", "掌屈", nine({61, 51, 41, 31, 26, 21, 16, 11})},
                {"extension", "flexion", "背屈", nine({61, 51, 41, 31, 26, 21, 16, 11})},
                {"radial_deviation", "ulnar_deviation", "桡屈", five({21, 16, 11, 6})},
                {"ulnar_deviation", "radial_deviation", "尺屈", five({41, 31, 21, 11})}}});
  t.push_back({Joint::Hip,
               TableFrame::Neutral,
               false,
               {{"flexion", "extension", "前屈", nine({121, 106, 91, 76, 61, 46, 31, 16})},
                {"extension", "flexion", "后伸", hipExtension()},
                {"abduction", "adduction", "外展", five({41, 31, 21, 11})},
                {"adduction", "abduction", "内收", five({16, 11, 6, 1})},
                {"internal_rotation", "external_rotation", "内旋", five({41, 31, 21, 11})},
                {"external_rotation", "internal_rotation", "外旋", five({41, 31, 21, 11})}}});
  t.push_back({Joint::Knee,
               TableFrame::KneeDeficit,
               true,
               {{"flexion", "extension", "屈曲", nine({130, 116, 101, 86, 71, 61, 46, 31})},
                {"extension", "flexion", "伸展", nine({-5, -10, -20, -25, -30, -35, -40, -45})}}});
  t.push_back({Joint::Ankle,
               TableFrame::Neutral,
               false,
               {{"dorsiflexion", "plantarflexion", "背屈", five({16, 11, 6, 1})},
                {"plantarflexion", "dorsiflexion", "跖屈", five({41, 31, 21, 11})}}});
  return t;
}

}  // namespace

const JointTable* jointTable(Joint joint) {
  static const std::vector<JointTable> tables = makeTables();
  for (const JointTable& t : tables)
    if (t.joint == joint) return &t;
  return nullptr;
}

const DirectionTable* directionTable(const JointTable& joint, std::string_view direction) {
  for (const DirectionTable& d : joint.directions)
    if (d.direction == direction) return &d;
  return nullptr;
}

int bandIndex(const DirectionTable& table, int reading_deg) {
  const int last = static_cast<int>(table.bands.size()) - 1;
  for (int k = 0; k < last; ++k)
    if (reading_deg >= table.bands[static_cast<std::size_t>(k)].lower_deg) return k;
  return last;
}

std::string bandRange(const DirectionTable& table, int band) {
  const auto& b = table.bands;
  const auto k = static_cast<std::size_t>(band);
  if (k == 0) return "≥" + std::to_string(b[0].lower_deg);
  const int upper = b[k - 1].lower_deg - 1;
  if (k + 1 == b.size()) return "≤" + std::to_string(upper);
  if (b[k].lower_deg == upper) return std::to_string(upper);
  const char* dash = b[k].lower_deg < 0 ? "…" : "–";  // "-10…-6" reads better than "-10–-6"
  return std::to_string(b[k].lower_deg) + dash + std::to_string(upper);
}

int muscleColumn(int muscle) {
  return std::clamp(muscle, 1, 5) - 1;
}

}  // namespace romscope::cn2016
