// Marker information (reply option 0x0002 in BX, TX and GX), a tool's own marker positions (BX
// 0x0008) and the diagnostic-mode rules, seen by an ndicapi-style host (ndi_style_host.h) that
// takes the replies apart itself, from the layouts in docs/polaris-emulator.md, not with
// romscope's codec. The emulator's own view of the frame (lastSimFrame) is the reference for
// which markers were seen.
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "core/sim/exam_model.h"
#include "core/sim/polaris_emulator.h"
#include "ndi_style_host.h"

using namespace romscope;
using namespace romscope::sim;
using namespace romscope::sim::test;

namespace {

struct BxTool {
  int handle = 0, status = 0, tool_info = 0;
  std::uint32_t port_status = 0;
  int codes[20] = {};  // marker A…T
  struct Marker {
    float x, y, z;
    bool out;
  };
  std::vector<Marker> markers;  // option 0x0008
};

// BX:000B (transforms, tool and marker information, tool markers), handle by handle
std::vector<BxTool> parseBx000B(const std::vector<std::uint8_t>& b) {
  std::vector<BxTool> tools;
  std::size_t i = 0;
  const int n = b.at(i++);
  for (int h = 0; h < n; ++h) {
    BxTool t;
    t.handle = b.at(i++);
    t.status = b.at(i++);
    if (t.status == 0x04) {
      tools.push_back(t);
      continue;
    }
    if (t.status == 0x01) i += 32;
    t.port_status = u32(b, i);
    i += 8;
    t.tool_info = b.at(i++);
    // marker 2k in the low nibble of byte 9 − k of the ten, marker 2k + 1 in its high nibble
    for (int m = 0; m < 20; ++m) {
      const unsigned byte = b.at(i + 9 - static_cast<std::size_t>(m / 2));
      t.codes[m] = static_cast<int>(m % 2 ? byte >> 4 : byte & 0x0F);
    }
    i += 10;
    const int count = b.at(i++);
    const std::size_t oov = i;
    i += static_cast<std::size_t>(count + 7) / 8;
    for (int m = 0; m < count; ++m, i += 12) {
      const bool out = ((b.at(oov + static_cast<std::size_t>(m / 8)) >> (m % 8)) & 1) != 0;
      t.markers.push_back({f32(b, i), f32(b, i + 4), f32(b, i + 8), out});
    }
    tools.push_back(t);
  }
  CHECK(i + 2 == b.size());  // only the system status is left
  return tools;
}

// TX:0003 → per handle the 20 marker digits after the 2 hex tool information (marker A first)
std::vector<std::string> txMarkerDigits(const std::string& tx) {
  std::vector<std::string> out;
  std::size_t at = 2;
  const int n = static_cast<int>(hexToULong(tx.c_str(), 2));
  for (int h = 0; h < n; ++h) {
    const std::size_t lf = tx.find('\n', at);
    REQUIRE(lf != std::string::npos);
    const std::string rec = tx.substr(at, lf - at);
    at = lf + 1;
    REQUIRE(rec.size() >= 22);
    out.push_back(rec.substr(rec.size() - 20));  // the record ends with 0x0002's 22 characters
  }
  return out;
}

}  // namespace

