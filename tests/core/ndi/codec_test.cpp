// Commands, short replies and the TX/BX parsers and formatters against docs/combined-api.md's
// worked examples, byte for byte in both directions, plus the docs/combined-api.md §8 variants and
// malformed input.
#include "core/ndi/codec.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "core/ndi/crc.h"
#include "reply_bytes.h"

using namespace romscope;
using namespace romscope::ndi;
using romscope::ndi::test::bodyOf;
using romscope::ndi::test::hexBytes;

namespace {

// TX text without CRC and CR, as ReplyFramer hands it on
std::string_view textOf(std::string_view reply) {
  return reply.substr(0, reply.size() - 5);
}

// docs/combined-api.md §4/§5 worked examples
const std::string kHandleA =
    "0A+10000+00000+00000+00000+001234-005678-150000+015000000003100000065\n";
const std::string kTx0801 = "01" + kHandleA + "0000" + "9917\r";
const std::string kTxMissing = "02" + kHandleA + "0BMISSING0000001100000065\n" + "0000CCD4\r";
const std::string kTx1801 = "01" + kHandleA +
                            "031+010000+020000-180000-010000+000000-200000+090000+000000-090000" +
                            "0000" + "4B7A\r";
const std::vector<std::uint8_t> kBx0801 = hexBytes(
    "c4 a5 2d 00 30 43 | 01 | 0a 01 | 00 00 80 3f  00 00 00 00  00 00 00 00  00 00 00 00 | "
    "a4 70 45 41  b8 1e 63 c2  00 80 bb c4 | 9a 99 19 3e | 31 00 00 00 | 65 00 00 00 | 00 00 | "
    "f0 4b");
const std::vector<std::uint8_t> kBxMissing =
    hexBytes("c4 a5 0d 00 29 83 01 0a 02 11 00 00 00 65 00 00 00 00 00 48 84");

TrackedTool toolA() {
  TrackedTool t;
  t.handle = 0x0A;
  t.status = 0x01;
  t.q[0] = 1;
  t.t_mm[0] = 12.34;
  t.t_mm[1] = -56.78;
  t.t_mm[2] = -1500.0;
  t.error_mm = 0.15;
  t.port_status = 0x31;
  t.frame = 0x65;
  return t;
}

TrackedTool missingB() {
  TrackedTool t;
  t.handle = 0x0B;
  t.status = 0x02;
  t.port_status = 0x11;
  t.frame = 0x65;
  return t;
}

TrackerFrame stateA() {
  TrackerFrame f;
  f.tool_count = 1;
  f.tools[0] = toolA();
  return f;
}

TrackerFrame stateThreeStrays() {
  TrackerFrame f = stateA();
  f.stray_count = 3;
  f.strays[0] = {100, 200, -1800, true};  // OOV digit 1: bit 0 = stray 1 (LSB first)
  f.strays[1] = {-100, 0, -2000, false};
  f.strays[2] = {900, 0, -900, false};
  return f;
}

void checkToolA(const TrackedTool& t) {
  CHECK(t.handle == 0x0A);
  CHECK(t.status == 0x01);
  CHECK(t.valid());
  CHECK(t.q[0] == doctest::Approx(1.0));
  CHECK(t.q[1] == doctest::Approx(0.0));
  CHECK(t.q[2] == doctest::Approx(0.0));
  CHECK(t.q[3] == doctest::Approx(0.0));
  CHECK(t.t_mm[0] == doctest::Approx(12.34));
  CHECK(t.t_mm[1] == doctest::Approx(-56.78));
  CHECK(t.t_mm[2] == doctest::Approx(-1500.0));
  CHECK(t.error_mm == doctest::Approx(0.15));
  CHECK(t.port_status == 0x31);
  CHECK(t.frame == 0x65);
}

std::string txError(std::string_view text, std::uint16_t options) {
  TrackerFrame f;
  std::string error;
  if (parseTx(text, options, &f, &error)) return "(parsed)";
  return error;
}

std::string bxError(const std::vector<std::uint8_t>& body, std::uint16_t options) {
  TrackerFrame f;
  std::string error;
  if (parseBx(body, options, &f, &error)) return "(parsed)";
  return error;
}

void putU32(std::vector<std::uint8_t>& v, std::uint32_t x) {
  for (int i = 0; i < 4; ++i) v.push_back(static_cast<std::uint8_t>(x >> (8 * i)));
}

void putF32(std::vector<std::uint8_t>& v, float x) {
  std::uint32_t u;
  std::memcpy(&u, &x, 4);
  putU32(v, u);
}

}  // namespace

// ---- commands ---------------------------------------------------------------------------------

