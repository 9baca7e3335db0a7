// Reply framing (docs/combined-api.md §2.2, §2.4) with resynchronisation. The buffer is a vector
// with a read offset; consumed bytes are compacted away only when they make up most of it, so
// steady streaming costs one memmove now and then instead of one per frame.
#include <algorithm>
#include <optional>
#include <string_view>

#include "core/ndi/codec.h"
#include "core/ndi/crc.h"

namespace romscope::ndi {
namespace {

constexpr std::uint8_t kStart0 = 0xC4;
constexpr std::uint8_t kStart1 = 0xA5;
constexpr std::size_t kCompactAt = 4096;  // compact when this many consumed bytes lead

// Can this byte start an ASCII reply? Every reply romscope reads starts with a letter or digit
// (OKAY, ERROR, RESET, WARNING, hex counts, VER/GET text).
inline bool startsAscii(std::uint8_t c) {
  return (c >= '0' && c <= '9') || (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z');
}

// Bytes allowed inside ASCII reply text: printable ASCII, LF, TAB and (for VER/GET text that
// might carry Latin-1) bytes ≥ 0x80. Other control bytes are line noise. C4 A5 is handled apart.
inline bool insideAscii(std::uint8_t c) {
  return c >= 0x20 ? c != 0x7F : (c == '\n' || c == '\t');
}

inline std::uint16_t le16(const std::uint8_t* p) {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}

// Where the ASCII line that starts at `start` ends: the index of its CR, or of the first byte
// that cannot be in a reply (noise = true), or where the search stopped for want of bytes.
std::size_t scanAsciiLine(const std::uint8_t* b, std::size_t start, std::size_t end,
                          std::size_t resume, bool& noise) {
  const std::size_t limit = std::min(end, start + ReplyFramer::kMaxAsciiLine + 1);
  noise = false;
  std::size_t i = std::max(resume, start + 1);
  for (; i < limit; ++i) {
    const std::uint8_t d = b[i];
    if (d == '\r') break;
    if (d == kStart0) {
      if (i + 1 == end) break;  // cannot tell yet whether a binary frame starts here
      if (b[i + 1] == kStart1) {
        noise = true;
        break;
      }
      continue;
    }
    if (!insideAscii(d)) {
      noise = true;
      break;
    }
  }
  return i;
}

// Line noise made of printable bytes may sit in front of a short reply: the offset of a reply
// word from which the line's CRC holds ("xyOKAYA896"), if any.
std::optional<std::size_t> replyAfterNoise(std::string_view line, std::uint32_t crc) {
  const std::size_t n = line.size();
  for (const std::string_view word : {"OKAY", "ERROR", "RESET", "WARNING"}) {
    for (std::size_t at = line.find(word, 1);
         at != std::string_view::npos && at + word.size() <= n - 4; at = line.find(word, at + 1))
      if (crc16(line.substr(at, n - 4 - at)) == crc) return at;
  }
  return std::nullopt;
}

}  // namespace

void ReplyFramer::feed(std::span<const std::uint8_t> bytes) {
  if (start_ == buffer_.size()) {
    buffer_.clear();
    start_ = 0;
    scan_ = 0;
  } else if (start_ >= kCompactAt && start_ * 2 >= buffer_.size()) {
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(start_));
    scan_ = scan_ > start_ ? scan_ - start_ : 0;
    start_ = 0;
  }
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
}

void ReplyFramer::clear() {
  buffer_.clear();
  start_ = 0;
  scan_ = 0;
}

void ReplyFramer::skip(std::size_t n) {
  ++counters_.resyncs;
  counters_.skipped_bytes += n;
  start_ += n;
  scan_ = 0;
}

std::optional<ReplyFrame> ReplyFramer::next() {
  ReplyFrame frame;
  if (!next(frame)) return std::nullopt;
  return frame;
}

bool ReplyFramer::next(ReplyFrame& out) {
  for (;;) {
    if (start_ >= buffer_.size()) {
      buffer_.clear();
      start_ = 0;
      scan_ = 0;
      return false;
    }
    const std::uint8_t c = buffer_[start_];
    Step step = Step::Again;
    if (c == kStart0) {
      step = nextBinary(out);
    } else if (startsAscii(c)) {
      step = nextAscii(out);
    } else {
      std::size_t i = start_ + 1;
      while (i < buffer_.size() && !startsAscii(buffer_[i]) && buffer_[i] != kStart0) ++i;
      skip(i - start_);
    }
    if (step == Step::Frame) return true;
    if (step == Step::NeedMore) return false;
  }
}

ReplyFramer::Step ReplyFramer::nextBinary(ReplyFrame& out) {
  const std::size_t avail = buffer_.size() - start_;
  const std::uint8_t* h = buffer_.data() + start_;
  if (avail < 2) return Step::NeedMore;  // C4 alone: wait for the next byte
  if (h[1] != kStart1) {
    skip(1);
    return Step::Again;
  }
  if (avail < 6) return Step::NeedMore;
  if (crc16(std::span<const std::uint8_t>(h, 4)) != le16(h + 4)) {
    ++counters_.crc_errors;
    skip(2);  // the length cannot be trusted: look for the next frame right after C4 A5
    return Step::Again;
  }
  const std::size_t len = le16(h + 2);
  if (avail < len + 8) return Step::NeedMore;
  const std::span<const std::uint8_t> body(h + 6, len);
  const bool body_ok = crc16(body) == le16(h + 6 + len);
  if (body_ok) {
    out.type = ReplyFrame::Type::Binary;
    out.text.clear();
    out.body.assign(body.begin(), body.end());
    ++counters_.frames;
  } else {
    ++counters_.crc_errors;  // header was sound, so the whole frame is dropped
  }
  start_ += len + 8;
  scan_ = 0;
  return body_ok ? Step::Frame : Step::Again;
}

ReplyFramer::Step ReplyFramer::nextAscii(ReplyFrame& out) {
  const std::uint8_t* b = buffer_.data();
  const std::size_t end = buffer_.size();
  bool noise = false;
  const std::size_t i = scanAsciiLine(b, start_, end, scan_, noise);
  if (noise) {  // a byte that cannot be in a reply: what came before it was line noise
    skip(i - start_);
    return Step::Again;
  }
  if (i == std::min(end, start_ + kMaxAsciiLine + 1) || b[i] != '\r') {
    if (i - start_ > kMaxAsciiLine) {  // no CR within the cap: drop it all
      skip(i - start_);
      return Step::Again;
    }
    scan_ = i;  // wait for more bytes
    return Step::NeedMore;
  }
  const std::size_t n = i - start_;  // line length without the CR
  if (n < 4) {
    skip(n + 1);
    return Step::Again;
  }
  const std::string_view line(reinterpret_cast<const char*>(b + start_), n);
  std::uint32_t crc = 0;
  std::size_t text_at = 0;
  const bool hex_ok = parseHex(line.substr(n - 4), &crc);
  bool ok = hex_ok && crc16(line.substr(0, n - 4)) == crc;
  if (!ok && hex_ok) {
    if (const auto at = replyAfterNoise(line, crc)) {
      ok = true;
      text_at = *at;
      skip(text_at);
    }
  }
  if (ok) {
    out.type = ReplyFrame::Type::Ascii;
    out.text.assign(line.substr(text_at, n - 4 - text_at));
    out.body.clear();
    ++counters_.frames;
  } else {
    ++counters_.crc_errors;
  }
  start_ = i + 1;
  scan_ = 0;
  return ok ? Step::Frame : Step::Again;
}

}  // namespace romscope::ndi
