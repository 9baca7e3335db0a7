// Carrier definitions as JSON (design.md "Files"), read and written with nlohmann::json.
#include "core/io/carrier_json.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <system_error>

#include <nlohmann/json.hpp>

#include "core/io/input_error.h"

namespace romscope {

namespace {

// 1-based line of a byte offset (nlohmann's parse_error::byte is 1-based, the byte read last).
std::size_t lineOfByte(std::string_view text, std::size_t byte) {
  const std::size_t end = std::min(text.size(), byte > 0 ? byte - 1 : 0);
  return 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + end, '\n'));
}

// nlohmann's what() without its "[json.exception.parse_error.101] " prefix.
std::string withoutPrefix(std::string what) {
  const std::size_t close = what.find("] ");
  if (!what.empty() && what[0] == '[' && close != std::string::npos) what.erase(0, close + 2);
  return what;
}

std::string describe(const nlohmann::json& j) {
  std::string s = j.dump();
  if (s.size() > 40) s = s.substr(0, 40) + "...";
  return s;
}

std::string carrierLabel(std::size_t index, const std::string& name) {
  std::string s = "carrier " + std::to_string(index + 1);
  if (!name.empty()) s += " ('" + name + "')";
  return s;
}

}  // namespace

std::vector<CarrierDefinition> parseCarriersJson(std::string_view text, const std::string& source) {
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(
        source, lineOfByte(text, e.byte),
        "is not valid JSON (byte " + std::to_string(e.byte) + "): " + withoutPrefix(e.what()));
  } catch (const nlohmann::json::exception& e) {  // e.g. out_of_range: number overflow
    throw InputError(source, "is not valid JSON: " + withoutPrefix(e.what()));
  }

  if (!root.is_object()) {
    throw InputError(source,
                     "is not a carrier file: the top level must be a JSON object with a "
                     "\"carriers\" array");
  }
  const auto it = root.find("carriers");
  if (it == root.end()) {
    throw InputError(source, "is not a carrier file: it has no \"carriers\" array");
  }
  if (!it->is_array()) {
    throw InputError(source, "\"carriers\" must be an array, not " + describe(*it));
  }

  std::vector<CarrierDefinition> carriers;
  carriers.reserve(it->size());
  std::set<std::string> names;
  for (std::size_t c = 0; c < it->size(); ++c) {
    const nlohmann::json& entry = (*it)[c];
    if (!entry.is_object()) {
      throw InputError(source,
                       carrierLabel(c, "") + " must be a JSON object, not " + describe(entry));
    }
    const auto name_it = entry.find("name");
    if (name_it == entry.end() || !name_it->is_string() ||
        name_it->get_ref<const std::string&>().empty()) {
      throw InputError(source, carrierLabel(c, "") + " has no name (a non-empty \"name\" string)");
    }
    CarrierDefinition def;
    def.name = name_it->get<std::string>();
    const std::string label = carrierLabel(c, def.name);
    if (!names.insert(def.name).second) {
      throw InputError(source, label + ": the name '" + def.name + "' is used by another carrier");
    }

    const auto markers_it = entry.find("markers_mm");
    if (markers_it == entry.end() || !markers_it->is_array()) {
      throw InputError(source, label + " has no \"markers_mm\" array");
    }
    const std::size_t n = markers_it->size();
    if (n < 3 || n > static_cast<std::size_t>(kMaxCarrierMarkers)) {
      throw InputError(source, label + " has " + std::to_string(n) +
                                   " markers; a carrier needs 3 to " +
                                   std::to_string(kMaxCarrierMarkers));
    }
    def.markers_mm.reserve(n);
    for (std::size_t m = 0; m < n; ++m) {
      const nlohmann::json& xyz = (*markers_it)[m];
      bool ok = xyz.is_array() && xyz.size() == 3;
      Eigen::Vector3d p = Eigen::Vector3d::Zero();
      for (std::size_t a = 0; ok && a < 3; ++a) {
        ok = xyz[a].is_number();
        if (ok) {
          p[static_cast<Eigen::Index>(a)] = xyz[a].get<double>();
          ok = std::isfinite(p[static_cast<Eigen::Index>(a)]);
        }
      }
      if (!ok) {
        throw InputError(source, label + ", marker " + std::to_string(m + 1) +
                                     ": expected three finite numbers [x, y, z], got " +
                                     describe(xyz));
      }
      def.markers_mm.push_back(p);
    }
    if (!carrierFrame(def.markers_mm)) {
      throw InputError(source, label +
                                   ": its first three markers are (nearly) collinear or "
                                   "coincident, so they do not define a carrier frame");
    }
    carriers.push_back(std::move(def));
  }
  return carriers;
}

std::vector<CarrierDefinition> loadCarriersJson(const std::filesystem::path& path) {
  const std::string source = path.string();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(source, "cannot be read: it is a directory, not a carrier file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;
    throw InputError(
        source, std::string("cannot be opened: ") + (err ? std::strerror(err) : "unknown error"));
  }
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(source, "cannot be read: the read failed");
  return parseCarriersJson(text, source);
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