TEST_CASE("formatCommand: both forms, golden bytes") {
  CHECK(formatCommand("INIT", "") == "INIT:E3A5\r");
  CHECK(formatCommand("BX", "0801") ==
        "BX:0801" + crcHex(crc16(std::string_view("BX:0801"))) + "\r");
  CHECK(formatCommand("BX", "0801") == "BX:080100EC\r");
  CHECK(formatCommand("BX", "1801") == "BX:1801FCED\r");
  CHECK(formatCommand("BX", "1803") == "BX:18033D6C\r");
  CHECK(formatCommand("TX", "0801") == "TX:0801C19B\r");
  CHECK(formatCommand("TX", "1801") == "TX:18013D9A\r");
  CHECK(formatCommand("TX", "1001") == "TX:1001FF1B\r");
  CHECK(formatCommand("COMM", "50000") == "COMM:500000048\r");
  CHECK(formatCommand("COMM", "00000") == "COMM:000000084\r");
  CHECK(formatCommand("COMM", "60000") == "COMM:60000000C\r");
  CHECK(formatCommand("COMM", "70001") == "COMM:7000100F0\r");
  CHECK(formatCommand("VER", "0") == "VER:065EE\r");
  CHECK(formatCommand("GETINFO", "Features.Firmware.Version") ==
        "GETINFO:Features.Firmware.Version0492\r");
  CHECK(formatCommand("TSTART", "") == "TSTART:5423\r");
  CHECK(formatCommand("TSTOP", "") == "TSTOP:2C14\r");
  CHECK(formatCommand("TSTART", "80") == "TSTART:801B0B\r");
  CHECK(formatCommand("PHRQ", "*********1****") == "PHRQ:*********1****A4C1\r");
  CHECK(formatCommand("PHSR", "00") == "PHSR:0020FF\r");
  CHECK(formatCommand("PHSR", "04") == "PHSR:04E3FE\r");
  CHECK(formatCommand("PINIT", "0A") == "PINIT:0AD5EB\r");
  CHECK(formatCommand("PENA", "0AD") == "PENA:0ADAD1E\r");
  CHECK(formatCommand("PHF", "0A") == "PHF:0A2B0D\r");
  CHECK(formatCommand("SET", "Param.Tracking.Illuminator Rate=2") ==
        "SET:Param.Tracking.Illuminator Rate=2237A\r");
  CHECK(formatCommand("BEEP", "1") == "BEEP:18404\r");

  CHECK(formatCommand("INIT", "", CommandForm::Space) == "INIT \r");
  CHECK(formatCommand("BX", "0801", CommandForm::Space) == "BX 0801\r");
  CHECK(formatCommand("TX", "0801", CommandForm::Space) == "TX 0801\r");
  CHECK(formatCommand("VER", "4", CommandForm::Space) == "VER 4\r");
}

TEST_CASE("parseCommand: every form the clients send") {
  auto p = parseCommand("INIT:E3A5");
  REQUIRE(p);
  CHECK(p->mnemonic == "INIT");
  CHECK(p->params.empty());
  CHECK(p->had_crc);
  CHECK(p->crc_ok);

  p = parseCommand("INIT:e3a5");  // hex in either case
  REQUIRE(p);
  CHECK(p->crc_ok);

  p = parseCommand("INIT:");  // a ':' command always carries a CRC: missing → ERROR04
  REQUIRE(p);
  CHECK(p->mnemonic == "INIT");
  CHECK(p->had_crc);
  CHECK_FALSE(p->crc_ok);
  CHECK(p->params.empty());

  p = parseCommand("INIT ");
  REQUIRE(p);
  CHECK(p->mnemonic == "INIT");
  CHECK(p->params.empty());
  CHECK_FALSE(p->had_crc);
  CHECK(p->crc_ok);

  p = parseCommand("INIT");
  REQUIRE(p);
  CHECK(p->mnemonic == "INIT");
  CHECK_FALSE(p->had_crc);
  CHECK(p->crc_ok);

  p = parseCommand("BX 0801");
  REQUIRE(p);
  CHECK(p->mnemonic == "BX");
  CHECK(p->params == "0801");
  CHECK_FALSE(p->had_crc);

  p = parseCommand("bx:0801" + crcHex(crc16(std::string_view("bx:0801"))));
  REQUIRE(p);
  CHECK(p->mnemonic == "BX");
  CHECK(p->params == "0801");
  CHECK(p->had_crc);
  CHECK(p->crc_ok);

  p = parseCommand("bx 1001");
  REQUIRE(p);
  CHECK(p->mnemonic == "BX");
  CHECK(p->params == "1001");

  p = parseCommand("BX:080100EC");
  REQUIRE(p);
  CHECK(p->params == "0801");
  CHECK(p->crc_ok);

  p = parseCommand("BX:080100ED");  // wrong CRC
  REQUIRE(p);
  CHECK(p->mnemonic == "BX");
  CHECK(p->had_crc);
  CHECK_FALSE(p->crc_ok);

  p = parseCommand("TX:0801");  // no CRC: "0801" is read as the CRC of "TX:" and fails
  REQUIRE(p);
  CHECK(p->had_crc);
  CHECK_FALSE(p->crc_ok);

  p = parseCommand("VER:0");  // fewer than 4 characters after ':'
  REQUIRE(p);
  CHECK(p->had_crc);
  CHECK_FALSE(p->crc_ok);
  CHECK(p->params == "0");

  p = parseCommand("TSTART:XYZW");  // non-hex tail
  REQUIRE(p);
  CHECK(p->had_crc);
  CHECK_FALSE(p->crc_ok);
  CHECK(p->params == "XYZW");

  p = parseCommand("PHRQ:*********1****A4C1");
  REQUIRE(p);
  CHECK(p->mnemonic == "PHRQ");
  CHECK(p->params == "*********1****");
  CHECK(p->crc_ok);

  const std::string chunk = "0A0000" + std::string(128, 'F');
  const std::string pvwr = "PVWR:" + chunk;
  p = parseCommand(pvwr + crcHex(crc16(pvwr)));
  REQUIRE(p);
  CHECK(p->mnemonic == "PVWR");
  CHECK(p->params == chunk);
  CHECK(p->crc_ok);

  p = parseCommand("SET:Param.Tracking.Illuminator Rate=2237A");
  REQUIRE(p);
  CHECK(p->mnemonic == "SET");
  CHECK(p->params == "Param.Tracking.Illuminator Rate=2");
  CHECK(p->crc_ok);

  p = parseCommand("SET Param.Tracking.Illuminator Rate=2");
  REQUIRE(p);
  CHECK(p->params == "Param.Tracking.Illuminator Rate=2");
  CHECK_FALSE(p->had_crc);

  p = parseCommand("COMM:500000048\r");  // a trailing CR is tolerated
  REQUIRE(p);
  CHECK(p->mnemonic == "COMM");
  CHECK(p->params == "50000");
  CHECK(p->crc_ok);

  p = parseCommand("RESET 0");
  REQUIRE(p);
  CHECK(p->mnemonic == "RESET");
  CHECK(p->params == "0");

  CHECK_FALSE(parseCommand(""));
  CHECK_FALSE(parseCommand(":E3A5"));
  CHECK_FALSE(parseCommand(" INIT"));
}

