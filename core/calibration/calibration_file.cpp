#include "core/calibration/calibration_file.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>

#include <Eigen/LU>
#include <nlohmann/json.hpp>

#include "core/io/input_error.h"
#include "core/io/json_text.h"
#include "core/io/output_file.h"

namespace romscope {
namespace {

using nlohmann::json;

json vec(const Eigen::Vector3d& v) {
  return json::array({v.x(), v.y(), v.z()});
}

json frameJson(const RigidFrame& f) {
  json rows = json::array();
  for (int r = 0; r < 3; ++r) rows.push_back(json::array({f.R(r, 0), f.R(r, 1), f.R(r, 2)}));
  return {{"rotation", rows}, {"origin_mm", vec(f.o_mm)}};
}

json segmentJson(const SegmentCalibration& s) {
  json markers = json::array();
  for (const auto& m : s.layout.markers_mm) markers.push_back(vec(m));
  json landmarks = json::object();
  for (const auto& [k, p] : s.landmarks) landmarks[k] = vec(p);
  json j = {{"segment", segmentName(s.segment)},
            {"carrier", s.carrier},
            {"labels", s.labels},
            {"markers_mm", markers},
            {"anatomical_frame", frameJson(s.anatomical)},
            {"static_pose", frameJson(s.static_pose)},
            {"method", s.method},
            {"misalignment_deg", s.misalignment_deg},
            {"landmarks_mm", landmarks}};
  if (s.side) j["side"] = sideName(*s.side);
  return j;
}

// Field access with messages that name the field.
class Reader {
 public:
  explicit Reader(const std::string& source) : source_(source) {}
  const json& at(const json& obj, const char* key, const std::string& where) const {
    if (!obj.is_object() || !obj.contains(key))
      throw InputError(source_, where + " has no \"" + key + "\"");
    return obj.at(key);
  }
  std::string str(const json& obj, const char* key, const std::string& where) const {
    const json& v = at(obj, key, where);
    if (!v.is_string()) throw InputError(source_, where + ": \"" + key + "\" must be a string");
    return v.get<std::string>();
  }
  double num(const json& obj, const char* key, const std::string& where) const {
    const json& v = at(obj, key, where);
    if (!v.is_number() || !std::isfinite(v.get<double>()))
      throw InputError(source_, where + ": \"" + key + "\" must be a finite number");
    return v.get<double>();
  }
  Eigen::Vector3d v3(const json& v, const std::string& where) const {
    double p[3];
    if (!json_text::readVector3(v, p))
      throw InputError(source_, where + ": expected [x, y, z], got " + json_text::describe(v));
    return {p[0], p[1], p[2]};
  }
  const std::string& source() const { return source_; }

