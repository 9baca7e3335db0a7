// The emulated Polaris: the port-handle commands PHSR, PHRQ, PVWR, PINIT, PENA, PDIS, PHF and
// PHINF (the command table and the other commands: polaris_emulator_commands.cpp), and matching
// an uploaded .rom to the exam's carriers.
#include <algorithm>
#include <cstdio>
#include <limits>

#include "core/geometry/rigid_fit.h"
#include "core/io/input_error.h"
#include "core/ndi/rom_file.h"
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

void PolarisEmulator::State::cmdPhsr(const std::string& /*m*/, std::string_view p, double now,
                                     std::vector<std::uint8_t>* out) {
  std::uint32_t what = 0;
  if (!p.empty() && !parseHexExact(p, 2, &what)) return emitError(0x07, now, out);
  if (what > 4) return emitError(0x23, now, out);
  std::string t;
  int n = 0;
  for (std::size_t i = 0; i < handles.size(); ++i) {
    const Handle& h = handles[i];
    const bool pick =
        h.allocated && (what == 0 || (what == 2 && !h.initialised) ||
                        (what == 3 && h.initialised && !h.enabled) || (what == 4 && h.enabled));
    if (!pick) continue;
    char b[8];
    std::snprintf(b, sizeof b, "%02X%03X", static_cast<unsigned>(kFirstHandle + i), portStatus(h));
    t += b;
    ++n;
  }
  return emitText(hex2(static_cast<unsigned>(n)) + t, now, out);
}

void PolarisEmulator::State::cmdPhrq(const std::string& /*m*/, std::string_view /*p*/, double now,
                                     std::vector<std::uint8_t>* out) {
  for (std::size_t i = 0; i < handles.size(); ++i) {
    if (handles[i].allocated) continue;
    handles[i] = Handle{};
    handles[i].allocated = true;
    handles[i].srom.assign(kSromBytes, 0);
    return emitText(hex2(static_cast<unsigned>(kFirstHandle + i)), now, out);
  }
  return emitError(0x2D, now, out);
}

void PolarisEmulator::State::cmdPvwr(const std::string& /*m*/, std::string_view p, double now,
                                     std::vector<std::uint8_t>* out) {
  if (p.size() != 6 + 128) return emitError(0x07, now, out);
  std::uint32_t address = 0;
  if (!parseHexExact(p.substr(2, 4), 4, &address)) return emitError(0x07, now, out);
  std::vector<std::uint8_t> data(64);
  for (std::size_t i = 0; i < 64; ++i) {
    std::uint32_t b = 0;
    if (!parseHexExact(p.substr(6 + 2 * i, 2), 2, &b)) return emitError(0x07, now, out);
    data[i] = static_cast<std::uint8_t>(b);
  }
  Handle* h = handleAt(p.substr(0, 2));
  if (!h) return emitError(0x08, now, out);
  if (address + 64 > kSromBytes) return emitError(0x23, now, out);
  std::copy(data.begin(), data.end(), h->srom.begin() + address);
  h->written_end = std::max<std::size_t>(h->written_end, address + 64);
  h->initialised = h->enabled = false;  // a new definition needs PINIT again
  scene.valid = false;
  return emitText("OKAY", now, out);
}

void PolarisEmulator::State::cmdPinit(const std::string& /*m*/, std::string_view p, double now,
                                      std::vector<std::uint8_t>* out) {
  if (p.size() != 2) return emitError(0x07, now, out);
  Handle* h = handleAt(p);
  if (!h) return emitError(0x08, now, out);
  if (h->written_end == 0) return emitError(0x13, now, out);
  const std::size_t size = std::max(h->written_end, ndi::kRomSize);
  try {
    h->def = ndi::parseRom(std::vector<std::uint8_t>(h->srom.begin(), h->srom.begin() + size),
                           "port handle " + std::string(p));
  } catch (const InputError&) {
    return emitError(0x40, now, out);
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
  return emitText("OKAY", now, out);
}

void PolarisEmulator::State::cmdPena(const std::string& /*m*/, std::string_view p, double now,
                                     std::vector<std::uint8_t>* out) {
  if (p.size() != 3) return emitError(0x07, now, out);
  Handle* h = handleAt(p.substr(0, 2));
  if (!h) return emitError(0x08, now, out);
  if (p[2] != 'D' && p[2] != 'S' && p[2] != 'B') return emitError(0x09, now, out);
  if (!h->initialised) return emitError(0x0E, now, out);
  h->enabled = true;
  h->priority = p[2];
  scene.valid = false;
  return emitText("OKAY", now, out);
}

void PolarisEmulator::State::cmdPdisOrPhf(const std::string& m, std::string_view p, double now,
                                          std::vector<std::uint8_t>* out) {
  if (p.size() != 2) return emitError(0x07, now, out);
  Handle* h = handleAt(p);
  if (!h) return emitError(0x08, now, out);
  if (m == "PDIS") {
    if (!h->initialised) return emitError(0x0E, now, out);
    h->enabled = false;
  } else {
    *h = Handle{};
  }
  scene.valid = false;
  return emitText("OKAY", now, out);
}

void PolarisEmulator::State::cmdPhinf(const std::string& /*m*/, std::string_view p, double now,
                                      std::vector<std::uint8_t>* out) {
  std::uint32_t mode = 0x0001;
  if (p.size() != 2 && !(p.size() == 6 && parseHexExact(p.substr(2), 4, &mode)))
    return emitError(0x07, now, out);
  Handle* h = handleAt(p.substr(0, 2));
  if (!h) return emitError(0x08, now, out);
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

}  // namespace romscope::sim
