// The emulated Polaris: command parsing, the commands and their replies (see the behaviour notes
// at the top of polaris_emulator.cpp), and matching an uploaded .rom to the exam's carriers.
#include <algorithm>
#include <cstdio>
#include <functional>
#include <limits>

#include "core/geometry/rigid_fit.h"
#include "core/io/input_error.h"
#include "core/ndi/codec.h"
#include "core/ndi/rom_file.h"
#include "core/ndi/transport.h"
#include "core/sim/polaris_emulator_state.h"

namespace romscope::sim {

using detail::Handle;
using detail::hex2;
using detail::kFirstHandle;
using detail::kMatchToleranceMm;
using detail::kMaxHandles;
using detail::kSromBytes;
using detail::modelOf;
using detail::Param;
using detail::parseHexExact;
using detail::parseInt;
using detail::Scene;
using detail::versionOf;

namespace {

// Finds the correspondence rom marker j → carrier marker map[j] under which the two geometries
// agree (pairwise distances, then a rigid fit, so a mirror image does not match). Returns the
// fit RMS of the best correspondence, or +inf.
double matchGeometry(const std::vector<Eigen::Vector3d>& rom,
                     const std::vector<Eigen::Vector3d>& carrier, std::vector<int>* best_map) {
  const std::size_t n = rom.size();
  double best = std::numeric_limits<double>::infinity();
  if (n != carrier.size() || n < 3 || n > static_cast<std::size_t>(kMaxCarrierMarkers)) return best;
  std::vector<int> map(n, -1);
  std::vector<bool> used(n, false);
  std::function<void(std::size_t)> assign = [&](std::size_t j) {
    if (j == n) {
      std::vector<Eigen::Vector3d> target;
      for (std::size_t k = 0; k < n; ++k)
        target.push_back(carrier[static_cast<std::size_t>(map[k])]);
      const RigidFit fit = fitRigidClosedForm(rom, target, {}, false);
      if (fit.ok && fit.rms_mm < best && fit.rms_mm < kMatchToleranceMm) {
        best = fit.rms_mm;
        *best_map = map;
      }
      return;
    }
    for (std::size_t k = 0; k < n; ++k) {
      if (used[k]) continue;
      bool fits = true;
      for (std::size_t i = 0; i < j && fits; ++i) {
        const double dr = (rom[j] - rom[i]).norm();
        const double dc = (carrier[k] - carrier[static_cast<std::size_t>(map[i])]).norm();
        fits = std::abs(dr - dc) <= kMatchToleranceMm;
      }
      if (!fits) continue;
      used[k] = true;
      map[j] = static_cast<int>(k);
      assign(j + 1);
      used[k] = false;
    }
  };
  assign(0);
  return best;
}

}  // namespace

// ---- commands -------------------------------------------------------------------------------

void PolarisEmulator::State::processLine(std::string_view text, double now,
                                         std::vector<std::uint8_t>* out) {
  while (!text.empty() && (text.front() == '\n' || text.front() == ' ')) text.remove_prefix(1);
  if (text.empty()) return;
  ++counters.commands;
  const auto cmd = ndi::parseCommand(text);
  if (!cmd) {
    ++counters.unknown;
    emitError(0x01, now, out);
    return;
  }
  if (cmd->had_crc && !cmd->crc_ok) {
    ++counters.bad_crc;
    emitError(0x04, now, out);
    return;
  }
  std::string_view params_v = cmd->params;
  while (!params_v.empty() && (params_v.back() == ' ' || params_v.back() == '\n'))
    params_v.remove_suffix(1);
  dispatch(cmd->mnemonic, params_v, now, out);
}

void PolarisEmulator::State::dispatch(const std::string& m, std::string_view p, double now,
                                      std::vector<std::uint8_t>* out) {
  auto ok = [&] { emitText("OKAY", now, out); };
  auto err = [&](int code) { emitError(code, now, out); };
  static const std::vector<std::string> needs_init = {"PHSR",   "PHRQ",  "PVWR", "PINIT",
                                                      "PENA",   "PDIS",  "PHF",  "PHINF",
                                                      "TSTART", "TSTOP", "TX",   "BX"};
  const bool known = m == "INIT" || m == "RESET" || m == "COMM" || m == "VER" || m == "APIREV" ||
                     m == "BEEP" || m == "GET" || m == "SET" || m == "GETINFO" || m == "IRATE" ||
                     m == "VSEL" || m == "SFLIST" || detail::isLegacyCommand(m) ||
                     std::find(needs_init.begin(), needs_init.end(), m) != needs_init.end();
  if (!known) {
    ++counters.unknown;
    return err(0x01);
  }
  if (!initialised && (detail::isLegacyCommand(m) ||
                       std::find(needs_init.begin(), needs_init.end(), m) != needs_init.end()))
    return err(0x10);
  if (detail::isLegacyCommand(m)) return legacyCommand(m, p, now, out);

  if (m == "INIT") {
    tracking = false;
    diagnostic = ir_initialised = false;
    initialised = true;
    freeHandles();
    return ok();
  }
  if (m == "RESET") {
    if (!(p.empty() || p == "0" || p == "1")) return err(0x07);
    reset();
    return emitText("RESET", now, out);
  }
  if (m == "COMM") {
    if (p.size() != 5) return err(0x07);
    const int new_baud = ndi::commBaudRate(p[0]);
    if (new_baud == 0 || (p[1] != '0' && p[1] != '1') || p[2] < '0' || p[2] > '2' ||
        (p[3] != '0' && p[3] != '1') || (p[4] != '0' && p[4] != '1'))
      return err(0x06);
    ok();  // at the old rate
    baud = new_baud;
    return;
  }
  if (m == "VER") {
    const auto n = parseInt(p);
    if (!n || p.size() != 1) return err(0x07);
    if (*n > 5) return err(0x23);
    const std::string v = versionOf(config.firmware);
    if (*n == 5) return emitText(v.substr(0, std::min<std::size_t>(3, v.size())), now, out);
    std::string t = modelOf(config.firmware) + " Control Firmware\n";
    t += "NDI S/N: " + config.serial_number + "\n";
    if (*n == 0 || *n == 4) t += "Characterization Date: 2016-07-01\n";
    t += "Freeze Tag: " + config.firmware + "\n";
    t += "Freeze Date: 2016-07-01\n";
    t += "(C) romscope Polaris emulator, not NDI firmware\n";
    return emitText(t, now, out);
  }
  if (m == "APIREV") return emitText("G.001.005", now, out);
  if (m == "BEEP") {
    const auto n = parseInt(p);
    if (!n || p.size() != 1) return err(0x07);
    if (*n < 1 || *n > 9) return err(0x23);
    return emitText("1", now, out);
  }
  if (m == "GET" || m == "GETINFO") {
    if (p.empty()) return err(0x07);
    const auto found = findParams(p);
    if (found.empty()) return err(0x34);
    std::string t;
    for (const Param* q : found) {
      if (!t.empty()) t += '\n';
      t += q->name + "=" + q->get();
      if (m == "GETINFO")
        t += ";" + q->type + ";" + (q->writable ? "ReadWrite" : "ReadOnly") + ";" + q->minimum +
             ";" + q->maximum + ";" + q->enumeration + ";" + q->description;
    }
    return emitText(t, now, out);
  }
  if (m == "SET") {
    const auto eq = p.find('=');
    if (eq == std::string_view::npos) return err(0x07);
    const auto found = findParams(p.substr(0, eq));
    if (found.size() != 1) return err(0x34);
    if (!found[0]->writable) return err(0x39);
    const int code = found[0]->set(p.substr(eq + 1));
    return code ? err(code) : ok();
  }
  if (m == "IRATE") {
    const auto n = parseInt(p);
    if (!n || p.size() != 1) return err(0x07);
    if (*n > 2) return err(0x23);
    setRate(*n);
    return ok();
  }
  if (m == "VSEL") {
    const auto n = parseInt(p);
    if (!n || p.size() != 1) return err(0x07);
    if (*n > 1) return err(0x23);
    selected_volume = *n;
    return ok();
  }
  if (m == "SFLIST") {
    std::uint32_t what = 0;
    if (!parseHexExact(p, 2, &what)) return err(0x07);
    switch (what) {
      case 0x00:
        return emitText("00000002", now, out);  // passive ports
      case 0x01:
        return emitText("0", now, out);
      case 0x02:
        return emitText(std::to_string(kMaxHandles), now, out);
      case 0x03: {
        // one volume: shape 5 (pyramid), ten values (mm × 100), then wavelength information
        // (3 characters, a guess: the sources do not describe them)
        std::string t = "15";
        for (double v : {-2400.00, -1532.00, -950.00, 572.00, 398.00, 569.46, 243.03, 297.73,
                         9999.99, 9999.99}) {
          char b[16];
          std::snprintf(b, sizeof b, "%+07ld", std::lround(v * 100));
          t += b;
        }
        return emitText(t + "011", now, out);
      }
      case 0x04:
        return emitText("00", now, out);
      default:
        return err(0x23);
    }
  }
  if (m == "PHSR") {
    if (tracking) return err(0x0C);
    std::uint32_t what = 0;
    if (!p.empty() && !parseHexExact(p, 2, &what)) return err(0x07);
    if (what > 4) return err(0x23);
    std::string t;
    int n = 0;
    for (std::size_t i = 0; i < handles.size(); ++i) {
      const Handle& h = handles[i];
      const bool pick =
          h.allocated && (what == 0 || (what == 2 && !h.initialised) ||
                          (what == 3 && h.initialised && !h.enabled) || (what == 4 && h.enabled));
      if (!pick) continue;
      char b[8];
      std::snprintf(b, sizeof b, "%02X%03X", static_cast<unsigned>(kFirstHandle + i),
                    portStatus(h));
      t += b;
      ++n;
    }
    return emitText(hex2(static_cast<unsigned>(n)) + t, now, out);
  }
  if (m == "PHRQ") {
    for (std::size_t i = 0; i < handles.size(); ++i) {
      if (handles[i].allocated) continue;
      handles[i] = Handle{};
      handles[i].allocated = true;
      handles[i].srom.assign(kSromBytes, 0);
      return emitText(hex2(static_cast<unsigned>(kFirstHandle + i)), now, out);
    }
    return err(0x2D);
  }
  if (m == "PVWR") {
    if (p.size() != 6 + 128) return err(0x07);
    std::uint32_t address = 0;
    if (!parseHexExact(p.substr(2, 4), 4, &address)) return err(0x07);
    std::vector<std::uint8_t> data(64);
    for (std::size_t i = 0; i < 64; ++i) {
      std::uint32_t b = 0;
      if (!parseHexExact(p.substr(6 + 2 * i, 2), 2, &b)) return err(0x07);
      data[i] = static_cast<std::uint8_t>(b);
    }
    Handle* h = handleAt(p.substr(0, 2));
    if (!h) return err(0x08);
    if (address + 64 > kSromBytes) return err(0x23);
    std::copy(data.begin(), data.end(), h->srom.begin() + address);
    h->written_end = std::max<std::size_t>(h->written_end, address + 64);
    h->initialised = h->enabled = false;  // a new definition needs PINIT again
    scene.valid = false;
    return ok();
  }
  if (m == "PINIT") {
    if (p.size() != 2) return err(0x07);
    Handle* h = handleAt(p);
    if (!h) return err(0x08);
    if (h->written_end == 0) return err(0x13);
    const std::size_t size = std::max(h->written_end, ndi::kRomSize);
    try {
      h->def = ndi::parseRom(std::vector<std::uint8_t>(h->srom.begin(), h->srom.begin() + size),
                             "port handle " + std::string(p));
    } catch (const InputError&) {
      return err(0x40);
    }
    h->carrier = -1;
    double best = std::numeric_limits<double>::infinity();
    const CarrierDefinition* carriers[kSimCarriers] = {
        &exam_config.proximal, &exam_config.distal,
        exam_config.pointer ? &*exam_config.pointer : nullptr};
    for (int c = 0; c < kSimCarriers; ++c) {
      if (!carriers[c]) continue;
      std::vector<int> map;
      const double rms = matchGeometry(h->def.markers_mm, carriers[c]->markers_mm, &map);
      if (rms < best) {
        best = rms;
        h->carrier = c;
        h->map = map;
      }
    }
    h->initialised = true;
    scene.valid = false;
    return ok();
  }
  if (m == "PENA") {
    if (p.size() != 3) return err(0x07);
    Handle* h = handleAt(p.substr(0, 2));
    if (!h) return err(0x08);
    if (p[2] != 'D' && p[2] != 'S' && p[2] != 'B') return err(0x09);
    if (!h->initialised) return err(0x0E);
    h->enabled = true;
    h->priority = p[2];
    scene.valid = false;
    return ok();
  }
  if (m == "PDIS" || m == "PHF") {
    if (p.size() != 2) return err(0x07);
    Handle* h = handleAt(p);
    if (!h) return err(0x08);
    if (m == "PDIS") {
      if (!h->initialised) return err(0x0E);
      h->enabled = false;
    } else {
      *h = Handle{};
    }
    scene.valid = false;
    return ok();
  }
  if (m == "PHINF") {
    if (tracking) return err(0x0C);
    std::uint32_t mode = 0x0001;
    if (p.size() != 2 && !(p.size() == 6 && parseHexExact(p.substr(2), 4, &mode))) return err(0x07);
    Handle* h = handleAt(p.substr(0, 2));
    if (!h) return err(0x08);
    const std::size_t index = static_cast<std::size_t>(h - handles.data());
    auto text = [&](std::size_t at, std::size_t len) {
      std::string s;
      for (std::size_t i = at; i < at + len; ++i) {
        const std::uint8_t b = h->initialised ? h->srom[i] : 0;
        s += b >= 0x20 && b < 0x7F ? static_cast<char>(b) : ' ';
      }
      return s;
    };
    std::string t;
    if (mode & 0x0001) {
      t += (h->initialised ? hex2(h->srom[15]) : std::string("00")) + "000000";
      t += text(580, 12) + "000" + "00000000" + hex2(portStatus(*h));
    }
    if (mode & 0x0002) t += "00000000";
    if (mode & 0x0004) t += text(592, 20);
    if (mode & 0x0008) t += "00";
    if (mode & 0x0010) t += h->initialised ? hex2(h->srom[655]) : std::string("00");
    if (mode & 0x0020)
      t += "00000000"
           "0"
           "1" +
           hex2(static_cast<unsigned>(index + 1)) + "00";
    if (mode & 0x0040) t += "00";
    return emitText(t, now, out);
  }
  if (m == "TSTART") {
    if (!p.empty() && p != "80") return err(0x07);
    if (diagnostic) return err(0x0C);  // DSTOP first: diagnostic mode is not setup mode
    if (!tracking) armed_at = now;
    tracking = true;
    if (p == "80") zeroFrameCounter();
    return ok();
  }
  if (m == "TSTOP") {
    if (!p.empty()) return err(0x07);
    tracking = false;
    return ok();
  }
  if (m == "TX" || m == "BX") {
    std::uint32_t options = ndi::kReplyTransforms;
    if (!p.empty() && !parseHexExact(p, 4, &options)) return err(0x07);
    if (!tracking) return err(0x0C);
    const Scene& s = currentScene();
    last_frame = frameFor(s, static_cast<std::uint16_t>(options));
    writeTruth(s);
    ++counters.frames_reported;
    if (m == "TX") {
      const std::string r = ndi::formatTx(last_frame, static_cast<std::uint16_t>(options));
      return emit(std::vector<std::uint8_t>(r.begin(), r.end()), now, out);
    }
    const auto markers =
        (options & ndi::kReplyToolMarkers) ? toolMarkersFor(s) : std::vector<ndi::ToolMarkers>{};
    std::vector<std::uint8_t> bx =
        ndi::formatBx(last_frame, static_cast<std::uint16_t>(options), markers);
    if (config.faults.broken_bx) bx.back() ^= 0x5A;  // the body CRC's high byte: never valid
    return emit(std::move(bx), now, out);
  }
}

}  // namespace romscope::sim
