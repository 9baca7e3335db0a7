// The emulated Polaris: replies on their way out, and the faults put into them (corruption, line
// noise, stalls; see "Faults" at the top of polaris_emulator.cpp).
#include <cctype>
#include <random>
#include <string>
#include <vector>

#include "core/ndi/codec.h"
#include "core/sim/polaris_emulator_state.h"

namespace romscope::sim {

using detail::hex2;

// ---- replies and faults ---------------------------------------------------------------------

void PolarisEmulator::State::releaseDue(double now, std::vector<std::uint8_t>* out) {
  while (!held.empty() && held.front().release_s <= now) {
    out->insert(out->end(), held.front().bytes.begin(), held.front().bytes.end());
    held.pop_front();
  }
}

bool PolarisEmulator::State::chance(double p) {
  if (p <= 0) return false;
  return std::uniform_real_distribution<double>(0, 1)(fault_rng) < p;
}

void PolarisEmulator::State::corrupt(std::vector<std::uint8_t>* r) {
  if (r->size() < 2) return;
  const bool binary = (*r)[0] == 0xC4 && r->size() > 8;
  if (binary) {
    std::uniform_int_distribution<std::size_t> at(6, r->size() - 1);
    std::uniform_int_distribution<int> x(1, 255);
    (*r)[at(fault_rng)] ^= static_cast<std::uint8_t>(x(fault_rng));
    return;
  }
  std::uniform_int_distribution<std::size_t> at(0, r->size() - 2);  // never the final CR
  std::uniform_int_distribution<int> printable(0x20, 0x7E);
  const std::size_t i = at(fault_rng);
  const auto old = static_cast<char>((*r)[i]);
  for (;;) {
    const auto b = static_cast<char>(printable(fault_rng));
    const bool case_change = std::isxdigit(static_cast<unsigned char>(old)) &&
                             std::toupper(static_cast<unsigned char>(b)) ==
                                 std::toupper(static_cast<unsigned char>(old));
    if (b == old || case_change) continue;
    (*r)[i] = static_cast<std::uint8_t>(b);
    return;
  }
}

void PolarisEmulator::State::emit(std::vector<std::uint8_t> reply, double now,
                                  std::vector<std::uint8_t>* out) {
  const FaultConfig& f = config.faults;
  if (chance(f.corrupt_reply_probability)) {
    corrupt(&reply);
    ++counters.corrupted;
  }
  if (chance(f.line_noise_probability)) {
    std::uniform_int_distribution<int> len(1, 8), byte(0, 255);
    std::vector<std::uint8_t> noise(static_cast<std::size_t>(len(fault_rng)));
    for (auto& b : noise) b = static_cast<std::uint8_t>(byte(fault_rng));
    if (chance(0.5)) {
      std::uniform_int_distribution<std::size_t> at(0, noise.size() - 1);
      noise[at(fault_rng)] = '\r';
    }
    reply.insert(reply.begin(), noise.begin(), noise.end());
    ++counters.noise_bursts;
  }
  if (f.stall_ms > 0 && chance(f.stall_probability)) {
    ++counters.stalls;
    held.push_back({now + f.stall_ms / 1000.0, std::move(reply)});
    return;
  }
  if (!held.empty()) {
    held.push_back({now, std::move(reply)});  // behind the stalled one
    return;
  }
  out->insert(out->end(), reply.begin(), reply.end());
}

void PolarisEmulator::State::emitText(const std::string& text, double now,
                                      std::vector<std::uint8_t>* out) {
  const std::string r = ndi::formatAsciiReply(text);
  emit(std::vector<std::uint8_t>(r.begin(), r.end()), now, out);
}

void PolarisEmulator::State::emitError(int code, double now, std::vector<std::uint8_t>* out) {
  emitText("ERROR" + hex2(static_cast<unsigned>(code)), now, out);
}

}  // namespace romscope::sim
