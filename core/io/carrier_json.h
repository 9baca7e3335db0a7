#pragma once
// Carrier definitions as JSON (docs/architecture.md §5.6):
//   {"carriers": [{"name": "distal", "markers_mm": [[x, y, z], ...]}, ...]}
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/tracking/carrier.h"

namespace romscope {

// Throws InputError naming the source for: malformed JSON (with its line), a missing or non-array
// "carriers", a carrier without a name, duplicate names, fewer than 3 or more than
// kMaxCarrierMarkers markers, a marker that is not three finite numbers, first three markers
// collinear.
std::vector<CarrierDefinition> parseCarriersJson(std::string_view text, const std::string& source);
std::vector<CarrierDefinition> loadCarriersJson(const std::filesystem::path& path);
std::string formatCarriersJson(const std::vector<CarrierDefinition>& carriers);

}  // namespace romscope