TEST_CASE("marker information: BX, TX and GX say which of a tool's markers were used") {
  NdiHost h;
  int ph0 = 0, ph1 = 0;
  trackingHost(h, &ph0, &ph1);
  const CarrierDefinition distal = ExamConfig::defaultDistalCarrier();
  const CarrierDefinition proximal = ExamConfig::defaultProximalCarrier();
  int frames_with_missing = 0, valid = 0;
  for (int poll = 0; poll < 2400 && frames_with_missing < 3; ++poll, h.t += 0.05) {
    h.command("BX:%04X", 0x000B);
    REQUIRE(h.error == 0);
    const std::vector<BxTool> tools = parseBx000B(h.reply);
    REQUIRE(tools.size() == 2);
    const SimFrame& sim = h.emu.lastSimFrame();
    const std::string tx = h.command("TX:%04X", 0x0003);  // the same frame: no time passed
    REQUIRE(h.error == 0);
    const std::vector<std::string> digits = txMarkerDigits(tx);
    for (std::size_t k = 0; k < 2; ++k) {
      const BxTool& t = tools[k];
      const int c = t.handle == ph0 ? kDistalCarrier : kProximalCarrier;
      const auto n = (c == kDistalCarrier ? distal : proximal).markers_mm.size();
      if (t.status != 0x01) continue;
      ++valid;
      CHECK(t.tool_info == 0x00);
      int seen = 0;
      for (std::size_t m = 0; m < 20; ++m) {
        const bool visible = m < n && sim.carrier_visible[static_cast<std::size_t>(c)][m];
        CHECK(t.codes[m] == (visible ? 3 : 0));  // 3 used, 0 missing
        CHECK(digits[k][m] == (visible ? '3' : '0'));
        seen += visible ? 1 : 0;
      }
      if (seen < static_cast<int>(n)) ++frames_with_missing;
      REQUIRE(t.markers.size() == static_cast<std::size_t>(seen));
      std::size_t next = 0;
      for (std::size_t m = 0; m < n; ++m) {
        if (!sim.carrier_visible[static_cast<std::size_t>(c)][m]) continue;
        const Eigen::Vector3d& p = sim.carrier_markers[static_cast<std::size_t>(c)][m];
        const BxTool::Marker& got = t.markers[next++];
        CHECK(std::abs(got.x - p.x()) < 0.01);  // no distortion configured: float32 rounding
        CHECK(std::abs(got.y - p.y()) < 0.01);
        CHECK(std::abs(got.z - p.z()) < 0.01);
        CHECK(got.out == !inMeasurementVolume(p));
      }
    }
    if (poll == 0) {  // GX:8003 per passive port: 2 hex tool information, markers J … A
      const std::string gx = h.command("GX:%04X", 0x8003);
      REQUIRE(h.error == 0);
      const std::size_t info = gx.rfind('\n', gx.size() - 2) + 1;
      REQUIRE(gx.size() - info == 3 * 12 + 1);
      for (std::size_t k = 0; k < 2; ++k) {
        const std::string port = gx.substr(info + 12 * k, 12);
        for (int m = 0; m < 10; ++m)
          CHECK(hexToULong(port.c_str() + 11 - m, 1) == static_cast<unsigned>(tools[k].codes[m]));
      }
      CHECK(gx.substr(info + 24, 12) == std::string(12, '0'));  // port C: no tool
    }
  }
  CHECK(valid > 100);
  CHECK(frames_with_missing >= 3);  // the exam's occlusion: the last distal marker reads missing
}

TEST_CASE("diagnostic mode: IRINIT and IRCHK only after DSTART, not in tracking") {
  NdiHost h;
  REQUIRE(h.command("INIT:") == "OKAY");
  h.command("IRINIT:");
  CHECK(h.error == 0x0C);  // setup mode: no IRINIT
  h.command("IRCHK:%04X", 0x0001);
  CHECK(h.error == 0x0C);  // setup mode: no IRCHK
  REQUIRE(h.command("DSTART:") == "OKAY");
  h.command("IRCHK:%04X", 0x0001);
  CHECK(h.error == 0x0C);  // diagnostic mode, but IRINIT has not run
  REQUIRE(h.command("IRINIT:") == "OKAY");
  CHECK(h.command("IRCHK:%04X", 0x0001) == "0");
  h.command("TSTART:");
  CHECK(h.error == 0x0C);  // no tracking from diagnostic mode
  REQUIRE(h.command("DSTOP:") == "OKAY");
  h.command("IRCHK:%04X", 0x0001);
  CHECK(h.error == 0x0C);  // back in setup mode
  REQUIRE(h.command("DSTART:") == "OKAY");
  h.command("IRCHK:%04X", 0x0001);
  CHECK(h.error == 0x0C);                 // a new diagnostic session needs a new IRINIT
  REQUIRE(h.command("INIT:") == "OKAY");  // INIT leaves diagnostic mode
  h.command("IRINIT:");
  CHECK(h.error == 0x0C);
  CHECK(h.command("IRINIT:00") != "OKAY");  // no parameters
}

TEST_CASE("diagnostic mode: DSTART is refused in tracking mode") {
  NdiHost h;
  int ph0 = 0, ph1 = 0;
  trackingHost(h, &ph0, &ph1);
  h.command("DSTART:");
  CHECK(h.error == 0x0C);
  h.command("IRINIT:");
  CHECK(h.error == 0x0C);
}

TEST_CASE("PSTAT and SSTAT are not available in tracking mode") {
  NdiHost h;
  int ph0 = 0, ph1 = 0;
  trackingHost(h, &ph0, &ph1);
  h.command("PSTAT:%04X", 0x8001);
  CHECK(h.error == 0x0C);
  h.command("SSTAT:%04X", 0x0007);
  CHECK(h.error == 0x0C);
  REQUIRE(h.command("TSTOP:") == "OKAY");
  CHECK(h.command("PSTAT:%04X", 0x0001).rfind("UNOCCUPIED\n", 0) == 0);
  CHECK(h.command("SSTAT:%04X", 0x0007) == "000000");
}
