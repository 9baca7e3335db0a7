#include "core/stream/igtl_names.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <utility>

namespace romscope {
namespace {

// Shortened, in this order, until a name fits (Slicer shows the full name nowhere else).
constexpr std::array<std::pair<std::string_view, std::string_view>, 9> kAbbreviations = {{
    {"Internal", "Int"},
    {"External", "Ext"},
    {"Lateral", "Lat"},
    {"Deviation", "Dev"},
    {"Rotation", "Rot"},
    {"Flexion", "Flex"},
    {"Extension", "Ext"},
    {"Abduction", "Abd"},
    {"Elevation", "Elev"},
}};

std::string abbreviated(std::string name) {
  for (const auto& [word, shorter] : kAbbreviations) {
    if (name.size() <= kIgtlNameMax) break;
    const auto at = name.find(word);
    if (at != std::string::npos) name.replace(at, word.size(), shorter);
  }
  if (name.size() > kIgtlNameMax) name.resize(kIgtlNameMax);
  return name;
}

}  // namespace

std::string igtlFrameName(std::string_view text) {
  std::string out;
  bool word_start = true;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (!std::isalnum(u)) {
      word_start = true;
      continue;
    }
    out += word_start ? static_cast<char>(std::toupper(u)) : c;
    word_start = false;
  }
  return out.empty() ? "Carrier" : out;
}

std::string igtlCarrierTransformName(std::string_view carrier) {
  constexpr std::string_view suffix = "ToTracker";
  std::string name = igtlFrameName(carrier);
  if (name.size() > kIgtlNameMax - suffix.size()) name.resize(kIgtlNameMax - suffix.size());
  return name + std::string(suffix);
}

std::vector<std::string> igtlCarrierTransformNames(const std::vector<std::string>& carriers) {
  constexpr std::size_t kFrameMax = kIgtlNameMax - std::string_view("ToTracker").size();
  std::vector<std::string> out;
  for (std::size_t i = 0; i < carriers.size(); ++i) {
    std::string name = igtlCarrierTransformName(carriers[i]);
    const auto taken = [&out](const std::string& n) {
      for (const std::string& o : out)
        if (o == n) return true;
      return false;
    };
    for (std::size_t n = i + 1; taken(name); ++n) {  // the carrier's number, then the next free
      const std::string number = std::to_string(n);
      std::string frame = igtlFrameName(carriers[i]);
      frame.resize(std::min(frame.size(), kFrameMax - number.size()));
      name = frame + number + "ToTracker";
    }
    out.push_back(std::move(name));
  }
  return out;
}

std::string igtlJointTransformName(std::string_view distal, std::string_view proximal) {
  std::string from = igtlFrameName(distal);
  std::string to = proximal.empty() ? std::string("Neutral") : igtlFrameName(proximal);
  while (from.size() + 2 + to.size() > kIgtlNameMax) {
    std::string& longer = from.size() >= to.size() ? from : to;
    longer.pop_back();
  }
  return from + "To" + to;
}

std::string igtlAngleName(const JointPreset* preset, int k) {
  if (!preset || k < 0 || k > 2) return "JointAngle" + std::to_string(k + 1);
  const ClinicalAngle& angle = preset->angles[static_cast<std::size_t>(k)];
  const bool sided = preset->joint != Joint::Neck && preset->joint != Joint::Waist;
  std::string name = sided ? std::string(preset->side == Side::Left ? "L" : "R") : std::string();
  name += igtlFrameName(jointName(preset->joint));
  // the positive motion says which way is +; a direction ("toward flexion plane", the shoulder's
  // plane of elevation) is no motion: the angle's name then
  const bool motion = !angle.positive.empty() && angle.positive.rfind("toward", 0) != 0;
  name += igtlFrameName(motion ? angle.positive : angle.name);
  return abbreviated(name);
}

}  // namespace romscope
