#pragma once
// The current UTC time as ISO 8601 ("2026-12-15T17:40:00Z"), for the records files keep.
#include <string>

namespace romscope {

std::string utcNowIso8601();

}  // namespace romscope
