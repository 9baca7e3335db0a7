// Carrier definitions as JSON (docs/architecture.md §5.6), read and written with nlohmann::json.
#include "core/io/carrier_json.h"

#include <string>

#include <nlohmann/json.hpp>

#include "core/io/input_error.h"
#include "core/io/json_text.h"
#include "core/io/marker_set.h"

namespace romscope {

// A carriers file is a marker set whose every carrier has its layout.
std::vector<CarrierDefinition> parseCarriersJson(std::string_view text, const std::string& source) {
  const MarkerSet set = parseMarkerSetJson(text, source);
  std::vector<CarrierDefinition> carriers;
  for (std::size_t c = 0; c < set.carriers.size(); ++c) {
    if (!set.carriers[c].hasLayout())
      throw InputError(source, "carrier " + std::to_string(c + 1) + " ('" +
                                   set.carriers[c].def.name + "') has no \"markers_mm\" array");
    carriers.push_back(set.carriers[c].def);
  }
  return carriers;
}

std::vector<CarrierDefinition> loadCarriersJson(const std::filesystem::path& path) {
  return parseCarriersJson(json_text::readFile(path, "a carrier file"), path.string());
}

std::string formatCarriersJson(const std::vector<CarrierDefinition>& carriers) {
  // Pretty printed by hand so that each marker stays on one line; nlohmann writes the strings
  // (escaped) and the numbers (round-trip precision).
  std::string out = "{\n  \"carriers\": [";
  for (std::size_t c = 0; c < carriers.size(); ++c) {
    const CarrierDefinition& def = carriers[c];
    out += c == 0 ? "\n" : ",\n";
    out += "    {\n      \"name\": " + nlohmann::json(def.name).dump() + ",\n";
    out += "      \"markers_mm\": [";
    for (std::size_t m = 0; m < def.markers_mm.size(); ++m) {
      const Eigen::Vector3d& p = def.markers_mm[m];
      out += m == 0 ? "\n        [" : ",\n        [";
      out += nlohmann::json(p.x()).dump() + ", " + nlohmann::json(p.y()).dump() + ", " +
             nlohmann::json(p.z()).dump() + "]";
    }
    out += def.markers_mm.empty() ? "]\n    }" : "\n      ]\n    }";
  }
  out += carriers.empty() ? "]\n}\n" : "\n  ]\n}\n";
  return out;
}

}  // namespace romscope
