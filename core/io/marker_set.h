#pragma once
// Marker sets (docs/cli.md §2.8.1): the carriers JSON grown by the file's own marker labels, the
// segment and side each carrier is strapped to, and the anatomical landmarks of a static trial.
//   {"carriers": [{"name": "thigh_r", "segment": "femur", "side": "right",
//                  "labels": ["R.Thigh.Upper", …], "markers_mm": [[x, y, z], …]}, …],
//    "landmarks": {"LE_R": "R.Knee.Lat", …}}
// Every carriers file is a marker set: labels default to NAME_1…, markers_mm stays optional.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "core/io/trc.h"
#include "core/joints/catalogue.h"
#include "core/joints/segment.h"
#include "core/tracking/carrier.h"

namespace romscope {

struct MarkerSetCarrier {
  CarrierDefinition def;            // def.markers_mm empty: the layout comes from a trial
  std::vector<std::string> labels;  // the data file's names, in order; empty: NAME_1, NAME_2, …
  std::optional<Segment> segment;
  std::optional<Side> side;  // for a bilateral segment
  bool hasLayout() const { return !def.markers_mm.empty(); }
  // The label of marker i (0-based): labels[i] or NAME_<i+1>.
  std::string label(std::size_t i) const;
};

struct MarkerSet {
  std::vector<MarkerSetCarrier> carriers;
  std::map<std::string, std::string> landmarks;  // ISB key ("LE_R") → marker label

  const MarkerSetCarrier* find(std::string_view name) const;
  // The carrier strapped to a segment (and side, for a bilateral one); nullptr when none.
  const MarkerSetCarrier* forSegment(Segment segment, std::optional<Side> side) const;
  // The same for a joint preset's segment name ("humerus") on the joint's side: how analyze and
  // the visualiser pick a joint's proximal and distal carriers.
  const MarkerSetCarrier* forJointSegment(std::string_view segment_name, Side joint_side) const;
};

// Throws InputError naming the source for everything parseCarriersJson refuses, plus: labels that
// are not 3–8 distinct non-empty strings, labels and markers_mm of different lengths, a label used
// by two carriers, an unknown segment or side, a side on a midline segment (pelvis, thorax, head)
// or none on a bilateral one, two carriers on the same segment and side, a landmark key that is
// not an ISB abbreviation (with _R/_L where bilateral) or whose value is not a non-empty string.
MarkerSet parseMarkerSetJson(std::string_view text, const std::string& source);
MarkerSet loadMarkerSet(const std::filesystem::path& path);
nlohmann::json markerSetToJson(const MarkerSet& set);  // what parseMarkerSetJson reads back

// The TRC columns of a carrier's markers, in order: its labels, or NAME_1, NAME_2, … while they
// exist. Throws InputError naming the data source: a label not in the file (and the file's
// labels), fewer than 3 or more than kMaxCarrierMarkers, a count that differs from markers_mm.
std::vector<std::size_t> carrierColumns(const TrcData& data, const MarkerSetCarrier& carrier,
                                        const std::string& source);

}  // namespace romscope