 private:
  const std::string& source_;
};

RigidFrame parseFrame(const json& j, const Reader& r, const std::string& where) {
  RigidFrame f;
  const json& rows = r.at(j, "rotation", where);
  if (!rows.is_array() || rows.size() != 3)
    throw InputError(r.source(), where + ": the rotation must be 3 rows of 3 numbers");
  for (int row = 0; row < 3; ++row)
    f.R.row(row) = r.v3(rows[static_cast<std::size_t>(row)], where + " rotation").transpose();
  const Eigen::Matrix3d err = f.R.transpose() * f.R - Eigen::Matrix3d::Identity();
  if (err.cwiseAbs().maxCoeff() > 1e-6 || f.R.determinant() < 0)
    throw InputError(r.source(),
                     where + ": the rotation is not a rotation (not orthonormal, or mirrored)");
  f.o_mm = r.v3(r.at(j, "origin_mm", where), where + " origin_mm");
  return f;
}

SegmentCalibration parseSegment(const json& j, std::size_t index, const Reader& r) {
  const std::string where = "segment " + std::to_string(index + 1);
  SegmentCalibration s;
  const auto seg = romscope::parseSegment(r.str(j, "segment", where));
  if (!seg) throw InputError(r.source(), where + ": unknown segment");
  s.segment = *seg;
  if (j.contains("side")) {
    s.side = parseSide(r.str(j, "side", where));
    if (!s.side) throw InputError(r.source(), where + ": unknown side");
  }
  if (segmentIsBilateral(s.segment) != s.side.has_value())
    throw InputError(r.source(), where + ": side does not fit the segment");
  s.carrier = r.str(j, "carrier", where);
  s.method = r.str(j, "method", where);
  s.misalignment_deg = r.num(j, "misalignment_deg", where);
  s.layout.name = s.carrier;
  const json& markers = r.at(j, "markers_mm", where);
  const json& labels = r.at(j, "labels", where);
  if (!markers.is_array() || markers.size() < 3 || markers.size() > kMaxCarrierMarkers ||
      !labels.is_array() || labels.size() != markers.size())
    throw InputError(r.source(),
                     where + ": \"markers_mm\" and \"labels\" must list the same 3–8 markers");
  for (std::size_t m = 0; m < markers.size(); ++m) {
    s.layout.markers_mm.push_back(r.v3(markers[m], where + ", marker " + std::to_string(m + 1)));
    if (!labels[m].is_string()) throw InputError(r.source(), where + ": labels must be strings");
    s.labels.push_back(labels[m].get<std::string>());
  }
  if (!carrierFrame(s.layout.markers_mm))
    throw InputError(r.source(), where + ": its first three markers are collinear");
  s.anatomical = parseFrame(r.at(j, "anatomical_frame", where), r, where + " anatomical_frame");
  s.static_pose = parseFrame(r.at(j, "static_pose", where), r, where + " static_pose");
  if (const auto it = j.find("landmarks_mm"); it != j.end() && it->is_object())
    for (const auto& [k, v] : it->items()) s.landmarks[k] = r.v3(v, where + " landmark " + k);
  return s;
}

}  // namespace

std::string formatCalibrationJson(const Calibration& c) {
  json sources = json::array();
  for (const auto& s : c.sources)
    sources.push_back({{"role", s.role}, {"file", s.file}, {"sha256", s.sha256}});
  json segments = json::array();
  for (const auto& s : c.segments) segments.push_back(segmentJson(s));
  json methods = json::array();
  for (const auto& m : c.methods)
    methods.push_back(
        {{"item", m.item}, {"method", m.method}, {"quality", m.quality}, {"source", m.source}});
  const json root = {
      {"format", "romscope-calibration"},
      {"version", c.version},
      {"software", c.software},
      {"created_utc", c.created_utc},
      {"sources", sources},
      {"static", {{"still_seconds", c.static_seconds}, {"residual_rms_mm", c.static_residual_mm}}},
      {"gate",
       {{"max_residual_mm", c.gate_residual_mm}, {"max_distance_error_mm", c.gate_distance_mm}}},
      {"marker_set", markerSetToJson(c.marker_set)},
      {"segments", segments},
      {"methods", methods}};
  return root.dump(2) + "\n";
}

namespace {
Calibration parseCalibrationRoot(const json& root, const std::string& source) {
  const Reader r(source);
  if (!root.is_object() || root.value("format", "") != "romscope-calibration")
    throw InputError(source,
                     "is not a romscope calibration (no \"format\": \"romscope-calibration\")");
  Calibration c;
  // compared before the cast to int: a version like 1e10 does not fit one
  const double version = r.num(root, "version", "the file");
  if (!(version >= 1 && version < kCalibrationVersion + 1))
    throw InputError(source, "is calibration version " + json_text::describe(root.at("version")) +
                                 "; this romscope reads versions 1 to " +
                                 std::to_string(kCalibrationVersion));
  c.version = static_cast<int>(version);
  c.software = root.value("software", "");
  c.created_utc = root.value("created_utc", "");
  c.marker_set =
      parseMarkerSetJson(r.at(root, "marker_set", "the file").dump(), source + " (marker_set)");
  const json& st = r.at(root, "static", "the file");
  c.static_seconds = r.num(st, "still_seconds", "\"static\"");
  c.static_residual_mm = r.num(st, "residual_rms_mm", "\"static\"");
  const json& gate = r.at(root, "gate", "the file");
  c.gate_residual_mm = r.num(gate, "max_residual_mm", "\"gate\"");
  c.gate_distance_mm = r.num(gate, "max_distance_error_mm", "\"gate\"");
  const json& segs = r.at(root, "segments", "the file");
  if (!segs.is_array() || segs.empty())
    throw InputError(source, "\"segments\" must be a non-empty array");
  for (std::size_t i = 0; i < segs.size(); ++i) c.segments.push_back(parseSegment(segs[i], i, r));
  if (const auto it = root.find("sources"); it != root.end() && it->is_array())
    for (const auto& s : *it)
      c.sources.push_back({s.value("role", ""), s.value("file", ""), s.value("sha256", "")});
  if (const auto it = root.find("methods"); it != root.end() && it->is_array())
    for (const auto& m : *it)
      c.methods.push_back({m.value("item", ""), m.value("method", ""), m.value("quality", ""),
                           m.value("source", "")});
  return c;
}
}  // namespace

Calibration parseCalibrationJson(std::string_view text, const std::string& source) {
  const json root = json_text::parse(text, source);
  try {
    return parseCalibrationRoot(root, source);
  } catch (const json::exception& e) {  // value() on a field of the wrong type: still bad input
    throw InputError(source, std::string("is not a valid calibration: ") + e.what());
  }
}

Calibration loadCalibration(const std::filesystem::path& path) {
  return parseCalibrationJson(json_text::readFile(path, "a calibration file"), path.string());
}

void writeCalibration(const std::filesystem::path& path, const Calibration& calibration) {
  writeFileAtomically(path,
                      formatCalibrationJson(calibration));  // beside it, fsynced, renamed (core/io)
}

}  // namespace romscope
