#pragma once
// Marker files by extension: .trc (trc.h) or .c3d (c3d.h), case-insensitive, so every command
// that takes one takes the other. Both give the same TrcData.
#include <filesystem>
#include <string>

#include "core/io/trc.h"

namespace romscope {

enum class MarkerFileKind { Trc, C3d };

// The kind named by the path's extension; throws InputError naming the file and its extension
// when it is neither .trc nor .c3d.
MarkerFileKind markerFileKind(const std::filesystem::path& path);
bool isMarkerFile(const std::filesystem::path& path);  // .trc or .c3d

// throws InputError; a truncated file only with options.allow_truncated (trc.h)
TrcData readMarkerFile(const std::filesystem::path& path, const MarkerReadOptions& options = {});
void writeMarkerFile(const std::filesystem::path& path, const TrcData& data);

}  // namespace romscope
