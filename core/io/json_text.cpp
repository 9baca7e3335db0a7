#include "core/io/json_text.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <system_error>

#include "core/io/input_error.h"

namespace romscope::json_text {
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

}  // namespace

nlohmann::json parse(std::string_view text, const std::string& source) {
  try {
    return nlohmann::json::parse(text.begin(), text.end());
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(
        source, lineOfByte(text, e.byte),
        "is not valid JSON (byte " + std::to_string(e.byte) + "): " + withoutPrefix(e.what()));
  } catch (const nlohmann::json::exception& e) {  // e.g. out_of_range: number overflow
    throw InputError(source, "is not valid JSON: " + withoutPrefix(e.what()));
  }
}

std::string describe(const nlohmann::json& j) {
  std::string s = j.dump();
  if (s.size() > 40) s = s.substr(0, 40) + "...";
  return s;
}

bool readVector3(const nlohmann::json& j, double out[3]) {
  if (!j.is_array() || j.size() != 3) return false;
  for (std::size_t a = 0; a < 3; ++a) {
    if (!j[a].is_number()) return false;
    out[a] = j[a].get<double>();
    if (!std::isfinite(out[a])) return false;
  }
  return true;
}

std::string readFile(const std::filesystem::path& path, std::string_view what) {
  const std::string source = path.string();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(source, "cannot be read: it is a directory, not " + std::string(what));
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int err = errno;
    throw InputError(
        source, std::string("cannot be opened: ") + (err ? std::strerror(err) : "unknown error"));
  }
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(source, "cannot be read: the read failed");
  return text;
}

}  // namespace romscope::json_text
