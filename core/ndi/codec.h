#pragma once
// The Combined API on the wire (../shared/docs/ndi-combined-api.md): commands in both forms,
// reply framing (CR-terminated ASCII with CRC, C4 A5 binary frames) with resynchronisation, and
// the parsers and formatters of the replies romscope uses. Where the fact sheet's §9 lists
// conflicting forms, the parsers accept every one of them. Status fields are unsigned.
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/tracking/tracker_frame.h"

namespace romscope::ndi {

// ---- commands -------------------------------------------------------------------------------

enum class CommandForm { Crc, Space };  // "INIT:E3A5\r" or "INIT \r"
// mnemonic and params → the bytes to send, e.g. ("BX", "0801") → "BX:080100EC\r" (CRC of
// "BX:0801" appended), or in the space form "BX 0801\r"
std::string formatCommand(std::string_view mnemonic, std::string_view params,
                          CommandForm form = CommandForm::Crc);

struct ParsedCommand {
  std::string mnemonic;  // upper-cased
  std::string params;
  bool had_crc = false;  // ':' form
  bool crc_ok = true;    // false: ':' form whose CRC does not match (device answers ERROR04)
};
// Device side: one command line without its CR. nullopt when there is no mnemonic at all.
std::optional<ParsedCommand> parseCommand(std::string_view line);

// ---- framing --------------------------------------------------------------------------------

struct ReplyFrame {
  enum class Type { Ascii, Binary } type = Type::Ascii;
  std::string text;                 // ASCII: the reply text without CRC and CR
  std::vector<std::uint8_t> body;   // Binary: the body (between header CRC and body CRC)
};

struct FramerCounters {
  std::uint64_t frames = 0;
  std::uint64_t crc_errors = 0;  // frames dropped for a bad CRC (header, body or ASCII)
  std::uint64_t resyncs = 0;     // times bytes were skipped to find the next frame start
  std::uint64_t skipped_bytes = 0;
};

// Splits a byte stream into replies. Bytes that cannot start a frame are skipped (resync);
// a frame with a bad CRC is counted and dropped. A binary frame starts with C4 A5; anything else
// is ASCII up to CR.
class ReplyFramer {
 public:
  void feed(std::span<const std::uint8_t> bytes);
  std::optional<ReplyFrame> next();  // the next complete, CRC-checked reply
  void clear();                      // drop buffered bytes (before a new command)
  const FramerCounters& counters() const { return counters_; }
  std::size_t buffered() const { return buffer_.size() - start_; }

 private:
  std::vector<std::uint8_t> buffer_;
  std::size_t start_ = 0;
  FramerCounters counters_;
};

// ---- reply parsers --------------------------------------------------------------------------

bool isOkay(std::string_view text);                          // "OKAY"
bool isReset(std::string_view text);                         // "RESET"
std::optional<std::uint8_t> parseError(std::string_view text);  // "ERROR0C" → 0x0C
// "WARNING" (code −1) or "WARNINGxx"
std::optional<int> parseWarning(std::string_view text);
std::string errorDescription(std::uint8_t code);             // fact sheet §3.6, one phrase

struct VersionInfo {
  std::string firmware;    // first line, e.g. "Polaris Spectra Control Firmware"
  std::string serial;      // after "NDI S/N:"
  std::string freeze_tag;  // after "Freeze Tag:", e.g. "Polaris Spectra Rev 007.000"
  std::vector<std::string> lines;
};
VersionInfo parseVersion(std::string_view text);

// "name=value" records separated by LF
std::vector<std::pair<std::string, std::string>> parseGet(std::string_view text);

struct HandleStatus {
  std::uint8_t handle = 0;
  std::uint16_t status = 0;  // 3 hex digits
};
std::optional<std::vector<HandleStatus>> parsePhsr(std::string_view text);
std::optional<std::uint8_t> parsePhrq(std::string_view text);  // "0A" → 0x0A

// Reply options of TX/BX (fact sheet §3.3).
inline constexpr std::uint16_t kReplyTransforms = 0x0001;
inline constexpr std::uint16_t kReplyOutOfVolume = 0x0800;
inline constexpr std::uint16_t kReplyStrays = 0x1000;

// Fill frame (tools, strays, system status; not device_frame/host_time) from a TX text or a BX
// body. false with *error set on a malformed reply. device_frame is set to the first tool's
// frame number when a tool reports one.
bool parseTx(std::string_view text, std::uint16_t options, TrackerFrame* frame, std::string* error);
bool parseBx(std::span<const std::uint8_t> body, std::uint16_t options, TrackerFrame* frame,
             std::string* error);

// ---- reply formatters (the emulator's side) -------------------------------------------------

std::string formatAsciiReply(std::string_view text);  // text + CRC + CR
// strays are all reported with positions (as with 0x0800); out-of-volume bits LSB first
std::string formatTx(const TrackerFrame& frame, std::uint16_t options);
std::vector<std::uint8_t> formatBx(const TrackerFrame& frame, std::uint16_t options);

}  // namespace romscope::ndi
