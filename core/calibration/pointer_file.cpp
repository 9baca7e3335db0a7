// Pointer definitions as JSON (see pointer_file.h).
#include "core/calibration/pointer_file.h"

#include <cstdio>
#include <fstream>
#include <limits>

#include <nlohmann/json.hpp>

#include "core/io/input_error.h"
#include "core/io/json_text.h"
#include "core/io/output_file.h"

namespace romscope {
namespace {

Eigen::Vector3d vector3(const nlohmann::json& j, const std::string& source,
                        const std::string& what) {
  double v[3];
  if (!json_text::readVector3(j, v))
    throw InputError(
        source, what + " must be three finite numbers [x, y, z], not " + json_text::describe(j));
  return {v[0], v[1], v[2]};
}

nlohmann::json array3(const Eigen::Vector3d& v) {
  return nlohmann::json::array({v.x(), v.y(), v.z()});
}

}  // namespace

PointerDefinition parsePointerJson(std::string_view text, const std::string& source) {
  const nlohmann::json j = json_text::parse(text, source);
  if (!j.is_object())
    throw InputError(source, "a pointer definition is a JSON object with \"markers_mm\"");
  PointerDefinition p;
  p.carrier.name = "pointer";
  if (j.contains("name")) {
    if (!j["name"].is_string() || j["name"].get<std::string>().empty())
      throw InputError(source, "\"name\" must be a non-empty string");
    p.carrier.name = j["name"].get<std::string>();
  }
  if (!j.contains("markers_mm") || !j["markers_mm"].is_array())
    throw InputError(source, "no \"markers_mm\" array (the pointer's markers, mm)");
  const auto& m = j["markers_mm"];
  if (m.size() < 3 || m.size() > static_cast<std::size_t>(kMaxCarrierMarkers))
    throw InputError(source, "\"markers_mm\" has " + std::to_string(m.size()) +
                                 " markers; a pointer needs 3–" +
                                 std::to_string(kMaxCarrierMarkers));
  for (std::size_t i = 0; i < m.size(); ++i)
    p.carrier.markers_mm.push_back(
        vector3(m[i], source, "marker " + std::to_string(i + 1) + " of \"markers_mm\""));
  if (!carrierFrame(p.carrier.markers_mm))
    throw InputError(source, "the first three markers are collinear or coincident");
  if (j.contains("tip_mm")) p.tip_mm = vector3(j["tip_mm"], source, "\"tip_mm\"");
  if (j.contains("pivot")) {
    const auto& v = j["pivot"];
    const auto number = [&](const char* key) {
      if (!v.is_object() || !v.contains(key) || !v[key].is_number())
        throw InputError(source, std::string("\"pivot\" needs a number \"") + key + "\"");
      return v[key].get<double>();
    };
    PivotRecord r;
    r.rms_mm = number("rms_mm");
    r.max_mm = number("max_mm");
    r.rotation_deg = number("rotation_deg");
    const double frames = number("frames");
    if (!(frames >= 0 && frames <= std::numeric_limits<int>::max()))  // before the cast to int
      throw InputError(source, "\"pivot\" \"frames\" must be a frame count, not " +
                                   json_text::describe(v["frames"]));
    r.frames = static_cast<int>(frames);
    if (v.contains("created_utc") && v["created_utc"].is_string())
      r.created_utc = v["created_utc"].get<std::string>();
    if (v.contains("software") && v["software"].is_string())
      r.software = v["software"].get<std::string>();
    p.pivot = r;
  }
  return p;
}

PointerDefinition loadPointer(const std::filesystem::path& path) {
  return parsePointerJson(json_text::readFile(path, "a pointer file"), path.string());
}

std::string formatPointerJson(const PointerDefinition& p) {
  nlohmann::json j;
  j["name"] = p.carrier.name;
  j["markers_mm"] = nlohmann::json::array();
  for (const auto& m : p.carrier.markers_mm) j["markers_mm"].push_back(array3(m));
  if (p.tip_mm) j["tip_mm"] = array3(*p.tip_mm);
  if (p.pivot) {
    j["pivot"] = {{"rms_mm", p.pivot->rms_mm},           {"max_mm", p.pivot->max_mm},
                  {"frames", p.pivot->frames},           {"rotation_deg", p.pivot->rotation_deg},
                  {"created_utc", p.pivot->created_utc}, {"software", p.pivot->software}};
  }
  return j.dump(2) + "\n";
}

void writePointer(const std::filesystem::path& path, const PointerDefinition& pointer) {
  writeFileAtomically(path, formatPointerJson(pointer));  // beside it, fsynced, renamed (core/io)
}

}  // namespace romscope