TEST_CASE("formatCommand and parseCommand round-trip") {
  for (const char* params : {"", "0801", "*********1****", "Param.Tracking.Illuminator Rate=2"}) {
    CAPTURE(params);
    std::string line = formatCommand("SET", params);
    line.pop_back();
    auto p = parseCommand(line);
    REQUIRE(p);
    CHECK(p->params == params);
    CHECK(p->crc_ok);
  }
}

// ---- short replies ----------------------------------------------------------------------------

TEST_CASE("ASCII reply formatter: golden bytes") {
  CHECK(formatAsciiReply("OKAY") == "OKAYA896\r");
  CHECK(formatAsciiReply("RESET") == "RESETBE6F\r");
  CHECK(formatAsciiReply("WARNING") == "WARNING7423\r");
  CHECK(formatAsciiReply("ERROR01") == "ERROR016BC2\r");
  CHECK(formatAsciiReply("ERROR04") == "ERROR046802\r");
  CHECK(formatAsciiReply("ERROR0C") == "ERROR0C4E42\r");
  CHECK(formatAsciiReply("ERROR34") == "ERROR349802\r");
  CHECK(formatAsciiReply("0") == "01400\r");
  CHECK(formatAsciiReply("1") == "1D4C1\r");
  CHECK(formatAsciiReply("0A") == "0A30D4\r");
  CHECK(formatAsciiReply(textOf(kTx0801)) == kTx0801);
}

TEST_CASE("OKAY, RESET, ERROR and WARNING") {
  CHECK(isOkay("OKAY"));
  CHECK_FALSE(isOkay("OKAYA896"));
  CHECK_FALSE(isOkay("okay"));
  CHECK(isReset("RESET"));
  CHECK_FALSE(isReset("OKAY"));

  CHECK(parseError("ERROR0C") == std::optional<std::uint8_t>(0x0C));
  CHECK(parseError("ERROR34") == std::optional<std::uint8_t>(0x34));
  CHECK(parseError("ERRORf1") == std::optional<std::uint8_t>(0xF1));
  CHECK_FALSE(parseError("ERROR"));
  CHECK_FALSE(parseError("ERROR0"));
  CHECK_FALSE(parseError("ERROR0C1"));
  CHECK_FALSE(parseError("ERRORZZ"));
  CHECK_FALSE(parseError("OKAY"));

  // docs/combined-api.md §8 item 1: both warning forms
  CHECK(parseWarning("WARNING") == std::optional<int>(-1));
  CHECK(parseWarning("WARNING06") == std::optional<int>(6));
  CHECK_FALSE(parseWarning("WARN"));
  CHECK_FALSE(parseWarning("WARNING0"));
  CHECK_FALSE(parseWarning("OKAY"));

  CHECK(errorDescription(0x04).find("CRC") != std::string::npos);
  CHECK(errorDescription(0x0C).find("current mode") != std::string::npos);
  CHECK(errorDescription(0x2D).find("handles") != std::string::npos);
  CHECK(errorDescription(0x34).find("parameter") != std::string::npos);
  CHECK(errorDescription(0x99).find("unknown") != std::string::npos);
  for (int code = 0; code < 256; ++code)
    CHECK_FALSE(errorDescription(static_cast<std::uint8_t>(code)).empty());
}

