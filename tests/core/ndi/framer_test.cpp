// ReplyFramer: ASCII and binary frames however the bytes are chunked, CRC failures counted and
// skipped, resynchronisation after line noise, and the unsigned status fields end to end.
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "core/ndi/codec.h"
#include "core/ndi/crc.h"

using namespace romscope;
using namespace romscope::ndi;

namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes bytesOf(std::string_view s) {
  return Bytes(s.begin(), s.end());
}

Bytes cat(std::initializer_list<Bytes> parts) {
  Bytes out;
  for (const Bytes& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

const Bytes kBx0801 = {0xc4, 0xa5, 0x2d, 0x00, 0x30, 0x43, 0x01, 0x0a, 0x01, 0x00, 0x00,
                       0x80, 0x3f, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
                       0x00, 0x00, 0x00, 0xa4, 0x70, 0x45, 0x41, 0xb8, 0x1e, 0x63, 0xc2,
                       0x00, 0x80, 0xbb, 0xc4, 0x9a, 0x99, 0x19, 0x3e, 0x31, 0x00, 0x00,
                       0x00, 0x65, 0x00, 0x00, 0x00, 0x00, 0x00, 0xf0, 0x4b};
const Bytes kBxMissing = {0xc4, 0xa5, 0x0d, 0x00, 0x29, 0x83, 0x01, 0x0a, 0x02, 0x11, 0x00,
                          0x00, 0x00, 0x65, 0x00, 0x00, 0x00, 0x00, 0x00, 0x48, 0x84};
const std::string kTx0801 =
    "010A+10000+00000+00000+00000+001234-005678-150000+015000000003100000065\n00009917\r";

std::vector<ReplyFrame> drain(ReplyFramer& f) {
  std::vector<ReplyFrame> out;
  while (auto r = f.next()) out.push_back(std::move(*r));
  return out;
}

Bytes bodyOf(const Bytes& frame) {
  return Bytes(frame.begin() + 6, frame.end() - 2);
}

bool isAscii(const ReplyFrame& r, std::string_view text) {
  return r.type == ReplyFrame::Type::Ascii && r.text == text;
}

bool isBinary(const ReplyFrame& r, const Bytes& frame) {
  return r.type == ReplyFrame::Type::Binary && r.body == bodyOf(frame);
}

}  // namespace

TEST_CASE("single ASCII and binary frames") {
  ReplyFramer f;
  f.feed(bytesOf("OKAYA896\r"));
  auto r = f.next();
  REQUIRE(r);
  CHECK(isAscii(*r, "OKAY"));
  CHECK_FALSE(f.next());
  f.feed(kBx0801);
  r = f.next();
  REQUIRE(r);
  CHECK(isBinary(*r, kBx0801));
  CHECK(r->body.size() == 45);
  CHECK(f.counters().frames == 2);
  CHECK(f.counters().crc_errors == 0);
  CHECK(f.counters().resyncs == 0);
  CHECK(f.buffered() == 0);
}

TEST_CASE("multi-line TX text and lower-case CRC hex") {
  ReplyFramer f;
  f.feed(bytesOf(kTx0801));
  f.feed(bytesOf("OKAYa896\r"));
  const auto frames = drain(f);
  REQUIRE(frames.size() == 2);
  CHECK(isAscii(frames[0], kTx0801.substr(0, kTx0801.size() - 5)));
  CHECK(isAscii(frames[1], "OKAY"));
}

TEST_CASE("frames split at every byte and joined in one chunk give the same result") {
  const Bytes stream = cat({bytesOf("OKAYA896\r"), kBx0801, bytesOf(kTx0801), kBxMissing,
                            bytesOf("ERROR0C4E42\r"), kBx0801});
  for (std::size_t chunk : {std::size_t{1}, std::size_t{2}, std::size_t{3}, std::size_t{5},
                            std::size_t{7}, std::size_t{13}, std::size_t{64}, stream.size()}) {
    CAPTURE(chunk);
    ReplyFramer f;
    std::vector<ReplyFrame> frames;
    for (std::size_t at = 0; at < stream.size(); at += chunk) {
      const std::size_t n = std::min(chunk, stream.size() - at);
      f.feed(std::span<const std::uint8_t>(stream.data() + at, n));
      for (auto got = drain(f); auto& r : got) frames.push_back(std::move(r));
    }
    REQUIRE(frames.size() == 6);
    CHECK(isAscii(frames[0], "OKAY"));
    CHECK(isBinary(frames[1], kBx0801));
    CHECK(frames[2].type == ReplyFrame::Type::Ascii);
    CHECK(isBinary(frames[3], kBxMissing));
    CHECK(isAscii(frames[4], "ERROR0C"));
    CHECK(isBinary(frames[5], kBx0801));
    CHECK(f.counters().frames == 6);
    CHECK(f.counters().crc_errors == 0);
    CHECK(f.counters().resyncs == 0);
    CHECK(f.counters().skipped_bytes == 0);
  }
}

TEST_CASE("a binary frame waits for all of its bytes") {
  ReplyFramer f;
  for (std::size_t i = 0; i + 1 < kBx0801.size(); ++i) {
    f.feed(std::span<const std::uint8_t>(&kBx0801[i], 1));
    CHECK_FALSE(f.next());
  }
  f.feed(std::span<const std::uint8_t>(&kBx0801.back(), 1));
  auto r = f.next();
  REQUIRE(r);
  CHECK(isBinary(*r, kBx0801));
}

TEST_CASE("a bad ASCII CRC is counted and skipped") {
  ReplyFramer f;
  f.feed(bytesOf("OKAYA897\rRESETBE6F\rOKAYZZZZ\rOKAYA896\r"));
  const auto frames = drain(f);
  REQUIRE(frames.size() == 2);
  CHECK(isAscii(frames[0], "RESET"));
  CHECK(isAscii(frames[1], "OKAY"));
  CHECK(f.counters().crc_errors == 2);
  CHECK(f.counters().frames == 2);
}

TEST_CASE("a bad binary header CRC is counted, and the stream resynchronises") {
  Bytes bad = kBx0801;
  bad[4] ^= 0x01;  // header CRC
  ReplyFramer f;
  f.feed(cat({bad, kBxMissing, bytesOf("OKAYA896\r")}));
  const auto frames = drain(f);
  REQUIRE(frames.size() == 2);
  CHECK(isBinary(frames[0], kBxMissing));
  CHECK(isAscii(frames[1], "OKAY"));
  CHECK(f.counters().crc_errors == 1);
  CHECK(f.counters().resyncs >= 1);
  CHECK(f.counters().skipped_bytes >= 2);

  // a corrupted length is caught by the header CRC too, not waited for
  Bytes bad_len = kBx0801;
  bad_len[3] = 0xFF;
  ReplyFramer g;
  g.feed(cat({bad_len, kBx0801}));
  const auto more = drain(g);
  REQUIRE(more.size() == 1);
  CHECK(isBinary(more[0], kBx0801));
  CHECK(g.counters().crc_errors == 1);
}

TEST_CASE("a bad binary body CRC is counted, the frame dropped, the next frame read") {
  Bytes bad_body = kBx0801;
  bad_body[20] ^= 0x40;
  Bytes bad_crc = kBxMissing;
  bad_crc.back() ^= 0xFF;
  ReplyFramer f;
  f.feed(cat({bad_body, kBxMissing, bad_crc, kBx0801}));
  const auto frames = drain(f);
  REQUIRE(frames.size() == 2);
  CHECK(isBinary(frames[0], kBxMissing));
  CHECK(isBinary(frames[1], kBx0801));
  CHECK(f.counters().crc_errors == 2);
}

TEST_CASE("line-noise bytes before a frame are skipped") {
  ReplyFramer f;
  f.feed(Bytes{0x00, 0xFF, 0x13, 0x80, 0x7F});
  f.feed(bytesOf("OKAYA896\r"));
  auto r = f.next();
  REQUIRE(r);
  CHECK(isAscii(*r, "OKAY"));
  CHECK(f.counters().skipped_bytes == 5);
  CHECK(f.counters().resyncs == 1);
  CHECK(f.counters().crc_errors == 0);

  // noise, including a lone C4 and printable bytes, before a binary frame
  f.feed(cat({Bytes{0xFF, 'x', 'y', 0x00, 0xC4, 0x11, 0xC4}, kBx0801}));
  r = f.next();
  REQUIRE(r);
  CHECK(isBinary(*r, kBx0801));

  // printable noise glued to the front of a short reply
  f.feed(bytesOf("zz~OKAYA896\r"));
  r = f.next();
  REQUIRE(r);
  CHECK(isAscii(*r, "OKAY"));

  // a stray CR, LF or short line is noise, not a CRC error
  const std::uint64_t crc_before = f.counters().crc_errors;
  f.feed(bytesOf("\r\n\nAB\rRESETBE6F\r"));
  r = f.next();
  REQUIRE(r);
  CHECK(isAscii(*r, "RESET"));
  CHECK(f.counters().crc_errors == crc_before);
  CHECK_FALSE(f.next());
}

TEST_CASE("an ASCII ERRORxx where a binary reply was expected") {
  ReplyFramer f;
  f.feed(kBx0801);
  f.feed(bytesOf("ERROR0C4E42\r"));
  f.feed(kBx0801);
  const auto frames = drain(f);
  REQUIRE(frames.size() == 3);
  CHECK(frames[0].type == ReplyFrame::Type::Binary);
  REQUIRE(frames[1].type == ReplyFrame::Type::Ascii);
  CHECK(parseError(frames[1].text) == std::optional<std::uint8_t>(0x0C));
  CHECK(frames[2].type == ReplyFrame::Type::Binary);
}

TEST_CASE("a binary frame with CR (and LF, C4 A5) bytes inside its body is not split") {
  TrackerFrame s;
  s.tool_count = 2;
  s.tools[0].handle = 0x0D;  // CR
  s.tools[0].status = 0x02;
  s.tools[0].port_status = 0x0D0A0D0D;
  s.tools[0].frame = 0xA5C40D0D;  // C4 A5 inside the body too
  s.tools[1].handle = 0x0A;
  s.tools[1].status = 0x02;
  s.tools[1].frame = 0x0D;
  const Bytes frame = formatBx(s, 0x0801);
  ReplyFramer f;
  f.feed(cat({frame, bytesOf("OKAYA896\r")}));
  const auto frames = drain(f);
  REQUIRE(frames.size() == 2);
  CHECK(isBinary(frames[0], frame));
  CHECK(isAscii(frames[1], "OKAY"));
  CHECK(f.counters().crc_errors == 0);
  CHECK(f.counters().resyncs == 0);
  TrackerFrame back;
  std::string error;
  REQUIRE(parseBx(frames[0].body, 0x0801, &back, &error));
  CHECK(back.tools[0].port_status == 0x0D0A0D0Du);
  CHECK(back.tools[0].frame == 0xA5C40D0Du);
}

TEST_CASE("garbage without CR cannot grow the buffer forever") {
  ReplyFramer f;
  const Bytes chunk(1000, 'A');
  for (int i = 0; i < 200; ++i) {
    f.feed(chunk);
    CHECK_FALSE(f.next());
    CHECK(f.buffered() <= ReplyFramer::kMaxAsciiLine + chunk.size());
  }
  CHECK(f.counters().resyncs >= 2);
  f.feed(Bytes{0x00});
  f.feed(bytesOf("OKAYA896\r"));
  auto r = f.next();
  REQUIRE(r);
  CHECK(isAscii(*r, "OKAY"));
}

TEST_CASE("clear() drops a partial frame") {
  ReplyFramer f;
  f.feed(Bytes(kBx0801.begin(), kBx0801.begin() + 20));
  CHECK_FALSE(f.next());
  CHECK(f.buffered() == 20);
  f.clear();
  CHECK(f.buffered() == 0);
  f.feed(bytesOf("OKAYA896\r"));
  auto r = f.next();
  REQUIRE(r);
  CHECK(isAscii(*r, "OKAY"));
}

TEST_CASE("long streams: the buffer is compacted and next(ReplyFrame&) reuses the frame") {
  ReplyFramer f;
  ReplyFrame r;
  std::size_t frames = 0;
  for (int i = 0; i < 5000; ++i) {
    f.feed(kBx0801);
    if (i % 3 == 0) f.feed(bytesOf("OKAYA896\r"));
    if (i % 2 == 0) {
      while (f.next(r)) ++frames;
    }
  }
  while (f.next(r)) ++frames;
  CHECK(frames == 5000 + 1667);
  CHECK(f.buffered() == 0);
  CHECK(f.counters().crc_errors == 0);
}

TEST_CASE("random noise between good frames: every frame after a noise burst is recovered") {
  std::mt19937 rng(7);
  ReplyFramer f;
  int good = 0;
  std::size_t got = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    Bytes noise(rng() % 40);
    for (auto& b : noise) b = static_cast<std::uint8_t>(rng());
    noise.push_back(0x00);  // noise ends in a byte that cannot be part of a reply
    f.feed(noise);
    switch (trial % 3) {
      case 0:
        f.feed(kBx0801);
        break;
      case 1:
        f.feed(bytesOf(kTx0801));
        break;
      default:
        f.feed(bytesOf("ERROR0C4E42\r"));
    }
    ++good;
    got += drain(f).size();
  }
  // a noise burst may itself form a frame that passes its CRC only by a 1/65536 chance
  CHECK(got == static_cast<std::size_t>(good));
}

