#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <pwd.h>
#include <unistd.h>

#include "core/records/location.h"

namespace romscope {
namespace records {
namespace {

constexpr const char* kExpected = "; expected postgresql://USER@HOST:PORT/DBNAME";

bool startsWith(const std::string& s, std::string_view prefix) {
  return s.compare(0, prefix.size(), prefix) == 0;
}

std::size_t schemeLength(const std::string& dsn) {
  if (startsWith(dsn, "postgresql://")) return 13;
  if (startsWith(dsn, "postgres://")) return 11;
  return 0;
}

// The user part ends at the last '@': a password may hold an unescaped '/', '?' or '@'.
std::size_t userEnd(const std::string& dsn) {
  const std::size_t start = schemeLength(dsn), at = dsn.rfind('@');
  return start > 0 && at != std::string::npos && at >= start ? at : std::string::npos;
}

// The address as messages may show it: a password replaced by ***.
std::string redacted(const std::string& dsn) {
  const std::size_t at = userEnd(dsn), colon = dsn.find(':', schemeLength(dsn));
  if (at == std::string::npos || colon == std::string::npos || colon > at) return dsn;
  return dsn.substr(0, colon + 1) + "***" + dsn.substr(at);
}

[[noreturn]] void fail(const std::string& dsn, const std::string& what) {
  throw StoreError("the PostgreSQL address " + redacted(dsn) + " " + what + kExpected);
}

// %XX escapes (RFC 3986), as in libpq's own URIs.
std::string decoded(const std::string& dsn, const std::string& text, const char* part) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '%') {
      out += text[i];
      continue;
    }
    if (i + 2 >= text.size() || !std::isxdigit(static_cast<unsigned char>(text[i + 1])) ||
        !std::isxdigit(static_cast<unsigned char>(text[i + 2])))
      fail(dsn, std::string("has a bad %-escape in its ") + part);
    out += static_cast<char>(std::stoi(text.substr(i + 1, 2), nullptr, 16));
    i += 2;
  }
  return out;
}

int parsePort(const std::string& dsn, const std::string& text) {
  const bool digits = !text.empty() && text.size() <= 5 &&
                      text.find_first_not_of("0123456789") == std::string::npos;
  const int port = digits ? std::stoi(text) : 0;
  if (port < 1 || port > 65535)
    fail(dsn, "has port \"" + text + "\", which is not a number from 1 to 65535");
  return port;
}

bool plainHost(const std::string& host) {
  for (const char c : host)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-') return false;
  return !host.empty();
}

void parseHostPort(const std::string& dsn, const std::string& text, PostgresAddress& a) {
  std::string port;
  if (startsWith(text, "[")) {  // [IPv6]
    const std::size_t close = text.find(']');
    if (close == std::string::npos) fail(dsn, "has an unclosed [ in its host");
    a.host = text.substr(1, close - 1);
    if (close + 1 < text.size()) {
      if (text[close + 1] != ':') fail(dsn, "has text after its [host]");
      port = text.substr(close + 2);
      a.port = parsePort(dsn, port);
    }
    if (a.host.empty() || a.host.find_first_not_of("0123456789abcdefABCDEF:.") != std::string::npos)
      fail(dsn, "has a bad IPv6 host");
    return;
  }
  const std::size_t colon = text.find(':');
  a.host = decoded(dsn, text.substr(0, colon), "host");
  if (colon != std::string::npos) a.port = parsePort(dsn, text.substr(colon + 1));
  if (a.host.empty()) fail(dsn, "names no host (USER@HOST)");
  if (!plainHost(a.host) && !startsWith(a.host, "/"))  // a socket folder, %2F-escaped
    fail(dsn, "has a bad host name (letters, digits, '.' and '-' only)");
}

void parseOptions(const std::string& dsn, const std::string& query, PostgresAddress& a) {
  std::size_t start = 0;
  while (start <= query.size()) {
    const std::size_t end = std::min(query.find('&', start), query.size());
    const std::string item = query.substr(start, end - start);
    const std::size_t eq = item.find('=');
    const std::string key = item.substr(0, eq);
    const bool word =
        !key.empty() && key.find_first_not_of("abcdefghijklmnopqrstuvwxyz_") == std::string::npos;
    if (eq == std::string::npos || !word || key == "user" || key == "password" || key == "host" ||
        key == "port" || key == "dbname")
      fail(dsn, "has a bad option \"" + item.substr(0, eq) + "\" (after ?: key=value&…)");
    a.options.emplace_back(key, decoded(dsn, item.substr(eq + 1), "options"));
    start = end + 1;
  }
}

