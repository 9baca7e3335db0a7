#pragma once
// The Combined API on the wire (docs/combined-api.md): commands in both forms,
// reply framing (CR-terminated ASCII with CRC, C4 A5 binary frames) with resynchronisation, and
// the parsers and formatters of the replies romscope uses. Where docs/combined-api.md §8 lists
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
// Rules: the mnemonic is the leading run of letters and digits. "INIT" → no CRC, no params;
// "BX 0801" → params "0801" verbatim (spaces and '=' allowed); "MN:..." always carries a CRC:
// its last 4 characters (hex, either case) must be the CRC of everything before them as
// received, else crc_ok = false. With fewer than 4 characters after ':' or a non-hex tail
// (e.g. "INIT:" alone) had_crc = true, crc_ok = false and params = all after ':'.
// "INIT:E3A5" → params "", crc_ok. A trailing CR/LF is ignored.
std::optional<ParsedCommand> parseCommand(std::string_view line);

// ---- framing --------------------------------------------------------------------------------

struct ReplyFrame {
  enum class Type { Ascii, Binary } type = Type::Ascii;
  std::string text;                // ASCII: the reply text without CRC and CR
  std::vector<std::uint8_t> body;  // Binary: the body (between header CRC and body CRC)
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
// Rules in detail:
// - binary: C4 A5, uint16 length, uint16 header CRC (over the 4 bytes before it), body, uint16
//   body CRC; the framer waits for all length + 8 bytes, so CR bytes inside a body are data. A bad
//   header CRC counts a CRC error and drops only C4 A5 (the search resumes right after them); a
//   bad body CRC counts a CRC error and drops the whole frame.
// - ASCII: starts with a letter or digit and ends at CR; the last 4 characters before the CR are
//   the CRC (hex, either case) of the text before them. A bad CRC counts a CRC error and drops
//   the line, unless OKAY/ERROR/RESET/WARNING starts inside it with a matching CRC (printable
//   line noise in front of a reply: those bytes count as a resync).
// - line noise: bytes that cannot start a reply, control bytes other than LF/TAB inside a line,
//   and C4 A5 inside a line end the line so far; they are skipped and counted as one resync per
//   run (skipped_bytes counts them). A line without CR longer than kMaxAsciiLine is dropped the
//   same way, so garbage cannot grow the buffer without bound. Lines under 4 characters too.
class ReplyFramer {
 public:
  static constexpr std::size_t kMaxAsciiLine = 64 * 1024;

  void feed(std::span<const std::uint8_t> bytes);
  std::optional<ReplyFrame> next();  // the next complete, CRC-checked reply
  // Same, into *out, reusing its string and vector capacity (no allocation once warm).
  bool next(ReplyFrame& out);
  void clear();  // drop buffered bytes (before a new command)
  const FramerCounters& counters() const { return counters_; }
  std::size_t buffered() const { return buffer_.size() - start_; }

 private:
  void skip(std::size_t n);                    // resync: drop n bytes at start_
  enum class Step { Frame, NeedMore, Again };  // a frame in out; wait for bytes; look again
  Step nextBinary(ReplyFrame& out);            // at C4: a binary frame
  Step nextAscii(ReplyFrame& out);             // at a letter or digit: an ASCII reply line

