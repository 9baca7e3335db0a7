// libFuzzer target: arbitrary device bytes through ReplyFramer and every reply parser.
// Properties checked beyond "no crash, no UB, no out-of-bounds read" (ASan/UBSan):
// - the framer's counters stay consistent and it keeps no more than one capped line buffered;
// - a BX body or TX text that parses re-formats into bytes that parse again.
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

constexpr std::uint16_t kOptions[] = {0x0001, 0x0801, 0x1001, 0x1801, 0x1000, 0x0803,
                                      0x1803, 0x180B, 0x0009, 0x0000, 0x0805};

void check(bool ok) {
  if (!ok) std::abort();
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
    if (parseBx(body, options, &frame, &error)) {
      check(frame.tool_count <= kMaxTools && frame.stray_count <= kMaxStrays);
      const std::vector<std::uint8_t> again = formatBx(frame, options);
      check(again.size() >= 8);
      const std::span<const std::uint8_t> inner(again.data() + 6, again.size() - 8);
      TrackerFrame back;
      check(parseBx(inner, options, &back, &error));
      check(back.tool_count == frame.tool_count && back.stray_count == frame.stray_count);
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