std::string quoted(const std::string& value) {
  std::string out = "'";
  for (const char c : value) {
    if (c == '\\' || c == '\'') out += '\\';
    out += c;
  }
  return out + "'";
}

std::string defaultSqlitePath() {
  const char* xdg = std::getenv("XDG_DATA_HOME");
  std::filesystem::path base;
  if (xdg && xdg[0] == '/') {  // the XDG spec: relative values are ignored
    base = xdg;
  } else {
    const char* home = std::getenv("HOME");
    if (!home || !*home)
      if (const passwd* pw = getpwuid(geteuid())) home = pw->pw_dir;
    if (!home || !*home)
      throw StoreError("no place for the store: set HOME, XDG_DATA_HOME or ROMSCOPE_DB");
    base = std::filesystem::path(home) / ".local" / "share";
  }
  return (base / "romscope" / "romscope.db").string();
}

}  // namespace

PostgresAddress parsePostgresAddress(const std::string& dsn) {
  const std::size_t start = schemeLength(dsn);
  if (start == 0) fail(dsn, "does not start with postgresql://");
  const std::size_t at = userEnd(dsn);
  if (at == std::string::npos) fail(dsn, "names no user (USER@HOST)");
  PostgresAddress a;
  const std::string userinfo = dsn.substr(start, at - start);
  const std::size_t colon = userinfo.find(':');
  a.user = decoded(dsn, userinfo.substr(0, colon), "user");
  if (colon != std::string::npos) a.password = decoded(dsn, userinfo.substr(colon + 1), "password");
  if (a.user.empty()) fail(dsn, "names no user (USER@HOST)");
  std::string rest = dsn.substr(at + 1);  // HOST[:PORT]/DBNAME[?OPTIONS]
  if (const std::size_t q = rest.find('?'); q != std::string::npos) {
    parseOptions(dsn, rest.substr(q + 1), a);
    rest.resize(q);
  }
  const std::size_t slash = rest.find('/');
  if (slash == std::string::npos || slash + 1 == rest.size())
    fail(dsn, "names no database (…/DBNAME)");
  a.dbname = decoded(dsn, rest.substr(slash + 1), "database name");
  if (a.dbname.find('/') != std::string::npos) fail(dsn, "has a '/' in its database name");
  parseHostPort(dsn, rest.substr(0, slash), a);
  return a;
}

std::string libpqConnectString(const PostgresAddress& a) {
  std::string s = "host=" + quoted(a.host) + " port=" + quoted(std::to_string(a.port)) +
                  " dbname=" + quoted(a.dbname) + " user=" + quoted(a.user) +
                  " connect_timeout='10' application_name='romscope'";
  if (!a.password.empty()) s += " password=" + quoted(a.password);
  for (const auto& [key, value] : a.options) s += " " + key + "=" + quoted(value);
  return s;
}

std::string describeLocation(const StoreLocation& location) {
  if (location.kind == StoreLocation::Kind::Sqlite) return "SQLite " + location.path_or_dsn;
  const PostgresAddress a = parsePostgresAddress(location.path_or_dsn);
  const std::string host = a.host.find(':') != std::string::npos ? "[" + a.host + "]" : a.host;
  return "PostgreSQL " + a.user + "@" + host + ":" + std::to_string(a.port) + "/" + a.dbname;
}

}  // namespace records

StoreLocation resolveStoreLocation(const std::string& option) {
  std::string text = option;
  if (text.empty())
    if (const char* env = std::getenv("ROMSCOPE_DB")) text = env;
  if (text.empty()) return {StoreLocation::Kind::Sqlite, records::defaultSqlitePath()};
  if (records::schemeLength(text) > 0) {
    records::parsePostgresAddress(text);  // validated now, so a typo is found before any work
    return {StoreLocation::Kind::Postgresql, text};
  }
  if (const std::size_t scheme = text.find("://"); scheme != std::string::npos)
    throw StoreError("unknown kind of store \"" + text.substr(0, scheme) +
                     "://\": give a file path or postgresql://USER@HOST:PORT/DBNAME");
  return {StoreLocation::Kind::Sqlite, std::filesystem::absolute(text).lexically_normal().string()};
}

}  // namespace romscope
