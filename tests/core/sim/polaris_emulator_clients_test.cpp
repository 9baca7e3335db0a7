// What third-party Combined API clients expect from the emulator: an ndicapi-style session driven
// through the emulator's command interface byte for byte as PlusToolkit/ndicapi sends it (CRC
// appended when ':' follows the mnemonic, 16 PVWR chunks of a zero-padded 1024-byte SROM), with
// the replies taken apart the way ndicapi.cxx's helpers do (ndiBXHelper, ndiTXHelper,
// ndiGXHelper, ndiPSTATHelper, ndiSSTATHelper, ndiIRCHKHelper), and IGSTK's readings of option
// 0x0004 where they differ. The parsing is written here, not taken from romscope's codec, and
// the CRCs are computed here too.
#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <doctest/doctest.h>

#include "core/ndi/rom_file.h"
#include "core/sim/exam_model.h"
#include "core/sim/polaris_emulator.h"
#include "ndi_style_host.h"

using namespace romscope;
using namespace romscope::sim;
using namespace romscope::sim::test;

namespace {

struct BxHandle {
  int handle = 0, status = 0, stray_status = -1;
  float xf[8] = {};
  std::uint32_t port_status = 0, frame = 0;
};
struct BxReply {
  std::vector<BxHandle> handles;
  int strays = 0;
  std::vector<bool> oov;
  std::size_t consumed = 0;  // bytes read, system status included
};

// ndiBXHelper's walk through a body; igstk: IGSTK's HelperForBX reading of 0x0004 (floats always)
BxReply parseBxLikeNdicapi(const std::vector<std::uint8_t>& b, unsigned mode, bool igstk = false) {
  BxReply r;
  std::size_t i = 0;
  const int n = b.at(i++);
  for (int h = 0; h < n; ++h) {
    BxHandle x;
    x.handle = b.at(i++);
    x.status = b.at(i++);
    if (x.status != 0x04) {
      if (mode & 0x0001) {
        if (x.status != 0x02)
          for (int k = 0; k < 8; ++k, i += 4) x.xf[k] = f32(b, i);
        x.port_status = u32(b, i);
        x.frame = u32(b, i + 4);
        i += 8;
      }
      if (mode & 0x0002) i += 11;
      if (mode & 0x0004) {
        x.stray_status = b.at(i++);
        if (igstk || x.stray_status != 0x00) i += 12;
      }
    }
    r.handles.push_back(x);
  }
  if (mode & 0x1000) {
    r.strays = b.at(i++);
    const int bytes = (r.strays + 7) / 8;
    for (int k = 0; k < r.strays; ++k) r.oov.push_back(((b.at(i + k / 8) >> (k % 8)) & 1) != 0);
    i += static_cast<std::size_t>(bytes) + 12 * static_cast<std::size_t>(r.strays);
  }
  r.consumed = i + 2;
  return r;
}

struct TxHandle {
  int handle = 0;
  std::string transform, status, frame, single_stray;
};
struct TxReply {
  std::vector<TxHandle> handles;
  int strays = 0;
  std::string rest;  // what is left after the system status (should be nothing)
};

// ndiTXHelper's walk through a TX reply
TxReply parseTxLikeNdicapi(const std::string& s, unsigned mode) {
  TxReply r;
  const char* p = s.c_str();
  auto take = [&](int n) {
    std::string out;
    for (int j = 0; j < n && *p >= ' '; ++j) out += *p++;
    return out;
  };
  const int n = static_cast<int>(hexToULong(take(2).c_str(), 2));
  for (int h = 0; h < n; ++h) {
    TxHandle x;
    x.handle = static_cast<int>(hexToULong(take(2).c_str(), 2));
    if (mode & 0x0001) {
      x.transform = take(*p == 'M' ? 7 : *p == 'D' ? 8 : 51);
      x.status = take(8);
      x.frame = take(8);
    }
    if (mode & 0x0002) take(20);
    if (mode & 0x0004) x.single_stray = take(*p == 'M' ? 7 : *p == 'D' ? 8 : 21);
    while (*p >= ' ') ++p;  // skip what it does not know
    if (*p == '\n') ++p;
    r.handles.push_back(x);
  }
  if (mode & 0x1000) {
    r.strays = static_cast<int>(hexToULong(take(2).c_str(), 2));
    take((r.strays + 3) / 4);
    take(21 * r.strays);
  }
  take(4);
  r.rest = p;
  return r;
}

// IGSTK's HelperForTX reading of 0x0004: 2 hex status, then 21 characters unless it is 0 or 2
int igstkTxSingleStrayStatus(const std::string& record_tail) {
  return static_cast<int>(hexToULong(record_tail.c_str(), 2));
}

}  // namespace

