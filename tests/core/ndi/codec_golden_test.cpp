// Golden bytes for the live mode (BX/TX 0x1801 and 0x1805, strays with out-of-volume bits),
// written by hand from the layouts of docs/combined-api.md (§4, §5), not produced by romscope's
// codec: each field is spelled out below. The float32 encodings are exact (1.0 = 3f800000, 100 =
// 42c80000, −1800 = c4e10000, …; 12.34, −56.78, −1500, 0.15 as in the docs/combined-api.md §5
// worked example), and every CRC is CRC-16/ARC over the bytes it covers, computed outside romscope
// (a bitwise 0xA001 loop; the TX 0x1801 reply's 4B7A is docs/combined-api.md's, verified there
// against ndicapi).
//
// Out-of-volume bit order (which bit is marker 1): LSB first, as IGSTK's decoders read it
// (igstkNDICommandInterpreter.cxx: GetBXPassiveStrayOutOfVolume takes bit i & 7 of byte i >> 3,
// GetTXPassiveStrayOutOfVolume bit i & 3 of hex digit i >> 2). ndicapi stores the bits
// (BxPassiveStrayOutOfVolume, TxPassiveStrayOov) but has no getter that decodes them, so it
// offers no second reading. With nine strays, the 1st and the 9th out of volume: BX bytes 01 01,
// TX digits "101".
//
// Option 0x0004 for a passive tool (no active stray): BX status 0x02 (missing) + 3 float32 after
// the 0x0001 data, which ndicapi's ndiBXHelper (floats read for any status ≠ 0x00) and IGSTK's
// HelperForBX (floats always read) both parse; TX `MISSING`, ndicapi's form, which IGSTK's
// HelperForTX reads as status 0 and then skips to the LF.
#include <cstdint>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "core/ndi/codec.h"
#include "reply_bytes.h"

using namespace romscope;
using namespace romscope::ndi;
using romscope::ndi::test::bodyOf;
using romscope::ndi::test::hexBytes;

