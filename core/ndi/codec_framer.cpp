// Reply framing (fact sheet §2.2, §2.4) with resynchronisation. The buffer is a vector with a
// read offset; consumed bytes are compacted away only when they make up most of it, so steady
// streaming costs one memmove now and then instead of one per frame.
#include <algorithm>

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
    const std::size_t end = buffer_.size();
    if (start_ >= end) {
      buffer_.clear();
      start_ = 0;
      scan_ = 0;
      return false;
    }
    const std::uint8_t* b = buffer_.data();
    const std::size_t avail = end - start_;
    const std::uint8_t c = b[start_];

    if (c == kStart0) {
      if (avail < 2) return false;  // C4 alone: wait for the next byte
      if (b[start_ + 1] != kStart1) {
        skip(1);
        continue;
      }
      if (avail < 6) return false;
      const std::uint8_t* h = b + start_;
      if (crc16(std::span<const std::uint8_t>(h, 4)) != le16(h + 4)) {
        ++counters_.crc_errors;
        skip(2);  // the length cannot be trusted: look for the next frame right after C4 A5
        continue;
      }
      const std::size_t len = le16(h + 2);
      if (avail < len + 8) return false;
      const std::span<const std::uint8_t> body(h + 6, len);
      if (crc16(body) != le16(h + 6 + len)) {
        ++counters_.crc_errors;  // header was sound, so the whole frame is dropped
        start_ += len + 8;
        scan_ = 0;
        continue;
      }
      out.type = ReplyFrame::Type::Binary;
      out.text.clear();
      out.body.assign(body.begin(), body.end());
      start_ += len + 8;
      scan_ = 0;
      ++counters_.frames;
      return true;
    }

    if (!startsAscii(c)) {
      std::size_t i = start_ + 1;
      while (i < end && !startsAscii(b[i]) && b[i] != kStart0) ++i;
      skip(i - start_);
      continue;
    }

    // ASCII: scan for CR, resuming where the last call stopped.
    const std::size_t limit = std::min(end, start_ + kMaxAsciiLine + 1);
    std::size_t i = std::max(scan_, start_ + 1);
    bool noise = false;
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
    if (noise) {  // a byte that cannot be in a reply: what came before it was line noise
      skip(i - start_);
      continue;
    }
    if (i == limit || b[i] != '\r') {
      if (i - start_ > kMaxAsciiLine) {  // no CR within the cap: drop it all
        skip(i - start_);
        continue;
      }
      scan_ = i;  // wait for more bytes
      return false;
    }

    const std::size_t n = i - start_;  // line length without the CR
    if (n < 4) {
      skip(n + 1);
      continue;
    }
    const std::string_view line(reinterpret_cast<const char*>(b + start_), n);
    std::uint32_t crc = 0;
    std::size_t text_at = 0;
    const bool hex_ok = parseHex(line.substr(n - 4), &crc);
    bool ok = hex_ok && crc16(line.substr(0, n - 4)) == crc;
    if (!ok && hex_ok) {
      // Line noise made of printable bytes may sit in front of a short reply: look for the
      // start of one whose CRC holds ("xyOKAYA896").
      for (const std::string_view word : {"OKAY", "ERROR", "RESET", "WARNING"}) {
        std::size_t at = line.find(word, 1);
        while (!ok && at != std::string_view::npos && at + word.size() <= n - 4) {
          if (crc16(line.substr(at, n - 4 - at)) == crc) {
            ok = true;
            text_at = at;
          } else {
            at = line.find(word, at + 1);
          }
        }
        if (ok) break;
      }
      if (ok) skip(text_at);
    }
    if (!ok) {
      ++counters_.crc_errors;
      start_ = i + 1;
      scan_ = 0;
      continue;
    }
    out.type = ReplyFrame::Type::Ascii;
    out.text.assign(line.substr(text_at, n - 4 - text_at));
    out.body.clear();
    start_ = i + 1;
    scan_ = 0;
    ++counters_.frames;
    return true;
  }
}

}  // namespace romscope::ndi
