#include "core/sign/store_key.h"

#include <cctype>
#include <cstdlib>

#include "core/records/location.h"

namespace romscope::sign {
namespace {

std::string dataHome() {
  if (const char* xdg = std::getenv("XDG_DATA_HOME"); xdg && *xdg) return xdg;
  const char* home = std::getenv("HOME");
  return std::string(home && *home ? home : ".") + "/.local/share";
}

// A file name of the address: letters, digits, '.', '@', '-' kept; the rest '_'.
std::string fileNameOf(std::string text) {
  for (char& c : text)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '@' || c == '-')) c = '_';
  return text;
}

}  // namespace

std::string storeKeyPath(const StoreLocation& location) {
  if (location.kind == StoreLocation::Kind::Sqlite)
    return location.path_or_dsn + ".signing-key.pem";
  const records::PostgresAddress a = records::parsePostgresAddress(location.path_or_dsn);
  return dataHome() + "/romscope/signing-keys/" +
         fileNameOf(a.user + "@" + a.host + "_" + std::to_string(a.port) + "_" + a.dbname) + ".pem";
}

std::string storeKeyName(const StoreLocation& location) {
  return "romscope " + records::describeLocation(location);
}

}  // namespace romscope::sign
