// Commands in both forms (docs/combined-api.md §2.1): "MNEMONIC:params" + CRC + CR, or "MNEMONIC
// params" + CR without CRC.
#include <cctype>

#include "core/ndi/codec.h"
#include "core/ndi/crc.h"

namespace romscope::ndi {

std::string formatCommand(std::string_view mnemonic, std::string_view params, CommandForm form) {
  std::string out;
  out.reserve(mnemonic.size() + params.size() + 6);
  out.append(mnemonic);
  if (form == CommandForm::Crc) {
    out.push_back(':');
    out.append(params);
    out.append(crcHex(crc16(out)));
  } else {
    out.push_back(' ');
    out.append(params);
  }
  out.push_back('\r');
  return out;
}

// Rules (codec.h):
// - the mnemonic is the leading run of letters and digits, upper-cased; none → nullopt;
// - "MN" alone: no CRC, no params; "MN params": space form, params verbatim (may hold spaces
//   and '='); anything else directly after the mnemonic (not ':'/' '): params verbatim, no CRC;
// - "MN:..." always carries a CRC (docs/combined-api.md §2.1): the last 4 characters after ':' are
//   the CRC of everything before them (as received, so a lower-case "bx:0801" is checked as sent),
//   hex in either case. Fewer than 4 characters after ':' or a non-hex tail → had_crc = true,
//   crc_ok = false and params = everything after ':' ("INIT:" alone is a CRC error, ERROR04);
//   "INIT:E3A5" → params "", crc_ok = true.
// A trailing CR or LF (the line terminator) is ignored.
std::optional<ParsedCommand> parseCommand(std::string_view line) {
  while (!line.empty() && (line.back() == '\r' || line.back() == '\n')) line.remove_suffix(1);
  std::size_t n = 0;
  while (n < line.size() && std::isalnum(static_cast<unsigned char>(line[n]))) ++n;
  if (n == 0) return std::nullopt;

  ParsedCommand cmd;
  cmd.mnemonic.assign(line.substr(0, n));
  for (char& c : cmd.mnemonic) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (n == line.size()) return cmd;

  const char sep = line[n];
  if (sep == ' ') {
    cmd.params.assign(line.substr(n + 1));
    return cmd;
  }
  if (sep != ':') {
    cmd.params.assign(line.substr(n));
    return cmd;
  }
  cmd.had_crc = true;
  const std::string_view rest = line.substr(n + 1);
  std::uint32_t crc = 0;
  if (rest.size() < 4 || !parseHex(rest.substr(rest.size() - 4), &crc)) {
    cmd.crc_ok = false;
    cmd.params.assign(rest);
    return cmd;
  }
  cmd.params.assign(rest.substr(0, rest.size() - 4));
  cmd.crc_ok = crc16(line.substr(0, line.size() - 4)) == crc;
  return cmd;
}

}  // namespace romscope::ndi
