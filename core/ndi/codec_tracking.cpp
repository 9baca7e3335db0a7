// TX text (docs/combined-api.md §4) tracking replies: the parser for the driver and the formatter
// for the emulator (BX is in codec_bx.cpp). The parser never reads past its input; the stray-marker
// section is decoded by length where the sources disagree (docs/combined-api.md §8 items 3 and 4).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/ndi/codec.h"
#include "core/ndi/codec_tracking_detail.h"
#include "core/ndi/crc.h"

namespace romscope::ndi {
namespace {

using detail::fail;
using detail::kHandleDisabled;
using detail::kHandleMissing;
using detail::kHandleValid;
using detail::kReplySingleStray;
using detail::resetFrame;

// ---- TX helpers ------------------------------------------------------------------------------

bool hexField(std::string_view s, std::size_t at, std::size_t width, std::uint32_t* v) {
  return at + width <= s.size() && parseHex(s.substr(at, width), v);
}

// sign + (width − 1) decimal digits → integer
bool signedField(std::string_view s, std::size_t at, std::size_t width, long* v) {
  if (at + width > s.size() || width < 2) return false;
  const char sign = s[at];
  if (sign != '+' && sign != '-') return false;
  long x = 0;
  for (std::size_t i = at + 1; i < at + width; ++i) {
    const char c = s[i];
    if (c < '0' || c > '9') return false;
    x = x * 10 + (c - '0');
  }
  *v = sign == '-' ? -x : x;
  return true;
}

bool startsWith(std::string_view s, std::string_view prefix) {
  return s.size() >= prefix.size() && s.substr(0, prefix.size()) == prefix;
}

// 51 characters: Q0 Qx Qy Qz (6 each, ×10000), Tx Ty Tz (7 each, mm ×100), error (6, mm ×10000)
bool parseTxTransform(std::string_view s, TrackedTool* t) {
  long v = 0;
  for (int i = 0; i < 4; ++i) {
    if (!signedField(s, 6 * static_cast<std::size_t>(i), 6, &v)) return false;
    t->q[i] = static_cast<double>(v) / 10000.0;
  }
  for (int i = 0; i < 3; ++i) {
    if (!signedField(s, 24 + 7 * static_cast<std::size_t>(i), 7, &v)) return false;
    t->t_mm[i] = static_cast<double>(v) / 100.0;
  }
  if (!signedField(s, 45, 6, &v)) return false;
  t->error_mm = static_cast<double>(v) / 10000.0;
  return true;
}

bool txOutOfVolume(std::string_view oov, int i) {
  std::uint32_t digit = 0;
  parseHex(oov.substr(static_cast<std::size_t>(i / 4), 1), &digit);
  return ((digit >> (i % 4)) & 1u) != 0;
}

void addStray(TrackerFrame* frame, long x, long y, long z, bool oov) {
  if (frame->stray_count < kMaxStrays) {
    StrayMarker& m = frame->strays[frame->stray_count++];
    m.x_mm = static_cast<float>(static_cast<double>(x) / 100.0);
    m.y_mm = static_cast<float>(static_cast<double>(y) / 100.0);
    m.z_mm = static_cast<float>(static_cast<double>(z) / 100.0);
    m.out_of_volume = oov;
  } else {
    ++frame->strays_dropped;
  }
}

// Option 0x0002: 2 hex tool information, then one hex digit per marker, A first
// (docs/combined-api.md §4; IGSTK's GetTXMarkerInfo reads digit 2 + i for marker i). false leaves
// the tool as it was.
bool parseToolInfo(std::string_view rec, TrackedTool* t) {
  std::uint32_t info = 0;
  if (!hexField(rec, 0, 2, &info)) return false;
  std::uint8_t codes[kMaxToolMarkers];
  for (int i = 0; i < kMaxToolMarkers; ++i) {
    std::uint32_t c = 0;
    if (!hexField(rec, 2 + static_cast<std::size_t>(i), 1, &c)) return false;
    codes[i] = static_cast<std::uint8_t>(c);
  }
  t->has_marker_info = true;
  t->tool_info = static_cast<std::uint8_t>(info);
  for (int i = 0; i < kMaxToolMarkers; ++i) t->setMarkerInfo(i, codes[i]);
  return true;
}

// Option 0x0004 (single active stray), after 0x0002: ndicapi's ndiTXHelper reads `MISSING`,
// `DISABLED` or a 21-character position; IGSTK's HelperForTX reads 2 hex status characters and
// then the position unless the status is 00 or 02. Any of those forms is skipped. The emulator
// sends `MISSING`, which IGSTK reads as status 0 (its hex conversion stops at 'M') and then
// skips to the LF, so both read the record alike.
bool skipTxSingleStray(std::string_view* rec) {
  auto position = [](std::string_view s) {
    long v = 0;
    return signedField(s, 0, 7, &v) && signedField(s, 7, 7, &v) && signedField(s, 14, 7, &v);
  };
  if (startsWith(*rec, "MISSING")) {
    rec->remove_prefix(7);
  } else if (startsWith(*rec, "DISABLED")) {
    rec->remove_prefix(8);
  } else if (position(*rec)) {
    rec->remove_prefix(21);
  } else if (hexField(*rec, 0, 2, nullptr)) {
    rec->remove_prefix(2);
    if (position(*rec)) rec->remove_prefix(21);
  } else {
    return false;
  }
  return true;
}

// s: from the stray count up to (not including) the system status
bool parseTxStrays(std::string_view s, std::uint16_t options, TrackerFrame* frame,
                   std::string* error) {
  std::uint32_t hex_count = 0;
  if (s.size() < 2 || !parseHex(s.substr(0, 2), &hex_count)) {
    return fail(error, "TX stray section does not start with a 2-digit stray count");
  }
  int candidates[2] = {static_cast<int>(hex_count), -1};
  if (s[0] >= '0' && s[0] <= '9' && s[1] >= '0' && s[1] <= '9') {
    const int dec = (s[0] - '0') * 10 + (s[1] - '0');
    if (dec != candidates[0]) candidates[1] = dec;
  }
  for (const int n : candidates) {
    if (n < 0) continue;
    const std::size_t oov_chars = static_cast<std::size_t>(n + 3) / 4;
    if (s.size() < 2 + oov_chars) continue;
    const std::string_view oov = s.substr(2, oov_chars);
    bool oov_hex = true;
    for (std::size_t k = 0; k < oov.size(); ++k)
      oov_hex = oov_hex && parseHex(oov.substr(k, 1), nullptr);
    if (!oov_hex) continue;
    const std::size_t pos_chars = s.size() - 2 - oov_chars;
    if (pos_chars % 21 != 0) continue;
    const int reported = static_cast<int>(pos_chars / 21);
    int inside = 0;
    for (int i = 0; i < n; ++i) inside += txOutOfVolume(oov, i) ? 0 : 1;
    bool all;
    if (reported == n && (reported != inside || (options & kReplyOutOfVolume))) {
      all = true;
    } else if (reported == inside) {
      all = false;  // IGSTK/MITK: only markers inside the volume carry positions
    } else {
      continue;
    }
    const std::string_view pos = s.substr(2 + oov_chars);
    std::size_t k = 0;
    for (int i = 0; i < n; ++i) {
      const bool out = txOutOfVolume(oov, i);
      if (!all && out) continue;  // no position reported: nothing to hand on
      long v[3];
      for (int a = 0; a < 3; ++a) {
        if (!signedField(pos, 21 * k + 7 * static_cast<std::size_t>(a), 7, &v[a])) {
          return fail(error, "TX stray %d has a malformed position (expected sign and 6 digits)",
                      i + 1);
        }
      }
      ++k;
      addStray(frame, v[0], v[1], v[2], out);
    }
    return true;
  }
  return fail(error,
              "TX stray section of %zu characters fits neither a hex nor a decimal reading of "
              "its stray count '%c%c'",
              s.size(), s[0], s[1]);
}
// ---- formatting helpers ----------------------------------------------------------------------

constexpr char kHexDigits[] = "0123456789ABCDEF";

void appendHex(std::string& out, std::uint32_t v, int digits) {
  for (int i = digits - 1; i >= 0; --i) out.push_back(kHexDigits[(v >> (4 * i)) & 0xFu]);
}

// value × scale rounded, as sign + `digits` decimal digits; clamped to what fits, NaN → 0
void appendSigned(std::string& out, double value, double scale, int digits) {
  double limit = 1;
  for (int i = 0; i < digits; ++i) limit *= 10;
  limit -= 1;
  double v = value * scale;
  if (!std::isfinite(v)) v = std::isnan(v) ? 0 : (v > 0 ? limit : -limit);
  v = std::round(v);
  if (v > limit) v = limit;
  if (v < -limit) v = -limit;
  long long x = static_cast<long long>(v);
  out.push_back(x < 0 ? '-' : '+');
  if (x < 0) x = -x;
  char buf[24];
  std::snprintf(buf, sizeof buf, "%0*lld", digits, x);
  out.append(buf);
}

}  // namespace

// ---- TX --------------------------------------------------------------------------------------

bool parseTx(std::string_view text, std::uint16_t options, TrackerFrame* frame,
             std::string* error) {
  resetFrame(frame);
  if (options & kReplyToolMarkers) {
    return fail(error, "TX reply option 0x0008 (tool marker positions) is not supported");
  }
  std::uint32_t handles = 0;
  if (!hexField(text, 0, 2, &handles)) {
    return fail(error, "TX reply does not start with a 2-digit hex handle count");
  }
  std::size_t pos = 2;
  bool have_frame = false;
  for (std::uint32_t h = 1; h <= handles; ++h) {
    const std::size_t lf = text.find('\n', pos);
    if (lf == std::string_view::npos) {
      return fail(error, "TX reply ends inside handle %u's record (no LF after it)", h);
    }
    std::string_view rec = text.substr(pos, lf - pos);
    pos = lf + 1;
    TrackedTool tool;
    std::uint32_t v = 0;
    if (!hexField(rec, 0, 2, &v)) return fail(error, "TX handle %u: malformed port handle", h);
    tool.handle = static_cast<std::uint8_t>(v);
    rec.remove_prefix(2);
    bool reported_frame = false;
    if (options & kReplyTransforms) {
      bool status_follows = true;
      if (startsWith(rec, "MISSING")) {
        tool.status = kHandleMissing;
        rec.remove_prefix(7);
      } else if (startsWith(rec, "DISABLED") || startsWith(rec, "UNOCCUPIED")) {
        // docs/combined-api.md §8 item 2: DISABLED may or may not be followed by port status and
        // frame number
        tool.status = kHandleDisabled;
        rec.remove_prefix(rec[0] == 'D' ? 8 : 10);
        status_follows = hexField(rec, 0, 8, nullptr) && hexField(rec, 8, 8, nullptr);
      } else {
        if (rec.size() < 51 || !parseTxTransform(rec, &tool)) {
          return fail(error,
                      "TX handle %u: malformed transform (expected 51 characters of signed fields "
                      "or MISSING/DISABLED, got %zu characters)",
                      h, rec.size());
        }
        tool.status = kHandleValid;
        rec.remove_prefix(51);
      }
      if (status_follows) {
        std::uint32_t port = 0, number = 0;
        if (!hexField(rec, 0, 8, &port) || !hexField(rec, 8, 8, &number)) {
          return fail(error, "TX handle %u: malformed port status or frame number", h);
        }
        tool.port_status = port;
        tool.frame = number;
        reported_frame = true;
        rec.remove_prefix(16);
      }
    }
    if ((options & kReplyToolInfo) && rec.size() >= 22 && parseToolInfo(rec, &tool))
      rec.remove_prefix(22);
    if ((options & kReplySingleStray) && !rec.empty() && !skipTxSingleStray(&rec)) {
      return fail(error, "TX handle %u: malformed single active stray (option 0x0004)", h);
    }
    if (!rec.empty()) {
      return fail(error, "TX handle %u: %zu unexpected characters at the end of its record", h,
                  rec.size());
    }
    if (frame->tool_count < kMaxTools) frame->tools[frame->tool_count++] = tool;
    if (reported_frame && !have_frame) {
      frame->device_frame = tool.frame;
      have_frame = true;
    }
  }

  std::string_view rest = text.substr(pos);
  if (rest.size() < 4) {
    return fail(error, "TX reply ends before its 4-digit system status (%zu characters left)",
                rest.size());
  }
  std::uint32_t system = 0;
  if (!parseHex(rest.substr(rest.size() - 4), &system)) {
    return fail(error, "TX reply ends in a malformed system status");
  }
  frame->system_status = static_cast<std::uint16_t>(system);
  rest.remove_suffix(4);
  if (options & kReplyStrays) {
    if (!rest.empty() && rest.back() == '\n') rest.remove_suffix(1);
    return parseTxStrays(rest, options, frame, error);
  }
  if (!rest.empty()) {
    return fail(error, "TX reply has %zu unexpected characters before its system status",
                rest.size());
  }
  return true;
}

std::string formatTx(const TrackerFrame& frame, std::uint16_t options) {
  std::string out;
  const int tools = std::min<int>(frame.tool_count, kMaxTools);
  const int strays = std::min<int>(frame.stray_count, kMaxStrays);
  out.reserve(2 + 75 * static_cast<std::size_t>(tools) + 8 + 21 * static_cast<std::size_t>(strays) +
              9);
  appendHex(out, static_cast<std::uint32_t>(tools), 2);
  for (int i = 0; i < tools; ++i) {
    const TrackedTool& t = frame.tools[static_cast<std::size_t>(i)];
    appendHex(out, t.handle, 2);
    const bool disabled = t.status == kHandleDisabled;
    if (options & kReplyTransforms) {
      if (disabled) {
        out.append("DISABLED");  // docs/combined-api.md's advice: nothing after it
      } else {
        if (t.valid()) {
          for (int k = 0; k < 4; ++k) appendSigned(out, t.q[k], 10000.0, 5);
          for (int k = 0; k < 3; ++k) appendSigned(out, t.t_mm[k], 100.0, 6);
          appendSigned(out, t.error_mm, 10000.0, 5);
        } else {
          out.append("MISSING");
        }
        appendHex(out, t.port_status, 8);
        appendHex(out, t.frame, 8);
      }
    }
    if ((options & kReplyToolInfo) && !disabled) {
      appendHex(out, t.tool_info, 2);
      for (int k = 0; k < kMaxToolMarkers; ++k) out.push_back(kHexDigits[t.markerInfo(k)]);
    }
    if ((options & kReplySingleStray) && !disabled) out.append("MISSING");  // no active stray
    out.push_back('\n');
  }
  if (options & kReplyStrays) {
    appendHex(out, static_cast<std::uint32_t>(strays), 2);
    for (int d = 0; d < (strays + 3) / 4; ++d) {
      std::uint32_t digit = 0;
      for (int b = 0; b < 4 && 4 * d + b < strays; ++b) {
        if (frame.strays[static_cast<std::size_t>(4 * d + b)].out_of_volume) digit |= 1u << b;
      }
      out.push_back(kHexDigits[digit]);
    }
    for (int i = 0; i < strays; ++i) {
      const StrayMarker& m = frame.strays[static_cast<std::size_t>(i)];
      appendSigned(out, m.x_mm, 100.0, 6);
      appendSigned(out, m.y_mm, 100.0, 6);
      appendSigned(out, m.z_mm, 100.0, 6);
    }
  }
  appendHex(out, frame.system_status, 4);
  out.append(crcHex(crc16(out)));
  out.push_back('\r');
  return out;
}

}  // namespace romscope::ndi