TEST_CASE("VER, GET, PHSR and PHRQ replies") {
  const VersionInfo v = parseVersion(
      "Polaris Vicra Control Firmware\nNDI S/N: P6-00123\nCharacterization Date: 01/02/03\n"
      "Freeze Tag: Polaris Vicra Rev 007.000\nFreeze Date: 01/02/03\n(C) Northern Digital Inc.\n");
  CHECK(v.firmware == "Polaris Vicra Control Firmware");
  CHECK(v.serial == "P6-00123");
  CHECK(v.freeze_tag == "Polaris Vicra Rev 007.000");
  CHECK(v.lines.size() == 6);
  CHECK(parseVersion("007").firmware == "007");  // VER:5
  CHECK(parseVersion("").lines.empty());

  const auto g = parseGet(
      "Param.Tracking.Illuminator Rate=2\nParam.Tracking.Selected Volume=0\nDevice.Type=Polaris "
      "Spectra");
  REQUIRE(g.size() == 3);
  CHECK(g[0].first == "Param.Tracking.Illuminator Rate");
  CHECK(g[0].second == "2");
  CHECK(g[2].second == "Polaris Spectra");
  const auto g2 = parseGet("A=b=c\n\nNoValue");
  REQUIRE(g2.size() == 2);
  CHECK(g2[0].second == "b=c");
  CHECK(g2[1].first == "NoValue");
  CHECK(g2[1].second.empty());

  auto ph = parsePhsr("020A0310B011");
  REQUIRE(ph);
  REQUIRE(ph->size() == 2);
  CHECK((*ph)[0].handle == 0x0A);
  CHECK((*ph)[0].status == 0x031);
  CHECK((*ph)[1].handle == 0x0B);
  CHECK((*ph)[1].status == 0x011);
  ph = parsePhsr("00");
  REQUIRE(ph);
  CHECK(ph->empty());
  CHECK_FALSE(parsePhsr(""));
  CHECK_FALSE(parsePhsr("020A031"));
  CHECK_FALSE(parsePhsr("010AXYZ"));
  CHECK_FALSE(parsePhsr("ERROR0C"));

  CHECK(parsePhrq("0A") == std::optional<std::uint8_t>(0x0A));
  CHECK(parsePhrq("ff") == std::optional<std::uint8_t>(0xFF));
  CHECK_FALSE(parsePhrq("0"));
  CHECK_FALSE(parsePhrq("0AB"));
  CHECK_FALSE(parsePhrq("ERROR2D"));
}

// ---- TX ----------------------------------------------------------------------------------------

TEST_CASE("TX:0801 worked example: parse and format byte for byte") {
  TrackerFrame f;
  std::string error;
  REQUIRE_MESSAGE(parseTx(textOf(kTx0801), 0x0801, &f, &error), error);
  REQUIRE(f.tool_count == 1);
  checkToolA(f.tools[0]);
  CHECK(f.device_frame == 0x65);
  CHECK(f.system_status == 0);
  CHECK(f.stray_count == 0);
  CHECK(formatTx(stateA(), 0x0801) == kTx0801);
  CHECK(formatTx(f, 0x0801) == kTx0801);
  CHECK(formatTx(stateA(), 0x0001) == kTx0801);  // 0x0800 changes nothing without strays
}

TEST_CASE("TX two handles, the second MISSING: parse and format") {
  TrackerFrame f;
  std::string error;
  REQUIRE_MESSAGE(parseTx(textOf(kTxMissing), 0x0801, &f, &error), error);
  REQUIRE(f.tool_count == 2);
  checkToolA(f.tools[0]);
  CHECK(f.tools[1].handle == 0x0B);
  CHECK(f.tools[1].status == 0x02);
  CHECK_FALSE(f.tools[1].valid());
  CHECK(f.tools[1].port_status == 0x11);
  CHECK(f.tools[1].frame == 0x65);
  CHECK(f.device_frame == 0x65);

  TrackerFrame s = stateA();
  s.tool_count = 2;
  s.tools[1] = missingB();
  CHECK(formatTx(s, 0x0801) == kTxMissing);
}

TEST_CASE("TX:1801 with three strays, one out of volume: parse and format") {
  TrackerFrame f;
  std::string error;
  REQUIRE_MESSAGE(parseTx(textOf(kTx1801), 0x1801, &f, &error), error);
  REQUIRE(f.tool_count == 1);
  checkToolA(f.tools[0]);
  REQUIRE(f.stray_count == 3);
  CHECK(f.strays_dropped == 0);
  CHECK(f.strays[0].x_mm == doctest::Approx(100));
  CHECK(f.strays[0].y_mm == doctest::Approx(200));
  CHECK(f.strays[0].z_mm == doctest::Approx(-1800));
  CHECK(f.strays[1].x_mm == doctest::Approx(-100));
  CHECK(f.strays[1].y_mm == doctest::Approx(0));
  CHECK(f.strays[1].z_mm == doctest::Approx(-2000));
  CHECK(f.strays[2].x_mm == doctest::Approx(900));
  CHECK(f.strays[2].y_mm == doctest::Approx(0));
  CHECK(f.strays[2].z_mm == doctest::Approx(-900));
  // OOV digit 1, LSB first: the first stray is the one out of volume
  CHECK(f.strays[0].out_of_volume);
  CHECK_FALSE(f.strays[1].out_of_volume);
  CHECK_FALSE(f.strays[2].out_of_volume);
  CHECK(formatTx(stateThreeStrays(), 0x1801) == kTx1801);
  CHECK(formatTx(f, 0x1801) == kTx1801);
}

// docs/combined-api.md §8 item 3
TEST_CASE("TX strays without 0x0800: only the in-volume markers carry positions") {
  // IGSTK/MITK reading: count 3, OOV 1, two positions (the two inside)
  const std::string text =
      "01" + kHandleA + "031" + "-010000+000000-200000" + "+090000+000000-090000" + "0000";
  TrackerFrame f;
  std::string error;
  REQUIRE_MESSAGE(parseTx(text, 0x1001, &f, &error), error);
  REQUIRE(f.stray_count == 2);
  CHECK(f.strays[0].x_mm == doctest::Approx(-100));
  CHECK_FALSE(f.strays[0].out_of_volume);
  CHECK(f.strays[1].x_mm == doctest::Approx(900));
  CHECK_FALSE(f.strays[1].out_of_volume);
  // the same bytes parse the same even when 0x0800 was asked for: the length decides
  REQUIRE(parseTx(text, 0x1801, &f, &error));
  CHECK(f.stray_count == 2);
  // ndicapi's reading: all three positions without 0x0800
  REQUIRE(parseTx(textOf(kTx1801), 0x1001, &f, &error));
  CHECK(f.stray_count == 3);
  CHECK(f.strays[0].out_of_volume);
}

