// BX binary (docs/combined-api.md §5) tracking replies: the parser for the driver and the formatter
// for the emulator. The parser never reads past its input; the stray-marker section is decoded by
// length where the sources disagree (docs/combined-api.md §8 item 3).
#include <algorithm>
#include <bit>
#include <cstdio>

#include "core/ndi/codec.h"
#include "core/ndi/codec_tracking_detail.h"
#include "core/ndi/crc.h"

namespace romscope::ndi {
namespace {

using detail::bxMarkerByte;
using detail::fail;
using detail::kBxMarkerInfoBytes;
using detail::kHandleDisabled;
using detail::kHandleValid;
using detail::kReplySingleStray;
using detail::resetFrame;

struct Reader {
  const std::uint8_t* p;
  std::size_t left;
  std::uint8_t u8() {
    --left;
    return *p++;
  }
  std::uint16_t u16() {
    const std::uint16_t v = static_cast<std::uint16_t>(p[0] | (p[1] << 8));
    p += 2;
    left -= 2;
    return v;
  }
  std::uint32_t u32() {
    const std::uint32_t v =
        static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
        (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
    p += 4;
    left -= 4;
    return v;
  }
  float f32() { return std::bit_cast<float>(u32()); }
  void skip(std::size_t n) {
    p += n;
    left -= n;
  }
};

void putU16(std::vector<std::uint8_t>& out, std::uint16_t v) {
  out.push_back(static_cast<std::uint8_t>(v & 0xFF));
  out.push_back(static_cast<std::uint8_t>(v >> 8));
}

void putU32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

void putF32(std::vector<std::uint8_t>& out, float v) {
  putU32(out, std::bit_cast<std::uint32_t>(v));
}
void putF32(std::vector<std::uint8_t>& out, double v) {
  putF32(out, static_cast<float>(v));
}

}  // namespace

// ---- BX --------------------------------------------------------------------------------------

namespace {

// Option 0x0004 (single active stray), per handle after 0x0002: a status byte, then 3 float32.
// ndicapi's ndiBXHelper reads the floats when the status is not 0x00 (or 0x0800 and the
// out-of-volume bit are set); IGSTK's HelperForBX reads them always. The emulator sends status
// 0x02 (missing) with the floats, which both read alike; a 0x00 status is ambiguous, so the
// parser takes ndicapi's reading first and IGSTK's when the first does not fit the body.
constexpr std::uint8_t kSingleStrayMissing = 0x02;

// Option 0x0008: a marker count, its out-of-volume bits (LSB first, as for strays), positions.
bool parseBxToolMarkers(Reader& r, unsigned h, ToolMarkers* kept, std::string* error) {
  if (r.left < 1) {
    return fail(error, "BX body ends before handle %u's marker count (needs 1 byte, 0 left)", h);
  }
  const std::size_t m = r.u8();
  const std::size_t need = (m + 7) / 8 + 12 * m;
  if (r.left < need) {
    return fail(error,
                "BX body ends inside handle %u's %zu marker positions (needs %zu bytes, %zu "
                "left)",
                h, m, need, r.left);
  }
  if (!kept) {
    r.skip(need);
    return true;
  }
  const std::uint8_t* oov = r.p;
  r.skip((m + 7) / 8);
  kept->markers.resize(m);
  for (std::size_t i = 0; i < m; ++i) {
    ToolMarkerPosition& p = kept->markers[i];
    p.x_mm = r.f32();
    p.y_mm = r.f32();
    p.z_mm = r.f32();
    p.out_of_volume = ((oov[i / 8] >> (i % 8)) & 1u) != 0;
  }
  return true;
}

bool parseBxHandle(Reader& r, std::uint16_t options, unsigned h, bool zero_stray_has_position,
                   TrackedTool* tool, bool* reported_frame, std::string* error, ToolMarkers* kept) {
  if (r.left < 2) {
    return fail(error, "BX body ends inside handle %u's header (needs 2 bytes, %zu left)", h,
                r.left);
  }
  tool->handle = r.u8();
  tool->status = r.u8();
  if (tool->status == kHandleDisabled) return true;
  if (options & kReplyTransforms) {
    if (tool->status == kHandleValid) {
      if (r.left < 32) {
        return fail(error, "BX body ends inside handle %u's transform (needs 32 bytes, %zu left)",
                    h, r.left);
      }
      for (double& q : tool->q) q = r.f32();
      for (double& t : tool->t_mm) t = r.f32();
      tool->error_mm = r.f32();
    }
    if (r.left < 8) {
      return fail(error,
                  "BX body ends inside handle %u's port status and frame number (needs 8 bytes, "
                  "%zu left)",
                  h, r.left);
    }
    tool->port_status = r.u32();
    tool->frame = r.u32();
    *reported_frame = true;
  }
  if (options & kReplyToolInfo) {
    if (r.left < 11) {
      return fail(error,
                  "BX body ends inside handle %u's tool and marker information (needs 11 bytes, "
                  "%zu left)",
                  h, r.left);
    }
    tool->has_marker_info = true;
    tool->tool_info = r.u8();
    const std::uint8_t* codes = r.p;
    r.skip(kBxMarkerInfoBytes);
    for (int i = 0; i < kMaxToolMarkers; ++i) {
      const std::uint8_t b = codes[bxMarkerByte(i)];  // unsigned: never sign-extended
      tool->setMarkerInfo(i, static_cast<std::uint8_t>(i % 2 ? b >> 4 : b & 0x0F));
    }
  }
  if (options & kReplySingleStray) {
    if (r.left < 1) {
      return fail(error, "BX body ends before handle %u's single active stray status", h);
    }
    const std::uint8_t status = r.u8();
    if (status != 0 || zero_stray_has_position) {
      if (r.left < 12) {
        return fail(error,
                    "BX body ends inside handle %u's single active stray position (needs 12 "
                    "bytes, %zu left)",
                    h, r.left);
      }
      r.skip(12);  // not kept: passive tools have no active stray
    }
  }
  if (options & kReplyToolMarkers) {
    if (kept) kept->handle = tool->handle;
    if (!parseBxToolMarkers(r, h, kept, error)) return false;
  }
  return true;
}

bool parseBxStrays(Reader& r, std::uint16_t options, TrackerFrame* frame, std::string* error) {
  if (r.left < 1) return fail(error, "BX body ends before the stray count (needs 1 byte, 0 left)");
  const int n = r.u8();
  const std::size_t oov_bytes = static_cast<std::size_t>(n + 7) / 8;
  if (r.left < oov_bytes + 2) {
    return fail(error,
                "BX body ends inside the out-of-volume bits of %d strays (needs %zu bytes and 2 "
                "for the system status, %zu left)",
                n, oov_bytes, r.left);
  }
  // LSB first: stray i is bit i % 8 of byte i / 8 (IGSTK's GetBXPassiveStrayOutOfVolume)
  const std::uint8_t* oov = r.p;
  r.skip(oov_bytes);
  int inside = 0;
  for (int i = 0; i < n; ++i) inside += ((oov[i / 8] >> (i % 8)) & 1u) ? 0 : 1;
  const std::size_t pos_bytes = r.left - 2;
  bool all;
  if (pos_bytes == 12 * static_cast<std::size_t>(n) &&
      (n != inside || (options & kReplyOutOfVolume))) {
    all = true;
  } else if (pos_bytes == 12 * static_cast<std::size_t>(inside)) {
    all = false;  // IGSTK: only markers inside the volume carry positions
  } else {
    return fail(error,
                "BX stray section has %zu bytes of positions, which fits neither all %d strays "
                "(%zu bytes) nor the %d inside the volume (%zu bytes)",
                pos_bytes, n, 12 * static_cast<std::size_t>(n), inside,
                12 * static_cast<std::size_t>(inside));
  }
  for (int i = 0; i < n; ++i) {
    const bool out = ((oov[i / 8] >> (i % 8)) & 1u) != 0;
    if (!all && out) continue;
    if (frame->stray_count < kMaxStrays) {
      StrayMarker& m = frame->strays[frame->stray_count++];
      m.x_mm = r.f32();
      m.y_mm = r.f32();
      m.z_mm = r.f32();
      m.out_of_volume = out;
    } else {
      r.skip(12);
      ++frame->strays_dropped;
    }
  }
  return true;
}

bool parseBxWith(std::span<const std::uint8_t> body, std::uint16_t options,
                 bool zero_stray_has_position, TrackerFrame* frame, std::string* error,
                 std::vector<ToolMarkers>* tool_markers) {
  resetFrame(frame);
  if (tool_markers) tool_markers->clear();
  Reader r{body.data(), body.size()};
  if (r.left < 1) return fail(error, "BX body is empty (needs 1 byte for the handle count)");
  const unsigned handles = r.u8();
  bool have_frame = false;
  for (unsigned h = 1; h <= handles; ++h) {
    TrackedTool tool;
    bool reported_frame = false;
    ToolMarkers kept;
    const bool keep = tool_markers && (options & kReplyToolMarkers) &&
                      tool_markers->size() < static_cast<std::size_t>(kMaxTools);
    if (!parseBxHandle(r, options, h, zero_stray_has_position, &tool, &reported_frame, error,
                       keep ? &kept : nullptr))
      return false;
    if (keep && tool.status != kHandleDisabled) tool_markers->push_back(std::move(kept));
    if (frame->tool_count < kMaxTools) frame->tools[frame->tool_count++] = tool;
    if (reported_frame && !have_frame) {
      frame->device_frame = tool.frame;
      have_frame = true;
    }
  }
  if ((options & kReplyStrays) && !parseBxStrays(r, options, frame, error)) return false;
  if (r.left < 2) {
    return fail(error, "BX body ends before the system status (needs 2 bytes, %zu left)", r.left);
  }
  frame->system_status = r.u16();
  if (r.left != 0) {
    return fail(error, "BX body has %zu unexpected bytes after the system status", r.left);
  }
  return true;
}

}  // namespace

bool parseBx(std::span<const std::uint8_t> body, std::uint16_t options, TrackerFrame* frame,
             std::string* error, std::vector<ToolMarkers>* tool_markers) {
  if (parseBxWith(body, options, false, frame, error, tool_markers)) return true;
  if (!(options & kReplySingleStray)) return false;
  // a 0x00 single-stray status with its position (IGSTK's reading); keep the first error
  return parseBxWith(body, options, true, frame, nullptr, tool_markers);
}

bool parseBx(std::span<const std::uint8_t> body, std::uint16_t options, TrackerFrame* frame,
             std::string* error) {
  return parseBx(body, options, frame, error, nullptr);
}

namespace {

void putToolInfo(std::vector<std::uint8_t>& out, const TrackedTool& t) {
  out.push_back(t.tool_info);
  std::uint8_t codes[kBxMarkerInfoBytes] = {};
  for (int i = 0; i < kMaxToolMarkers; ++i) {
    const std::uint8_t c = t.markerInfo(i);
    codes[bxMarkerByte(i)] |= static_cast<std::uint8_t>(i % 2 ? c << 4 : c);
  }
  out.insert(out.end(), codes, codes + kBxMarkerInfoBytes);
}

// The 0x0008 markers of the k-th enabled tool: tool_markers as parseBx returns them (one entry per
// enabled tool, in reply order), else the first entry with its handle. By position first, so a
// reply that names one handle twice keeps each tool's own markers.
const ToolMarkers* markersOf(std::span<const ToolMarkers> tool_markers, std::size_t k,
                             std::uint8_t handle) {
  if (k < tool_markers.size() && tool_markers[k].handle == handle) return &tool_markers[k];
  for (const ToolMarkers& t : tool_markers)
    if (t.handle == handle) return &t;
  return nullptr;
}

void putToolMarkers(std::vector<std::uint8_t>& out, const ToolMarkers* found) {
  const std::size_t n = found ? std::min<std::size_t>(found->markers.size(), 255) : 0;
  out.push_back(static_cast<std::uint8_t>(n));
  for (std::size_t byte = 0; byte < (n + 7) / 8; ++byte) {
    std::uint8_t bits = 0;
    for (std::size_t b = 0; b < 8 && 8 * byte + b < n; ++b)
      if (found->markers[8 * byte + b].out_of_volume)
        bits = static_cast<std::uint8_t>(bits | (1u << b));
    out.push_back(bits);
  }
  for (std::size_t i = 0; i < n; ++i) {
    putF32(out, found->markers[i].x_mm);
    putF32(out, found->markers[i].y_mm);
    putF32(out, found->markers[i].z_mm);
  }
}

}  // namespace

std::vector<std::uint8_t> formatBx(const TrackerFrame& frame, std::uint16_t options,
                                   std::span<const ToolMarkers> tool_markers) {
  const int tools = std::min<int>(frame.tool_count, kMaxTools);
  const int strays = std::min<int>(frame.stray_count, kMaxStrays);
  std::vector<std::uint8_t> out;
  out.reserve(6 + 1 + 54 * static_cast<std::size_t>(tools) + 8 +
              12 * static_cast<std::size_t>(strays) + 4);
  out.insert(out.end(), {0xC4, 0xA5, 0, 0, 0, 0});  // length and header CRC filled in below
  out.push_back(static_cast<std::uint8_t>(tools));
  std::size_t enabled = 0;  // enabled tools so far: the index into tool_markers
  for (int i = 0; i < tools; ++i) {
    const TrackedTool& t = frame.tools[static_cast<std::size_t>(i)];
    out.push_back(t.handle);
    out.push_back(t.status);
    if (t.status == kHandleDisabled) continue;
    const std::size_t marker_index = enabled++;
    if (options & kReplyTransforms) {
      if (t.valid()) {
        for (const double q : t.q) putF32(out, q);
        for (const double v : t.t_mm) putF32(out, v);
        putF32(out, t.error_mm);
      }
      putU32(out, t.port_status);
      putU32(out, t.frame);
    }
    if (options & kReplyToolInfo) putToolInfo(out, t);
    if (options & kReplySingleStray) {
      out.push_back(kSingleStrayMissing);  // a passive tool has no active stray
      for (int k = 0; k < 3; ++k) putF32(out, 0.0f);
    }
    if (options & kReplyToolMarkers)
      putToolMarkers(out, markersOf(tool_markers, marker_index, t.handle));
  }
  if (options & kReplyStrays) {
    out.push_back(static_cast<std::uint8_t>(strays));
    for (int byte = 0; byte < (strays + 7) / 8; ++byte) {
      std::uint8_t bits = 0;
      for (int b = 0; b < 8 && 8 * byte + b < strays; ++b) {
        if (frame.strays[static_cast<std::size_t>(8 * byte + b)].out_of_volume) {
          bits = static_cast<std::uint8_t>(bits | (1u << b));
        }
      }
      out.push_back(bits);
    }
    for (int i = 0; i < strays; ++i) {
      const StrayMarker& m = frame.strays[static_cast<std::size_t>(i)];
      putF32(out, m.x_mm);
      putF32(out, m.y_mm);
      putF32(out, m.z_mm);
    }
  }
  putU16(out, frame.system_status);
  const std::size_t len = out.size() - 6;
  out[2] = static_cast<std::uint8_t>(len & 0xFF);
  out[3] = static_cast<std::uint8_t>((len >> 8) & 0xFF);
  const std::uint16_t header_crc = crc16(std::span<const std::uint8_t>(out.data(), 4));
  out[4] = static_cast<std::uint8_t>(header_crc & 0xFF);
  out[5] = static_cast<std::uint8_t>(header_crc >> 8);
  putU16(out, crc16(std::span<const std::uint8_t>(out.data() + 6, len)));
  return out;
}

}  // namespace romscope::ndi
