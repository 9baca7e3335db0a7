// Marker files by extension.
#include "core/io/marker_file.h"

#include "core/io/c3d.h"
#include "core/io/input_error.h"

namespace romscope {

namespace {

std::string lowerExtension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return ext;
}

}  // namespace

bool isMarkerFile(const std::filesystem::path& path) {
  const std::string ext = lowerExtension(path);
  return ext == ".trc" || ext == ".c3d";
}

MarkerFileKind markerFileKind(const std::filesystem::path& path) {
  const std::string ext = lowerExtension(path);
  if (ext == ".trc") return MarkerFileKind::Trc;
  if (ext == ".c3d") return MarkerFileKind::C3d;
  throw InputError(path.string(), (ext.empty() ? std::string("has no extension")
                                               : "has the extension " + path.extension().string()) +
                                      ": marker files are .trc or .c3d");
}

TrcData readMarkerFile(const std::filesystem::path& path, const MarkerReadOptions& options) {
  return markerFileKind(path) == MarkerFileKind::C3d ? readC3d(path, options)
                                                     : readTrc(path, options);
}

void writeMarkerFile(const std::filesystem::path& path, const TrcData& data) {
  if (markerFileKind(path) == MarkerFileKind::C3d) {
    writeC3d(path, data);
  } else {
    writeTrc(path, data);
  }
}

}  // namespace romscope
