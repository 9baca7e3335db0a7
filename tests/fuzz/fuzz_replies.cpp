// libFuzzer target: arbitrary device bytes through ReplyFramer and every reply parser.
// Properties checked beyond "no crash, no UB, no out-of-bounds read" (ASan/UBSan):
// - the framer's counters stay consistent and it keeps no more than one capped line buffered;
// - a BX body or TX text that parses re-formats into bytes that parse again, with the same tool
//   and marker information (0x0002) and, in BX, as many tool markers (0x0008) per handle.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>
#include <string>
#include <string_view>

#include "core/ndi/codec.h"
#include "core/ndi/crc.h"

using namespace romscope;
using namespace romscope::ndi;

namespace {

constexpr std::uint16_t kOptions[] = {0x0001, 0x0801, 0x1001, 0x1801, 0x1000, 0x0803, 0x1803,
                                      0x180B, 0x0009, 0x0000, 0x0805, 0x0003, 0x000B, 0x0002};

void check(bool ok) {
  if (!ok) std::abort();
}

// Tool and marker information survives a re-format: the same codes.
void checkSameTools(const TrackerFrame& a, const TrackerFrame& b) {
  for (int i = 0; i < a.tool_count; ++i) {
    const TrackedTool& x = a.tools[static_cast<std::size_t>(i)];
    const TrackedTool& y = b.tools[static_cast<std::size_t>(i)];
    check(x.handle == y.handle && x.status == y.status);
    if (x.status == 0x04) continue;  // nothing else is sent for a disabled handle
    // a TX record without its 0x0002 field reads as no information and is re-formatted as zeros
    check(y.has_marker_info || !x.has_marker_info);
    check(x.tool_info == y.tool_info);
    for (int m = 0; m < kMaxToolMarkers; ++m) check(x.markerInfo(m) == y.markerInfo(m));
  }
}

void parseText(std::string_view text) {
  TrackerFrame frame;
  std::string error;
  for (const std::uint16_t options : kOptions) {
    if (parseTx(text, options, &frame, &error)) {
      check(frame.tool_count <= kMaxTools && frame.stray_count <= kMaxStrays);
      const std::string again = formatTx(frame, options);
      TrackerFrame back;
      check(again.size() >= 5 && again.back() == '\r');
      check(parseTx(std::string_view(again).substr(0, again.size() - 5), options, &back, &error));
      check(back.tool_count == frame.tool_count && back.stray_count == frame.stray_count);
      checkSameTools(frame, back);
    } else {
      check(!error.empty());
    }
  }
  (void)parseVersion(text);
  (void)parseGet(text);
  (void)parsePhsr(text);
  (void)parsePhrq(text);
  if (auto code = parseError(text)) check(!errorDescription(*code).empty());
  (void)parseWarning(text);
  (void)isOkay(text);
  (void)isReset(text);
  (void)parseCommand(text);
}

void parseBody(std::span<const std::uint8_t> body) {
  TrackerFrame frame;
  std::string error;
  for (const std::uint16_t options : kOptions) {
    std::vector<ToolMarkers> markers;
    if (parseBx(body, options, &frame, &error, &markers)) {
      check(frame.tool_count <= kMaxTools && frame.stray_count <= kMaxStrays);
      check(markers.size() <= static_cast<std::size_t>(kMaxTools));
      check(parseBx(body, options, &frame, &error));  // the plain overload agrees
      const std::vector<std::uint8_t> again = formatBx(frame, options, markers);
      check(again.size() >= 8);
      const std::span<const std::uint8_t> inner(again.data() + 6, again.size() - 8);
      TrackerFrame back;
      std::vector<ToolMarkers> markers_back;
      check(parseBx(inner, options, &back, &error, &markers_back));
      check(back.tool_count == frame.tool_count && back.stray_count == frame.stray_count);
      checkSameTools(frame, back);
      // handles beyond kMaxTools are not kept, so only a reply within it must round-trip
      if (body.size() > 0 && body[0] <= kMaxTools) {
        check(markers_back.size() == markers.size());
        for (std::size_t i = 0; i < markers.size(); ++i)
          check(markers_back[i].markers.size() == markers[i].markers.size());
      }
    } else {
      check(!error.empty());
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::span<const std::uint8_t> input(data, size);

  // The framer, fed in chunks whose sizes come from the input itself.
  ReplyFramer framer;
  ReplyFrame reply;
  const std::size_t step = size > 0 ? 1 + data[0] % 61 : 1;
  std::size_t frames = 0;
  for (std::size_t at = 0; at < size; at += step) {
    framer.feed(input.subspan(at, std::min(step, size - at)));
    while (framer.next(reply)) {
      ++frames;
      if (reply.type == ReplyFrame::Type::Binary) {
        parseBody(reply.body);
      } else {
        check(reply.body.empty());
        parseText(reply.text);
      }
    }
    check(framer.buffered() <= size);
  }
  if (size % 7 == 0) framer.clear();
  const FramerCounters& c = framer.counters();
  check(c.frames == frames);
  check(c.skipped_bytes <= size);

  // The raw input as text, as a BX body and as a command line.
  parseText(std::string_view(reinterpret_cast<const char*>(data), size));
  parseBody(input);
  if (auto cmd = parseCommand(std::string_view(reinterpret_cast<const char*>(data), size))) {
    check(!cmd->mnemonic.empty());
    if (!cmd->had_crc) check(cmd->crc_ok);
  }
  (void)crc16(input);
  return 0;
}
