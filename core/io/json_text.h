#pragma once
// Shared by the JSON readers of core/io (carrier and marker sets, calibrations): parse with a
// message that names the file and line, describe a bad value, read a whole file.
#include <filesystem>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace romscope::json_text {

// Parses text; throws InputError naming source and the line of a syntax error.
nlohmann::json parse(std::string_view text, const std::string& source);
// A value as JSON, cut to 40 characters, for messages.
std::string describe(const nlohmann::json& j);
// Three finite numbers [x, y, z]; false otherwise.
bool readVector3(const nlohmann::json& j, double out[3]);
// The whole file; throws InputError (a directory, unreadable) naming it as `what`.
std::string readFile(const std::filesystem::path& path, std::string_view what);

}  // namespace romscope::json_text