namespace {

// Handle 0A, valid: identity rotation, (12.34, −56.78, −1500) mm, error 0.15 mm, frame 0x65.
constexpr const char* kBxToolA =
    "0a 01 | 00 00 80 3f  00 00 00 00  00 00 00 00  00 00 00 00 | "  // Q0 Qx Qy Qz
    "a4 70 45 41  b8 1e 63 c2  00 80 bb c4 | 9a 99 19 3e | ";        // Tx Ty Tz, error
constexpr const char* kBxNoActiveStray = "02 | 00 00 00 00  00 00 00 00  00 00 00 00 | ";
// three strays, the first out of volume (docs/combined-api.md §4 example, in binary)
constexpr const char* kBxThreeStrays =
    "03 | 01 | 00 00 c8 42  00 00 48 43  00 00 e1 c4 | "  // (100, 200, −1800), out of volume
    "00 00 c8 c2  00 00 00 00  00 00 fa c4 | "            // (−100, 0, −2000)
    "00 00 61 44  00 00 00 00  00 00 61 c4 | ";           // (900, 0, −900)

const std::vector<std::uint8_t> kBx1801 =
    hexBytes(std::string("c4 a5 53 00 11 e3 | 01 | ") + kBxToolA + "31 00 00 00 | 65 00 00 00 | " +
             kBxThreeStrays + "00 00 | aa d1");
const std::vector<std::uint8_t> kBx1805 =
    hexBytes(std::string("c4 a5 60 00 05 13 | 01 | ") + kBxToolA + "31 00 00 00 | 65 00 00 00 | " +
             kBxNoActiveStray + kBxThreeStrays + "00 00 | d0 27");

// nine strays: (100, 200, −1800) out of volume, (−100k, 0, −2000) for k = 1…7, (900, 0, −900) out
constexpr const char* kBxNineStrays =
    "09 | 01 01 | 00 00 c8 42  00 00 48 43  00 00 e1 c4 | "
    "00 00 c8 c2  00 00 00 00  00 00 fa c4 | 00 00 48 c3  00 00 00 00  00 00 fa c4 | "
    "00 00 96 c3  00 00 00 00  00 00 fa c4 | 00 00 c8 c3  00 00 00 00  00 00 fa c4 | "
    "00 00 fa c3  00 00 00 00  00 00 fa c4 | 00 00 16 c4  00 00 00 00  00 00 fa c4 | "
    "00 00 2f c4  00 00 00 00  00 00 fa c4 | 00 00 61 44  00 00 00 00  00 00 61 c4 | ";
// tool A partially out of volume (port status B1) and handle 0B missing (port status 11)
const std::vector<std::uint8_t> kBxNine1801 =
    hexBytes(std::string("c4 a5 a6 00 56 b3 | 02 | ") + kBxToolA + "b1 00 00 00 | 65 00 00 00 | " +
             "0b 02 | 11 00 00 00 | 65 00 00 00 | " + kBxNineStrays + "00 00 | b0 a0");
const std::vector<std::uint8_t> kBxNine1805 =
    hexBytes(std::string("c4 a5 c0 00 7d 13 | 02 | ") + kBxToolA + "b1 00 00 00 | 65 00 00 00 | " +
             kBxNoActiveStray + "0b 02 | 11 00 00 00 | 65 00 00 00 | " + kBxNoActiveStray +
             kBxNineStrays + "00 00 | 2d 9e");

const std::string kTxToolA = "0A+10000+00000+00000+00000+001234-005678-150000+01500";
const std::string kTxThree = "031+010000+020000-180000-010000+000000-200000+090000+000000-090000";
const std::string kTx1801 =
    "01" + kTxToolA + "00000031" + "00000065" + "\n" + kTxThree + "0000" + "4B7A\r";
const std::string kTx1805 =
    "01" + kTxToolA + "00000031" + "00000065" + "MISSING\n" + kTxThree + "0000" + "1BFE\r";
const std::string kTxNine =
    "09101+010000+020000-180000-010000+000000-200000-020000+000000-200000-030000+000000-200000"
    "-040000+000000-200000-050000+000000-200000-060000+000000-200000-070000+000000-200000"
    "+090000+000000-090000";
const std::string kTxNine1801 = "02" + kTxToolA + "000000B1" + "00000065" + "\n" + "0BMISSING" +
                                "00000011" + "00000065" + "\n" + kTxNine + "0000" + "A1E4\r";
const std::string kTxNine1805 = "02" + kTxToolA + "000000B1" + "00000065" + "MISSING\n" +
                                "0BMISSING" + "00000011" + "00000065" + "MISSING\n" + kTxNine +
                                "0000" + "50EF\r";

TrackedTool toolA(std::uint32_t port_status) {
  TrackedTool t;
  t.handle = 0x0A;
  t.status = 0x01;
  t.q[0] = 1;
  t.t_mm[0] = 12.34;
  t.t_mm[1] = -56.78;
  t.t_mm[2] = -1500.0;
  t.error_mm = 0.15;
  t.port_status = port_status;
  t.frame = 0x65;
  return t;
}

TrackerFrame threeStrays() {
  TrackerFrame f;
  f.tool_count = 1;
  f.tools[0] = toolA(0x31);
  f.stray_count = 3;
  f.strays[0] = {100, 200, -1800, true};
  f.strays[1] = {-100, 0, -2000, false};
  f.strays[2] = {900, 0, -900, false};
  return f;
}

TrackerFrame nineStrays() {
  TrackerFrame f;
  f.tool_count = 2;
  f.tools[0] = toolA(0xB1);
  f.tools[1].handle = 0x0B;
  f.tools[1].status = 0x02;
  f.tools[1].port_status = 0x11;
  f.tools[1].frame = 0x65;
  f.stray_count = 9;
  f.strays[0] = {100, 200, -1800, true};
  for (int k = 1; k <= 7; ++k) f.strays[k] = {-100.0f * static_cast<float>(k), 0, -2000, false};
  f.strays[8] = {900, 0, -900, true};
  return f;
}

void checkSame(const TrackerFrame& got, const TrackerFrame& want) {
  REQUIRE(got.tool_count == want.tool_count);
  for (int i = 0; i < want.tool_count; ++i) {
    const TrackedTool& g = got.tools[static_cast<std::size_t>(i)];
    const TrackedTool& w = want.tools[static_cast<std::size_t>(i)];
    CHECK(g.handle == w.handle);
    CHECK(g.status == w.status);
    CHECK(g.port_status == w.port_status);
    CHECK(g.frame == w.frame);
    for (int k = 0; k < 3; ++k) CHECK(g.t_mm[k] == doctest::Approx(w.t_mm[k]));
  }
  REQUIRE(got.stray_count == want.stray_count);
  for (int i = 0; i < want.stray_count; ++i) {
    const StrayMarker& g = got.strays[static_cast<std::size_t>(i)];
    const StrayMarker& w = want.strays[static_cast<std::size_t>(i)];
    CHECK(g.out_of_volume == w.out_of_volume);
    CHECK(g.x_mm == doctest::Approx(w.x_mm));
    CHECK(g.z_mm == doctest::Approx(w.z_mm));
  }
}

}  // namespace