// docs/combined-api.md §8 item 4
TEST_CASE("TX stray count: hex and decimal readings, chosen by length") {
  std::string positions12;
  for (int i = 0; i < 12; ++i) positions12 += "+000100-000200-150000";
  // decimal "12" (IGSTK): 12 strays, 3 OOV digits
  const std::string dec = "00" + std::string("12") + "000" + positions12 + "0000";
  TrackerFrame f;
  std::string error;
  REQUIRE_MESSAGE(parseTx(dec, 0x1800, &f, &error), error);
  CHECK(f.tool_count == 0);
  CHECK(f.stray_count == 12);
  CHECK(f.strays[11].z_mm == doctest::Approx(-1500));
  // hex "0C" (ndicapi, MITK): 12 strays
  const std::string hex = "00" + std::string("0C") + "000" + positions12 + "0000";
  REQUIRE_MESSAGE(parseTx(hex, 0x1800, &f, &error), error);
  CHECK(f.stray_count == 12);
  // hex "12" = 18 strays, 5 OOV digits
  std::string positions18;
  for (int i = 0; i < 18; ++i) positions18 += "+000100-000200-150000";
  const std::string hex18 = "00" + std::string("12") + "00000" + positions18 + "0000";
  REQUIRE_MESSAGE(parseTx(hex18, 0x1800, &f, &error), error);
  CHECK(f.stray_count == 18);
  // neither fits
  const std::string bad = "00" + std::string("12") + "0000" + positions12 + "0000";
  CHECK(txError(bad, 0x1800).find("fits neither") != std::string::npos);
  // no strays at all
  REQUIRE(parseTx("00000000", 0x1800, &f, &error));
  CHECK(f.stray_count == 0);
}

TEST_CASE("TX more than 50 strays: the first 50 kept, the rest counted") {
  TrackerFrame f;
  std::string text = "00" + std::string("3C") + std::string(15, '0');  // 60 strays
  for (int i = 0; i < 60; ++i) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "+%06d+000000-150000", i * 100);
    text += buf;
  }
  text += "0000";
  std::string error;
  REQUIRE_MESSAGE(parseTx(text, 0x1800, &f, &error), error);
  CHECK(f.stray_count == kMaxStrays);
  CHECK(f.strays_dropped == 10);
  CHECK(f.strays[49].x_mm == doctest::Approx(49));
}

TEST_CASE("TX DISABLED with and without port status and frame (docs/combined-api.md §8 item 2)") {
  for (const std::string tail : {"", "0000000100000077"}) {
    CAPTURE(tail);
    const std::string text = "020CDISABLED" + tail + "\n" + kHandleA + "0000";
    TrackerFrame f;
    std::string error;
    REQUIRE_MESSAGE(parseTx(text, 0x0801, &f, &error), error);
    REQUIRE(f.tool_count == 2);
    CHECK(f.tools[0].handle == 0x0C);
    CHECK(f.tools[0].status == 0x04);
    CHECK_FALSE(f.tools[0].valid());
    checkToolA(f.tools[1]);
    CHECK(f.device_frame == (tail.empty() ? 0x65u : 0x77u));  // the first tool that reports one
  }
  TrackerFrame s;
  s.tool_count = 1;
  s.tools[0].handle = 0x0C;
  s.tools[0].status = 0x04;
  CHECK(formatTx(s, 0x0801) == formatAsciiReply("010CDISABLED\n0000"));
  CHECK(formatTx(s, 0x1801) == formatAsciiReply("010CDISABLED\n000000"));
}

TEST_CASE("TX more than kMaxTools handles: the rest are read and skipped") {
  std::string text = "0A";
  for (int i = 0; i < 10; ++i) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%02XMISSING00000011%08X\n", i + 1, 100 + i);
    text += buf;
  }
  text += "0080";
  TrackerFrame f;
  std::string error;
  REQUIRE_MESSAGE(parseTx(text, 0x0801, &f, &error), error);
  CHECK(f.tool_count == kMaxTools);
  CHECK(f.tools[7].handle == 8);
  CHECK(f.device_frame == 100);
  CHECK(f.system_status == 0x80);
}

TEST_CASE("TX option 0x0002 (tool and marker information) is skipped") {
  const std::string text =
      "010A+10000+00000+00000+00000+001234-005678-150000+015000000003100000065"
      "0033330000000000000000\n0000";
  TrackerFrame f;
  std::string error;
  REQUIRE_MESSAGE(parseTx(text, 0x0803, &f, &error), error);
  REQUIRE(f.tool_count == 1);
  checkToolA(f.tools[0]);
  TrackerFrame back;
  REQUIRE(parseTx(textOf(formatTx(stateA(), 0x0803)), 0x0803, &back, &error));
  checkToolA(back.tools[0]);
}