  std::vector<std::uint8_t> buffer_;
  std::size_t start_ = 0;
  std::size_t scan_ = 0;  // how far the pending ASCII line has been searched for CR
  FramerCounters counters_;
};

// ---- reply parsers --------------------------------------------------------------------------

// 1 to 8 hex digits, either case → *value (may be null); false on anything else.
bool parseHex(std::string_view digits, std::uint32_t* value);

bool isOkay(std::string_view text);                             // "OKAY"
bool isReset(std::string_view text);                            // "RESET"
std::optional<std::uint8_t> parseError(std::string_view text);  // "ERROR0C" → 0x0C
// "WARNING" (code −1) or "WARNINGxx"
std::optional<int> parseWarning(std::string_view text);
std::string errorDescription(std::uint8_t code);  // docs/combined-api.md §3.6, one phrase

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

// Reply options of TX/BX (docs/combined-api.md §3.3).
inline constexpr std::uint16_t kReplyTransforms = 0x0001;
inline constexpr std::uint16_t kReplyToolInfo = 0x0002;     // tool and marker information
inline constexpr std::uint16_t kReplyToolMarkers = 0x0008;  // BX: each tool's marker positions
inline constexpr std::uint16_t kReplyOutOfVolume = 0x0800;
inline constexpr std::uint16_t kReplyStrays = 0x1000;

// Fill frame (tools, strays, system status; not device_frame/host_time) from a TX text or a BX
// body. false with *error set on a malformed reply. device_frame is set to the first tool's
// frame number when a tool reports one.
// - text is the TX reply without CRC and CR (as ReplyFramer gives it); body is the BX body
//   (between header CRC and body CRC). tool_count, stray_count, strays_dropped and
//   system_status are reset first; on failure *frame is left partly filled. error may be null.
// - options: the reply options that were requested. 0x0001, 0x0002 (tool and marker
//   information: TrackedTool::tool_info and markerInfo()), 0x0004 (single active stray, skipped: TX
//   `MISSING`/`DISABLED`/21 characters or IGSTK's 2 hex + 21; BX a status byte + 3 float32, which
//   ndicapi leaves out after status 0x00 and IGSTK never does; both readings are tried,
//   docs/combined-api.md §8 item 5), 0x0800 and 0x1000 are understood, in BX also 0x0008 (per-tool
//   markers: see the overload below).
// - handle status: valid 0x01 (transform, port status, frame), missing 0x02 (port status and
//   frame only), disabled 0x04 (nothing more in BX; in TX `DISABLED` with or without 8 + 8 hex
//   characters of port status and frame, docs/combined-api.md §8 item 2). Any other BX status is
//   read like missing. TX `UNOCCUPIED` is read like `DISABLED`. Beyond kMaxTools handles the rest
//   are read and skipped. Port and system status are unsigned.
// - strays (0x1000): the TX stray count is hex (ndicapi, MITK) or decimal (IGSTK); positions
//   may be given for every counted marker or only for those inside the volume
//   (docs/combined-api.md §8 items 3, 4). The reading whose length matches the reply is taken.
//   strays[] holds the markers that came with a position, in reply order, with their out-of-volume
//   flag; a marker whose position was left out is not listed. Beyond kMaxStrays the rest are
//   counted in strays_dropped.
bool parseTx(std::string_view text, std::uint16_t options, TrackerFrame* frame, std::string* error);
bool parseBx(std::span<const std::uint8_t> body, std::uint16_t options, TrackerFrame* frame,
             std::string* error);

// BX option 0x0008: one tool's own markers as the device measured them (docs/polaris-emulator.md).
struct ToolMarkerPosition {
  float x_mm = 0, y_mm = 0, z_mm = 0;
  bool out_of_volume = false;
};
struct ToolMarkers {
  std::uint8_t handle = 0;
  std::vector<ToolMarkerPosition> markers;  // in reply order
};
// The same, also keeping each tool's 0x0008 markers in *tool_markers (cleared first; one entry
// per handle that carried the section, at most kMaxTools). tool_markers may be null.
bool parseBx(std::span<const std::uint8_t> body, std::uint16_t options, TrackerFrame* frame,
             std::string* error, std::vector<ToolMarkers>* tool_markers);

// ---- reply formatters (the emulator's side) -------------------------------------------------

std::string formatAsciiReply(std::string_view text);  // text + CRC + CR
// The complete reply as the device sends it: formatTx gives text + CRC + CR, formatBx the whole
// frame (C4 A5, length, header CRC, body, body CRC). Strays are all reported with positions (as
// with 0x0800), the TX stray count in hex. Handles with status 0x04 come out as `DISABLED` + LF
// in TX (nothing after it) and as handle + status in BX; other non-valid handles as `MISSING`.
// With 0x0002 each non-disabled tool's tool_info and marker codes go out (TX: 2 hex tool
// information, then 20 hex digits, marker A first; BX: a byte, then 10 bytes with marker A in the
// low nibble of the last byte, B in its high nibble, … T in the high nibble of the first, the
// order ndicapi's ndiGetBXMarkerInfo reads); with BX 0x0008 each non-disabled handle reports the
// markers given for it in tool_markers (none when it is not listed). With 0x0004 (after 0x0002,
// before 0x0008) each non-disabled handle reports no active stray, as a passive tool does: TX
// `MISSING` (ndicapi's form; IGSTK reads it as status 0), BX status 0x02 (missing) + 3 float32
// zeros (read alike by ndicapi, which reads the floats for any non-zero status, and IGSTK, which
// always reads them). TX fields are rounded and clamped to their widths.
//
// Out-of-volume bits: docs/combined-api.md's sources do not document which bit is which marker, and
// ndicapi stores the bits without a getter to decode them. The one decoder found is IGSTK's
// (igstkNDICommandInterpreter.cxx): GetTXPassiveStrayOutOfVolume takes bit (i & 3) of hex digit
// i >> 2, GetBXPassiveStrayOutOfVolume bit (i & 7) of byte i >> 3, i.e. LSB first, digits and
// bytes in marker order. romscope does the same both ways. Three strays with the first out of
// volume → TX digit `1`, BX byte 0x01.
std::string formatTx(const TrackerFrame& frame, std::uint16_t options);
std::vector<std::uint8_t> formatBx(const TrackerFrame& frame, std::uint16_t options,
                                   std::span<const ToolMarkers> tool_markers = {});

}  // namespace romscope::ndi