TEST_CASE("port status >= 0x80 and system status high bit read unsigned (framer + BX + TX)") {
  TrackerFrame s;
  s.tool_count = 2;
  s.tools[0].handle = 0x0A;
  s.tools[0].status = 0x01;
  s.tools[0].port_status = 0xB1;  // partially out of volume: ndicapi read 0xFFFFFFB1
  s.tools[0].frame = 0x80000001;
  s.tools[1].handle = 0x0B;
  s.tools[1].status = 0x02;
  s.tools[1].port_status = 0xFFFFFF91;
  s.tools[1].frame = 4294967170u;
  s.system_status = 0x8080;
  ReplyFramer f;
  f.feed(formatBx(s, 0x0801));
  f.feed(bytesOf(formatTx(s, 0x0801)));
  const auto frames = drain(f);
  REQUIRE(frames.size() == 2);
  for (const ReplyFrame& r : frames) {
    TrackerFrame back;
    std::string error;
    if (r.type == ReplyFrame::Type::Binary) {
      REQUIRE_MESSAGE(parseBx(r.body, 0x0801, &back, &error), error);
    } else {
      REQUIRE_MESSAGE(parseTx(r.text, 0x0801, &back, &error), error);
    }
    CHECK(back.tools[0].port_status == 0xB1u);
    CHECK(back.tools[0].frame == 0x80000001u);
    CHECK(back.tools[1].port_status == 0xFFFFFF91u);
    CHECK(back.tools[1].frame == 4294967170u);
    CHECK(back.device_frame == 0x80000001u);
    CHECK(back.system_status == 0x8080u);
  }
  // the raw bytes of the docs/combined-api.md §5 pitfall: a status byte of 0xB1 in a BX body
  const Bytes body = {0x01, 0x0A, 0x02, 0xB1, 0x00, 0x00, 0x00, 0xFF, 0xFF, 0xFF, 0xFF, 0x80, 0xFF};
  TrackerFrame back;
  std::string error;
  REQUIRE(parseBx(body, 0x0801, &back, &error));
  CHECK(back.tools[0].port_status == 0xB1u);
  CHECK(back.tools[0].frame == 0xFFFFFFFFu);
  CHECK(back.system_status == 0xFF80u);
}