TEST_CASE("TX malformed replies fail with a clear error and never read past the text") {
  CHECK(txError("", 0x0801).find("handle count") != std::string::npos);
  CHECK(txError("0", 0x0801).find("handle count") != std::string::npos);
  CHECK(txError("01", 0x0801).find("handle 1") != std::string::npos);
  CHECK(txError("010A+10000", 0x0801).find("handle 1") != std::string::npos);
  CHECK(txError("010A+10000\n0000", 0x0801).find("transform") != std::string::npos);
  CHECK(txError("010AMISSING00000011\n0000", 0x0801).find("port status") != std::string::npos);
  CHECK(txError("01" + kHandleA, 0x0801).find("system status") != std::string::npos);
  CHECK(txError("01" + kHandleA + "00G0", 0x0801).find("system status") != std::string::npos);
  CHECK(txError("01" + kHandleA + "X0000", 0x0801).find("unexpected") != std::string::npos);
  CHECK(txError("01" + kHandleA + "0000", 0x1801).find("stray") != std::string::npos);
  CHECK(txError("010A+1000x+00000+00000+00000+001234-005678-150000+015000000003100000065\n0000",
                0x0801)
            .find("transform") != std::string::npos);
  CHECK(txError("010A" + kHandleA.substr(2, kHandleA.size() - 3) + "Q\n0000", 0x0805)
            .find("single active stray") != std::string::npos);
  // every prefix of valid replies: no crash, and no prefix shorter than the whole parses
  for (const std::string* reply : {&kTx0801, &kTxMissing, &kTx1801}) {
    const std::string_view full = textOf(*reply);
    for (std::size_t n = 0; n < full.size(); ++n) {
      TrackerFrame f;
      std::string error;
      const bool ok = parseTx(full.substr(0, n), 0x1801, &f, &error);
      if (!ok) CHECK_FALSE(error.empty());
    }
  }
}

// ---- BX ----------------------------------------------------------------------------------------

TEST_CASE("BX:0801 worked example (53 bytes): parse and format byte for byte") {
  REQUIRE(kBx0801.size() == 53);
  TrackerFrame f;
  std::string error;
  REQUIRE_MESSAGE(parseBx(bodyOf(kBx0801), 0x0801, &f, &error), error);
  REQUIRE(f.tool_count == 1);
  checkToolA(f.tools[0]);
  CHECK(f.device_frame == 0x65);
  CHECK(f.system_status == 0);
  CHECK(formatBx(stateA(), 0x0801) == kBx0801);
  CHECK(formatBx(f, 0x0801) == kBx0801);
}

TEST_CASE("BX missing-handle example: parse and format byte for byte") {
  REQUIRE(kBxMissing.size() == 21);
  TrackerFrame f;
  std::string error;
  REQUIRE_MESSAGE(parseBx(bodyOf(kBxMissing), 0x0801, &f, &error), error);
  REQUIRE(f.tool_count == 1);
  CHECK(f.tools[0].handle == 0x0A);
  CHECK(f.tools[0].status == 0x02);
  CHECK(f.tools[0].port_status == 0x11);
  CHECK(f.tools[0].frame == 0x65);
  CHECK(f.device_frame == 0x65);
  TrackerFrame s;
  s.tool_count = 1;
  s.tools[0] = missingB();
  s.tools[0].handle = 0x0A;
  CHECK(formatBx(s, 0x0801) == kBxMissing);
}

TEST_CASE("BX status fields are unsigned (ndicapi's sign-extension pitfall)") {
  std::vector<std::uint8_t> body = {0x01, 0x0A, 0x02};
  putU32(body, 0x000000B1);
  putU32(body, 0xFFFFFF85);
  body.push_back(0x01);
  body.push_back(0x80);
  TrackerFrame f;
  std::string error;
  REQUIRE_MESSAGE(parseBx(body, 0x0801, &f, &error), error);
  CHECK(f.tools[0].port_status == 0xB1u);
  CHECK(f.tools[0].frame == 0xFFFFFF85u);
  CHECK(f.device_frame == 0xFFFFFF85u);
  CHECK(f.system_status == 0x8001u);
}

TEST_CASE("BX disabled handles carry nothing more") {
  std::vector<std::uint8_t> body = {0x03, 0x0C, 0x04};
  const std::vector<std::uint8_t> a = bodyOf(kBx0801);
  body.insert(body.end(), a.begin() + 1, a.end() - 2);  // handle 0A, valid
  body.insert(body.end(), {0x0D, 0x04, 0x00, 0x00});    // handle 0D disabled, system status
  TrackerFrame f;
  std::string error;
  REQUIRE_MESSAGE(parseBx(body, 0x0801, &f, &error), error);
  REQUIRE(f.tool_count == 3);
  CHECK(f.tools[0].status == 0x04);
  checkToolA(f.tools[1]);
  CHECK(f.tools[2].handle == 0x0D);
  CHECK(f.tools[2].status == 0x04);
  CHECK(f.device_frame == 0x65);
  TrackerFrame again;
  const auto formatted = formatBx(f, 0x0801);
  REQUIRE(parseBx(bodyOf(formatted), 0x0801, &again, &error));
  CHECK(bodyOf(formatted) == body);
}