TEST_CASE("ndicapi-style session: BX:1805 and TX:1805 parse handle by handle") {
  NdiHost h;
  int ph0 = 0, ph1 = 0;
  trackingHost(h, &ph0, &ph1);
  int valid = 0;
  for (int poll = 0; poll < 40; ++poll, h.t += 0.05) {
    h.command("BX:%04X", 0x1805);
    REQUIRE(h.error == 0);
    const BxReply bx = parseBxLikeNdicapi(h.reply, 0x1805);
    CHECK(bx.consumed == h.reply.size());  // the walk ends exactly at the system status
    CHECK(parseBxLikeNdicapi(h.reply, 0x1805, true).consumed == h.reply.size());  // IGSTK too
    REQUIRE(bx.handles.size() == 2);
    CHECK(bx.handles[0].handle == ph0);
    CHECK(bx.handles[1].handle == ph1);
    for (const BxHandle& x : bx.handles) {
      CHECK(x.stray_status == 0x02);  // a passive tool: no active stray ("missing")
      CHECK((x.port_status & 0x31) == 0x31);
      valid += x.status == 0x01 ? 1 : 0;
    }
    // the count the emulator reported (a stray count read as a status gave −60 before)
    CHECK(bx.strays == static_cast<int>(h.emu.lastFrame().stray_count));

    const std::string tx = h.command("TX:%04X", 0x1805);
    REQUIRE(h.error == 0);
    const TxReply r = parseTxLikeNdicapi(tx, 0x1805);
    CHECK(r.rest.empty());
    REQUIRE(r.handles.size() == 2);
    for (std::size_t k = 0; k < 2; ++k) {
      CHECK(r.handles[k].handle == bx.handles[k].handle);
      CHECK(r.handles[k].single_stray == "MISSING");
      CHECK(hexToULong(r.handles[k].frame.c_str(), 8) == bx.handles[k].frame);  // same frame
      if (bx.handles[k].status == 0x01) {
        REQUIRE(r.handles[k].transform.size() == 51);
        // TX keeps 0.01 mm
        CHECK(std::abs(signedToLong(r.handles[k].transform.c_str() + 24, 7) * 0.01 -
                       bx.handles[k].xf[4]) <= 0.0051);
      }
    }
    CHECK(r.strays == bx.strays);
    CHECK(igstkTxSingleStrayStatus("MISSING") == 0);  // IGSTK: status 0, no position follows
  }
  CHECK(valid > 40);  // most polls see both carriers
  REQUIRE(h.command("TSTOP:") == "OKAY");
  h.command("BX:%04X", 0x1805);
  CHECK(h.error == 0x0C);
  h.command("TX:%04X", 0x1805);
  CHECK(h.error == 0x0C);
  h.command("GX:%04X", 0x9001);
  CHECK(h.error == 0x0C);
}

TEST_CASE("ndicapi-style session: the frame counter counts 60 Hz ticks") {
  NdiHost h;
  int ph0 = 0, ph1 = 0;
  trackingHost(h, &ph0, &ph1);
  auto frame = [&] {
    h.command("BX:%04X", 0x0001);
    REQUIRE(h.error == 0);
    return parseBxLikeNdicapi(h.reply, 0x0001).handles.at(0).frame;
  };
  h.t = 1.0;
  const std::uint32_t f0 = frame();
  CHECK(f0 == 60);  // TSTART at t = 0, a 20 Hz frame at t = 1 s
  for (int i = 1; i <= 5; ++i) {
    h.t = 1.0 + i / 20.0 + 1e-4;
    CHECK(frame() == f0 + 3 * static_cast<std::uint32_t>(i));  // 20 Hz: steps of 3
  }
  REQUIRE(h.command("TSTOP:") == "OKAY");
  REQUIRE(h.command("SET:Param.Tracking.Illuminator Rate=2") == "OKAY");
  h.t = 3.0;
  REQUIRE(h.command("TSTART:%02X", 0x80) == "OKAY");
  CHECK(frame() == 0);  // TSTART:80 zeroes it
  for (int i = 1; i <= 5; ++i) {
    h.t = 3.0 + i / 60.0 + 1e-4;
    CHECK(frame() == static_cast<std::uint32_t>(i));  // 60 Hz: steps of 1
  }
  REQUIRE(h.command("TSTOP:") == "OKAY");
}

