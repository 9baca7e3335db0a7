// Marker sets: the carriers JSON with labels, segments, sides and landmarks.
#include "core/io/marker_set.h"

#include <set>

#include <nlohmann/json.hpp>

#include "core/io/input_error.h"
#include "core/io/json_text.h"
#include "core/joints/landmark.h"

namespace romscope {
namespace {

using json_text::describe;

std::string carrierLabel(std::size_t index, const std::string& name) {
  std::string s = "carrier " + std::to_string(index + 1);
  if (!name.empty()) s += " ('" + name + "')";
  return s;
}

std::vector<Eigen::Vector3d> parseMarkers(const nlohmann::json& arr, const std::string& source,
                                          const std::string& label) {
  const std::size_t n = arr.size();
  std::vector<Eigen::Vector3d> markers;
  for (std::size_t m = 0; m < n; ++m) {
    double p[3];
    if (!json_text::readVector3(arr[m], p))
      throw InputError(source, label + ", marker " + std::to_string(m + 1) +
                                   ": expected three finite numbers [x, y, z], got " +
                                   describe(arr[m]));
    markers.emplace_back(p[0], p[1], p[2]);
  }
  // the one rule for carriers (core/tracking/carrier.h): count, finite, a carrier frame
  if (const auto problem = carrierDefinitionProblem({label, markers}))
    throw InputError(source, label + " " + *problem);
  return markers;
}

std::vector<std::string> parseLabels(const nlohmann::json& arr, const std::string& source,
                                     const std::string& label) {
  if (!arr.is_array()) throw InputError(source, label + ": \"labels\" must be an array of strings");
  const std::size_t n = arr.size();
  if (n < 3 || n > static_cast<std::size_t>(kMaxCarrierMarkers))
    throw InputError(source, label + " has " + std::to_string(n) +
                                 " labels; a carrier needs 3 to " +
                                 std::to_string(kMaxCarrierMarkers) + " markers");
  std::vector<std::string> labels;
  for (std::size_t m = 0; m < n; ++m) {
    if (!arr[m].is_string() || arr[m].get_ref<const std::string&>().empty())
      throw InputError(source, label + ", label " + std::to_string(m + 1) +
                                   ": expected a non-empty string, got " + describe(arr[m]));
    labels.push_back(arr[m].get<std::string>());
  }
  return labels;
}

void parsePlacement(const nlohmann::json& entry, MarkerSetCarrier& c, const std::string& source,
                    const std::string& label) {
  if (const auto it = entry.find("segment"); it != entry.end()) {
    const auto seg = it->is_string() ? parseSegment(it->get<std::string>()) : std::nullopt;
    if (!seg)
      throw InputError(source, label + ": unknown segment " + describe(*it) +
                                   " (pelvis, thorax, head, humerus, forearm, hand, femur, "
                                   "tibia, foot)");
    c.segment = seg;
  }
  if (const auto it = entry.find("side"); it != entry.end()) {
    const auto side = it->is_string() ? parseSide(it->get<std::string>()) : std::nullopt;
    if (!side)
      throw InputError(source, label + ": unknown side " + describe(*it) + " (right, left)");
    c.side = side;
  }
  if (c.segment && !segmentIsBilateral(*c.segment) && c.side)
    throw InputError(source, label + ": the " + std::string(segmentName(*c.segment)) +
                                 " is a midline segment and takes no \"side\"");
  if (c.segment && segmentIsBilateral(*c.segment) && !c.side)
    throw InputError(source, label + ": segment " + std::string(segmentName(*c.segment)) +
                                 " needs a \"side\" (right or left)");
}

MarkerSetCarrier parseCarrier(const nlohmann::json& entry, std::size_t c,
                              const std::string& source) {
  if (!entry.is_object())
    throw InputError(source,
                     carrierLabel(c, "") + " must be a JSON object, not " + describe(entry));
  const auto name_it = entry.find("name");
  if (name_it == entry.end() || !name_it->is_string() ||
      name_it->get_ref<const std::string&>().empty())
    throw InputError(source, carrierLabel(c, "") + " has no name (a non-empty \"name\" string)");
  MarkerSetCarrier out;
  out.def.name = name_it->get<std::string>();
  const std::string label = carrierLabel(c, out.def.name);
  if (const auto it = entry.find("markers_mm"); it != entry.end()) {
    if (!it->is_array()) throw InputError(source, label + ": \"markers_mm\" must be an array");
    out.def.markers_mm = parseMarkers(*it, source, label);
  }
  if (const auto it = entry.find("labels"); it != entry.end())
    out.labels = parseLabels(*it, source, label);
  if (out.hasLayout() && !out.labels.empty() && out.labels.size() != out.def.markers_mm.size())
    throw InputError(source, label + " has " + std::to_string(out.labels.size()) + " labels but " +
                                 std::to_string(out.def.markers_mm.size()) + " markers_mm");
  parsePlacement(entry, out, source, label);
  return out;
}

void checkUnique(const MarkerSet& set, const std::string& source) {
  std::set<std::string> names, labels;
  std::set<std::pair<int, int>> placements;
  for (std::size_t c = 0; c < set.carriers.size(); ++c) {
    const MarkerSetCarrier& k = set.carriers[c];
    const std::string label = carrierLabel(c, k.def.name);
    if (!names.insert(k.def.name).second)
      throw InputError(source,
                       label + ": the name '" + k.def.name + "' is used by another carrier");
    for (const auto& l : k.labels)
      if (!labels.insert(l).second)
        throw InputError(source, label + ": the marker label '" + l +
                                     "' is used twice (a marker belongs to one carrier)");
    if (k.segment) {
      const int side = k.side ? static_cast<int>(*k.side) : -1;
      if (!placements.insert({static_cast<int>(*k.segment), side}).second)
        throw InputError(source, label + ": another carrier is already on the " +
                                     (k.side ? std::string(sideName(*k.side)) + " " : "") +
                                     std::string(segmentName(*k.segment)));
    }
  }
}

void parseLandmarks(const nlohmann::json& obj, MarkerSet& set, const std::string& source) {
  if (!obj.is_object())
    throw InputError(source, "\"landmarks\" must be an object {\"ISB_KEY\": \"marker label\"}");
  for (const auto& [key, value] : obj.items()) {
    if (!parseLandmarkKey(key))
      throw InputError(source, "landmark \"" + key +
                                   "\" is not an ISB landmark key (e.g. ASIS_R, LE_L, IJ, C7, "
                                   "HJC_R; _R/_L on bilateral landmarks only)");
    if (!value.is_string() || value.get_ref<const std::string&>().empty())
      throw InputError(source,
                       "landmark \"" + key + "\": expected a marker label, got " + describe(value));
    set.landmarks[key] = value.get<std::string>();
  }
}

std::string someLabels(const TrcData& data) {
  std::string labels;
  for (std::size_t i = 0; i < data.labels.size() && i < 12; ++i)
    labels += (i ? ", " : "") + data.labels[i];
  return labels + (data.labels.size() > 12 ? ", …" : "");
}

}  // namespace

std::vector<std::size_t> carrierColumns(const TrcData& data, const MarkerSetCarrier& carrier,
                                        const std::string& source) {
  const std::string& name = carrier.def.name;
  std::vector<std::size_t> cols;
  if (!carrier.labels.empty()) {
    // the counts the header promises, also for a marker set built in code (parse checks them)
    const std::size_t n = carrier.labels.size();
    if (n < 3 || n > static_cast<std::size_t>(kMaxCarrierMarkers) ||
        (carrier.hasLayout() && n != carrier.def.markers_mm.size()))
      throw InputError(source, "carrier \"" + name + "\" has " + std::to_string(n) +
                                   " labels; a carrier needs at least 3 and at most " +
                                   std::to_string(kMaxCarrierMarkers) + " markers" +
                                   (carrier.hasLayout() ? ", one label per markers_mm entry" : ""));
    for (const auto& label : carrier.labels) {
      const auto idx = data.findLabel(label);
      if (!idx)
        throw InputError(source, "has no marker labeled " + label + " (carrier \"" + name +
                                     "\"; labels in the file: " + someLabels(data) + ")");
      cols.push_back(*idx);
    }
    return cols;
  }
  for (int k = 1; k <= kMaxCarrierMarkers + 1; ++k) {
    const auto idx = data.findLabel(name + "_" + std::to_string(k));
    if (!idx) break;
    cols.push_back(*idx);
  }
  if (cols.empty())
    throw InputError(source, "no markers labeled " + name + "_1, " + name +
                                 "_2, … (labels in the file: " + someLabels(data) + ")");
  if (cols.size() < 3)
    throw InputError(source, "carrier \"" + name + "\" has " + std::to_string(cols.size()) +
                                 " marker(s) (" + name + "_1…" + name + "_" +
                                 std::to_string(cols.size()) + "); a carrier needs at least 3");
  if (cols.size() > static_cast<std::size_t>(kMaxCarrierMarkers))
    throw InputError(source, "carrier \"" + name + "\" has more than " +
                                 std::to_string(kMaxCarrierMarkers) + " markers; at most " +
                                 std::to_string(kMaxCarrierMarkers) + " are supported");
  if (carrier.hasLayout() && cols.size() != carrier.def.markers_mm.size())
    throw InputError(source, "carrier \"" + name + "\" has " +
                                 std::to_string(carrier.def.markers_mm.size()) +
                                 " markers in its definition but " + std::to_string(cols.size()) +
                                 " in the file (" + name + "_1…" + name + "_" +
                                 std::to_string(cols.size()) + ")");
  return cols;
}

std::string MarkerSetCarrier::label(std::size_t i) const {
  return i < labels.size() ? labels[i] : def.name + "_" + std::to_string(i + 1);
}

const MarkerSetCarrier* MarkerSet::find(std::string_view name) const {
  for (const auto& c : carriers)
    if (c.def.name == name) return &c;
  return nullptr;
}

const MarkerSetCarrier* MarkerSet::forSegment(Segment segment, std::optional<Side> side) const {
  for (const auto& c : carriers)
    if (c.segment == segment && (!segmentIsBilateral(segment) || c.side == side)) return &c;
  return nullptr;
}

const MarkerSetCarrier* MarkerSet::forJointSegment(std::string_view segment_name,
                                                   Side joint_side) const {
  const auto segment = parseSegment(segment_name);
  if (!segment) return nullptr;
  return forSegment(*segment,
                    segmentIsBilateral(*segment) ? std::optional(joint_side) : std::nullopt);
}

MarkerSet parseMarkerSetJson(std::string_view text, const std::string& source) {
  const nlohmann::json root = json_text::parse(text, source);
  if (!root.is_object())
    throw InputError(source,
                     "is not a carrier file: the top level must be a JSON object with a "
                     "\"carriers\" array");
  const auto it = root.find("carriers");
  if (it == root.end())
    throw InputError(source, "is not a carrier file: it has no \"carriers\" array");
  if (!it->is_array())
    throw InputError(source, "\"carriers\" must be an array, not " + describe(*it));
  MarkerSet set;
  for (std::size_t c = 0; c < it->size(); ++c)
    set.carriers.push_back(parseCarrier((*it)[c], c, source));
  checkUnique(set, source);
  if (const auto lm = root.find("landmarks"); lm != root.end()) parseLandmarks(*lm, set, source);
  return set;
}

MarkerSet loadMarkerSet(const std::filesystem::path& path) {
  return parseMarkerSetJson(json_text::readFile(path, "a marker set"), path.string());
}

nlohmann::json markerSetToJson(const MarkerSet& set) {
  nlohmann::json carriers = nlohmann::json::array();
  for (const auto& c : set.carriers) {
    nlohmann::json j = {{"name", c.def.name}};
    if (c.segment) j["segment"] = segmentName(*c.segment);
    if (c.side) j["side"] = sideName(*c.side);
    if (!c.labels.empty()) j["labels"] = c.labels;
    if (c.hasLayout()) {
      nlohmann::json m = nlohmann::json::array();
      for (const auto& p : c.def.markers_mm) m.push_back({p.x(), p.y(), p.z()});
      j["markers_mm"] = m;
    }
    carriers.push_back(j);
  }
  nlohmann::json out = {{"carriers", carriers}};
  if (!set.landmarks.empty()) out["landmarks"] = set.landmarks;
  return out;
}

}  // namespace romscope