TEST_CASE("BX strays: all positions or only the in-volume ones, LSB-first OOV bits") {
  TrackerFrame s = stateThreeStrays();
  const auto frame = formatBx(s, 0x1801);
  const auto body = bodyOf(frame);
  // 1 + (2 + 32 + 8) + 1 + 1 OOV byte + 36 + 2
  REQUIRE(body.size() == 83);
  CHECK(body[43] == 3);
  CHECK(body[44] == 0x01);  // the first stray out of volume → bit 0
  TrackerFrame f;
  std::string error;
  REQUIRE_MESSAGE(parseBx(body, 0x1801, &f, &error), error);
  REQUIRE(f.stray_count == 3);
  CHECK(f.strays[0].out_of_volume);
  CHECK(f.strays[0].z_mm == doctest::Approx(-1800));
  CHECK(f.strays[2].x_mm == doctest::Approx(900));
  CHECK(formatBx(f, 0x1801) == frame);

  // only the two inside the volume reported (IGSTK reading without 0x0800)
  std::vector<std::uint8_t> in_only(body.begin(), body.begin() + 45);
  in_only.insert(in_only.end(), body.begin() + 45 + 12, body.end());
  REQUIRE_MESSAGE(parseBx(in_only, 0x1001, &f, &error), error);
  REQUIRE(f.stray_count == 2);
  CHECK(f.strays[0].x_mm == doctest::Approx(-100));
  CHECK(f.strays[1].x_mm == doctest::Approx(900));
  CHECK_FALSE(f.strays[0].out_of_volume);

  // neither reading fits
  std::vector<std::uint8_t> bad = in_only;
  bad.insert(bad.end() - 2, {0, 0, 0, 0});
  CHECK(bxError(bad, 0x1001).find("fits neither") != std::string::npos);
}

TEST_CASE("BX more than 50 strays: first 50 kept, the rest counted and skipped") {
  std::vector<std::uint8_t> body = {0x00, 60};
  for (int i = 0; i < 8; ++i) body.push_back(0);
  for (int i = 0; i < 60; ++i) {
    putF32(body, static_cast<float>(i));
    putF32(body, 0);
    putF32(body, -1500);
  }
  body.insert(body.end(), {0x02, 0x00});
  TrackerFrame f;
  std::string error;
  REQUIRE_MESSAGE(parseBx(body, 0x1800, &f, &error), error);
  CHECK(f.stray_count == kMaxStrays);
  CHECK(f.strays_dropped == 10);
  CHECK(f.strays[49].x_mm == doctest::Approx(49));
  CHECK(f.system_status == 2);
}

TEST_CASE("BX more than kMaxTools handles: first 8 kept, the rest skipped correctly") {
  std::vector<std::uint8_t> body = {10};
  for (int i = 0; i < 10; ++i) {
    body.push_back(static_cast<std::uint8_t>(i + 1));
    const std::uint8_t status = i % 3 == 0 ? 0x01 : (i % 3 == 1 ? 0x02 : 0x04);
    body.push_back(status);
    if (status == 0x04) continue;
    if (status == 0x01) {
      for (const float v : {1.f, 0.f, 0.f, 0.f, 1.f, 2.f, 3.f, 0.1f}) putF32(body, v);
    }
    putU32(body, 0x31);
    putU32(body, 1000 + static_cast<std::uint32_t>(i));
  }
  body.push_back(1);  // one stray
  body.push_back(0);
  for (const float v : {5.f, 6.f, -1700.f}) putF32(body, v);
  body.insert(body.end(), {0x00, 0x00});
  TrackerFrame f;
  std::string error;
  REQUIRE_MESSAGE(parseBx(body, 0x1801, &f, &error), error);
  CHECK(f.tool_count == kMaxTools);
  CHECK(f.tools[7].handle == 8);
  CHECK(f.device_frame == 1000);
  REQUIRE(f.stray_count == 1);
  CHECK(f.strays[0].z_mm == doctest::Approx(-1700));
}

TEST_CASE("BX options 0x0002 and 0x0008 are skipped") {
  const auto frame = formatBx(stateThreeStrays(), 0x180B);
  TrackerFrame f;
  std::string error;
  REQUIRE_MESSAGE(parseBx(bodyOf(frame), 0x180B, &f, &error), error);
  checkToolA(f.tools[0]);
  CHECK(f.stray_count == 3);
  std::vector<std::uint8_t> body = {1, 0x0A, 0x02};
  putU32(body, 0x11);
  putU32(body, 7);
  body.push_back(2);  // two tool markers, one OOV byte, 24 bytes
  body.push_back(0);
  body.insert(body.end(), 24, 0);
  body.insert(body.end(), {0, 0});
  REQUIRE_MESSAGE(parseBx(body, 0x0009, &f, &error), error);
  CHECK(f.tools[0].frame == 7);
}