TEST_CASE("ndicapi-style session: GX with passive ports, PSTAT, SSTAT, IRCHK") {
  NdiHost h;
  int ph0 = 0, ph1 = 0;
  trackingHost(h, &ph0, &ph1);
  h.t = 0.5;
  const unsigned mode = 0x8000 | 0x1000 | 0x0008 | 0x0001;  // passive, strays, frames, xforms
  const std::string gx = h.command("GX:%04X", mode);
  REQUIRE(h.error == 0);
  h.command("BX:%04X", 0x0001);
  const BxReply bx = parseBxLikeNdicapi(h.reply, 0x0001);

  // ndiGXHelper: active section (3 transforms + status), active frames, passive section
  std::vector<std::string> lines;
  std::size_t at = 0;
  while (at < gx.size()) {
    const std::size_t lf = gx.find('\n', at);
    lines.push_back(gx.substr(at, lf == std::string::npos ? std::string::npos : lf - at));
    at = lf == std::string::npos ? gx.size() : lf + 1;
  }
  REQUIRE(lines.size() == 11);
  for (int i = 0; i < 3; ++i) CHECK(lines[static_cast<std::size_t>(i)] == "DISABLED");
  CHECK(lines[3].size() == 8);
  CHECK(lines[4].size() == 24);  // three 8-hex active frame numbers
  for (int i = 0; i < 2; ++i) {  // ports A and B: the two handles, in handle order
    const std::string& xf = lines[5 + static_cast<std::size_t>(i)];
    if (bx.handles.at(static_cast<std::size_t>(i)).status == 0x01) {
      REQUIRE(xf.size() == 51);
      CHECK(std::abs(signedToLong(xf.c_str() + 24, 7) * 0.01 -
                     bx.handles[static_cast<std::size_t>(i)].xf[4]) <= 0.0051);
    }
  }
  CHECK(lines[7] == "DISABLED");  // port C: no tool
  const std::string& status = lines[8];
  REQUIRE(status.size() == 8);
  CHECK((hexToULong(status.c_str() + 6, 2) & 0x31) == 0x31);  // ndiGetGXPortStatus('A')
  CHECK((hexToULong(status.c_str() + 4, 2) & 0x31) == 0x31);  // 'B'
  CHECK(hexToULong(status.c_str() + 2, 2) == 0);              // 'C'
  REQUIRE(lines[9].size() == 24);                             // passive frame numbers A–C
  CHECK(hexToULong(lines[9].c_str(), 8) == bx.handles[0].frame);
  const long strays = signedToLong(lines[10].c_str(), 3);  // ndiGetGXNumberOfPassiveStrays
  CHECK(lines[10].size() == 3 + 21 * static_cast<std::size_t>(strays));
  const std::string gx9 = h.command("GX:%04X", 0xA001);  // ports A–I: three groups
  CHECK(std::count(gx9.begin(), gx9.end(), '\n') == 4 + 3 * 4);

  REQUIRE(h.command("TSTOP:") == "OKAY");
  // PSTAT:8001: three active "UNOCCUPIED" records, then ports A–C
  const std::string ps = h.command("PSTAT:%04X", 0x8001);
  REQUIRE(h.error == 0);
  CHECK(ps.rfind("UNOCCUPIED\nUNOCCUPIED\nUNOCCUPIED\n", 0) == 0);
  const std::string a = ps.substr(33, 32);
  CHECK(hexToULong(a.c_str() + 30, 2) == 0x31);  // ndiGetPSTATPortStatus('A')
  CHECK(ps.substr(33 + 33 * 2) == "UNOCCUPIED\n");

  CHECK(h.command("SSTAT:%04X", 0x0007) == "000000");  // control, sensors, TIU: no faults
  REQUIRE(h.command("DSTART:") == "OKAY");  // ndicapi.h: IRCHK in diagnostic mode after IRINIT
  REQUIRE(h.command("IRINIT:") == "OKAY");
  CHECK(h.command("IRCHK:%04X", 0x0003) == "0+00+00");
  const std::string ir = h.command("IRCHK:%04X", 0x0002);
  CHECK(signedToLong(ir.c_str(), 3) == 0);      // ndiGetIRCHKNumberOfSources(NDI_LEFT)
  CHECK(signedToLong(ir.c_str() + 3, 3) == 0);  // NDI_RIGHT
}