TEST_CASE("golden BX 0x1801 / 0x1805: three strays, the first out of volume") {
  CHECK(kBx1801.size() == 91);
  CHECK(kBx1805.size() == 104);  // + 13 bytes of single-stray block for the one handle
  CHECK(formatBx(threeStrays(), 0x1801) == kBx1801);
  CHECK(formatBx(threeStrays(), 0x1805) == kBx1805);
  for (const auto& [bytes, options] : {std::pair{&kBx1801, 0x1801}, std::pair{&kBx1805, 0x1805}}) {
    TrackerFrame f;
    std::string error;
    REQUIRE_MESSAGE(parseBx(bodyOf(*bytes), static_cast<std::uint16_t>(options), &f, &error),
                    error);
    checkSame(f, threeStrays());
  }
  // BX:1805 read as BX:1801 (what every client got before): the single-stray block is misread
  TrackerFrame f;
  CHECK_FALSE(parseBx(bodyOf(kBx1805), 0x1801, &f, nullptr));
}

TEST_CASE("golden BX 0x1801 / 0x1805: nine strays, the 1st and 9th out of volume (bytes 01 01)") {
  CHECK(formatBx(nineStrays(), 0x1801) == kBxNine1801);
  CHECK(formatBx(nineStrays(), 0x1805) == kBxNine1805);
  TrackerFrame f;
  std::string error;
  REQUIRE_MESSAGE(parseBx(bodyOf(kBxNine1805), 0x1805, &f, &error), error);
  checkSame(f, nineStrays());
  REQUIRE_MESSAGE(parseBx(bodyOf(kBxNine1801), 0x1801, &f, &error), error);
  checkSame(f, nineStrays());
  CHECK(f.tools[0].port_status == 0xB1);  // unsigned, "partially out of volume" kept
}

TEST_CASE("golden TX 0x1801 / 0x1805") {
  CHECK(formatTx(threeStrays(), 0x1801) == kTx1801);
  CHECK(formatTx(threeStrays(), 0x1805) == kTx1805);
  CHECK(formatTx(nineStrays(), 0x1801) == kTxNine1801);
  CHECK(formatTx(nineStrays(), 0x1805) == kTxNine1805);
  const std::pair<const std::string*, int> cases[] = {
      {&kTx1801, 0x1801}, {&kTx1805, 0x1805}, {&kTxNine1801, 0x1801}, {&kTxNine1805, 0x1805}};
  for (const auto& c : cases) {
    const std::string& reply = *c.first;
    TrackerFrame f;
    std::string error;
    REQUIRE_MESSAGE(parseTx(std::string_view(reply).substr(0, reply.size() - 5),
                            static_cast<std::uint16_t>(c.second), &f, &error),
                    error);
    checkSame(f, c.first == &kTx1801 || c.first == &kTx1805 ? threeStrays() : nineStrays());
  }
}

TEST_CASE("option 0x0004: the other forms the sources allow are skipped too") {
  // TX: ndicapi's DISABLED and a 21-character position; IGSTK's 2 hex status (+ position)
  const std::string head = "01" + kTxToolA + "00000031" + "00000065";
  for (const std::string stray :
       {"DISABLED", "+000100-000200-150000", "02", "01+000100-000200-150000"}) {
    TrackerFrame f;
    std::string error;
    REQUIRE_MESSAGE(parseTx(head + stray + "\n0000", 0x0805, &f, &error), error);
    CHECK(f.tools[0].frame == 0x65);
  }
  // BX status 0x00: ndicapi leaves the position out, IGSTK reads it; both bodies parse
  std::vector<std::uint8_t> body = hexBytes("01 0a 02 31 00 00 00 65 00 00 00 00 00 00");
  TrackerFrame f;
  std::string error;
  REQUIRE_MESSAGE(parseBx(body, 0x0805, &f, &error), error);
  body.insert(body.end() - 2, 12, 0);
  REQUIRE_MESSAGE(parseBx(body, 0x0805, &f, &error), error);
  CHECK(f.tools[0].frame == 0x65);
}