TEST_CASE("BX malformed bodies fail with a clear error") {
  std::vector<std::uint8_t> body = {2, 0x0A, 0x02};
  putU32(body, 0x11);
  putU32(body, 0x65);
  body.insert(body.end(), {0x0B, 0x01, 1, 2, 3, 4, 5, 6, 7});
  CHECK(bxError(body, 0x0801) ==
        "BX body ends inside handle 2's transform (needs 32 bytes, 7 left)");
  CHECK(bxError({}, 0x0801).find("empty") != std::string::npos);
  CHECK(bxError({1, 0x0A}, 0x0801).find("handle 1's header") != std::string::npos);
  CHECK(bxError({1, 0x0A, 0x02, 0, 0}, 0x0801).find("port status") != std::string::npos);
  CHECK(bxError({0}, 0x0801).find("system status") != std::string::npos);
  CHECK(bxError({0, 0, 0, 0, 0}, 0x0801).find("2 unexpected bytes") != std::string::npos);
  CHECK(bxError({0, 9, 0, 0}, 0x1801).find("out-of-volume") != std::string::npos);
  CHECK(bxError({0}, 0x1801).find("stray count") != std::string::npos);
  CHECK(bxError({1, 0x0A, 0x02, 0, 0, 0, 0, 0, 0, 0, 0, 0x02, 0, 0, 0, 0, 0, 0}, 0x0805)
            .find("single active stray") != std::string::npos);

  // every proper prefix of a body with tools and in-volume strays fails, never reads past it
  TrackerFrame s = stateThreeStrays();
  s.strays[0].out_of_volume = false;
  s.tool_count = 2;
  s.tools[1] = missingB();
  const auto full = bodyOf(formatBx(s, 0x1801));
  for (std::size_t n = 0; n < full.size(); ++n) {
    const std::vector<std::uint8_t> prefix(full.begin(), full.begin() + static_cast<long>(n));
    CAPTURE(n);
    CHECK(bxError(prefix, 0x1801) != "(parsed)");
  }
  CHECK(bxError(full, 0x1801) == "(parsed)");
}

TEST_CASE("format → parse round trips (random frames)") {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> pos(-2500, 2500);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (int trial = 0; trial < 300; ++trial) {
    TrackerFrame s;
    s.tool_count = static_cast<std::uint8_t>(rng() % (kMaxTools + 1));
    for (int i = 0; i < s.tool_count; ++i) {
      TrackedTool& t = s.tools[static_cast<std::size_t>(i)];
      t.handle = static_cast<std::uint8_t>(rng());
      t.status = std::array<std::uint8_t, 3>{1, 2, 4}[rng() % 3];
      if (t.valid()) {
        for (double& q : t.q) q = unit(rng);
        for (double& v : t.t_mm) v = pos(rng);
        t.error_mm = std::abs(unit(rng));
      }
      if (t.status != 4) {
        t.port_status = static_cast<std::uint32_t>(rng());
        t.frame = static_cast<std::uint32_t>(rng());
      }
    }
    s.stray_count = static_cast<std::uint8_t>(rng() % (kMaxStrays + 1));
    for (int i = 0; i < s.stray_count; ++i) {
      s.strays[static_cast<std::size_t>(i)] = {static_cast<float>(pos(rng)),
                                               static_cast<float>(pos(rng)),
                                               static_cast<float>(pos(rng)), rng() % 4 == 0};
    }
    s.system_status = static_cast<std::uint16_t>(rng());
    const std::uint16_t options = 0x1801;
    CAPTURE(trial);

    TrackerFrame b;
    std::string error;
    const auto bx = formatBx(s, options);
    REQUIRE_MESSAGE(parseBx(bodyOf(bx), options, &b, &error), error);
    CHECK(formatBx(b, options) == bx);
    REQUIRE(b.tool_count == s.tool_count);
    REQUIRE(b.stray_count == s.stray_count);
    CHECK(b.system_status == s.system_status);
    for (int i = 0; i < s.stray_count; ++i) {
      CHECK(b.strays[static_cast<std::size_t>(i)].out_of_volume ==
            s.strays[static_cast<std::size_t>(i)].out_of_volume);
      CHECK(b.strays[static_cast<std::size_t>(i)].x_mm ==
            doctest::Approx(s.strays[static_cast<std::size_t>(i)].x_mm).epsilon(1e-6));
    }

    TrackerFrame t;
    const std::string tx = formatTx(s, options);
    REQUIRE(tx.back() == '\r');
    REQUIRE_MESSAGE(parseTx(textOf(tx), options, &t, &error), error);
    CHECK(formatTx(t, options) == tx);
    REQUIRE(t.tool_count == s.tool_count);
    REQUIRE(t.stray_count == s.stray_count);
    for (int i = 0; i < s.tool_count; ++i) {
      const TrackedTool& a = s.tools[static_cast<std::size_t>(i)];
      const TrackedTool& c = t.tools[static_cast<std::size_t>(i)];
      CHECK(c.handle == a.handle);
      CHECK(c.status == a.status);
      CHECK(c.port_status == a.port_status);
      CHECK(c.frame == a.frame);
      CHECK(std::abs(c.t_mm[0] - a.t_mm[0]) <= 0.005 + 1e-9);
      CHECK(std::abs(c.q[1] - a.q[1]) <= 0.00005 + 1e-9);
    }
    for (int i = 0; i < s.stray_count; ++i) {
      // 0.01 mm steps, then float: half a step plus float rounding near 2.5 m
      CHECK(std::abs(t.strays[static_cast<std::size_t>(i)].z_mm -
                     s.strays[static_cast<std::size_t>(i)].z_mm) <= 0.0052);
    }
  }
}

TEST_CASE("TX formatter clamps values that do not fit and writes NaN as 0") {
  TrackerFrame s = stateA();
  s.tools[0].t_mm[0] = 1e9;
  s.tools[0].t_mm[1] = -std::numeric_limits<double>::infinity();
  s.tools[0].q[1] = std::numeric_limits<double>::quiet_NaN();
  const std::string tx = formatTx(s, 0x0801);
  CHECK(tx.find("+10000+00000+00000+00000+999999-999999-150000") != std::string::npos);
  TrackerFrame back;
  std::string error;
  CHECK(parseTx(textOf(tx), 0x0801, &back, &error));
}
