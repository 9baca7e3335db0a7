// NDI codec throughput: parseBx on a BX:1801 body with 2 tools and 8 strays (target ≥ 2 million
// frames/s, far above the tracker's 60 Hz), and ReplyFramer feeding and splitting a stream of
// such frames.
#include <cstdint>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "core/ndi/codec.h"

namespace {

using namespace romscope;

TrackerFrame twoToolsEightStrays() {
  TrackerFrame f;
  f.tool_count = 2;
  for (int i = 0; i < 2; ++i) {
    TrackedTool& t = f.tools[static_cast<std::size_t>(i)];
    t.handle = static_cast<std::uint8_t>(0x0A + i);
    t.status = 0x01;
    t.q[0] = 0.9239;
    t.q[3] = 0.3827;
    t.t_mm[0] = 12.34 + i;
    t.t_mm[1] = -56.78;
    t.t_mm[2] = -1500.0;
    t.error_mm = 0.15;
    t.port_status = 0x31;
    t.frame = 1234567;
  }
  f.stray_count = 8;
  for (int i = 0; i < 8; ++i) {
    f.strays[static_cast<std::size_t>(i)] = {static_cast<float>(10 * i), -200.5f,
                                             static_cast<float>(-1800 + i), i == 5};
  }
  return f;
}

constexpr std::uint16_t kOptions = 0x1801;

void BM_BxParse(benchmark::State& state) {
  const std::vector<std::uint8_t> frame = ndi::formatBx(twoToolsEightStrays(), kOptions);
  const std::vector<std::uint8_t> body(frame.begin() + 6, frame.end() - 2);
  TrackerFrame out;
  std::string error;
  for (auto _ : state) {
    const bool ok = ndi::parseBx(body, kOptions, &out, &error);
    benchmark::DoNotOptimize(ok);
    benchmark::DoNotOptimize(out);
    benchmark::ClobberMemory();
  }
  if (out.stray_count != 8 || out.tool_count != 2) state.SkipWithError("parseBx failed");
  state.SetItemsProcessed(state.iterations());
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(body.size()));
  state.counters["body_bytes"] = static_cast<double>(body.size());
}
BENCHMARK(BM_BxParse);

// feed + next for a stream of 64 such frames, in 256-byte reads as a serial port delivers them
void BM_FramerBx(benchmark::State& state) {
  const std::vector<std::uint8_t> frame = ndi::formatBx(twoToolsEightStrays(), kOptions);
  constexpr int kFrames = 64;
  std::vector<std::uint8_t> stream;
  for (int i = 0; i < kFrames; ++i) stream.insert(stream.end(), frame.begin(), frame.end());
  ndi::ReplyFramer framer;
  ndi::ReplyFrame reply;
  std::int64_t frames = 0;
  for (auto _ : state) {
    for (std::size_t at = 0; at < stream.size(); at += 256) {
      const std::size_t n = std::min<std::size_t>(256, stream.size() - at);
      framer.feed(std::span<const std::uint8_t>(stream.data() + at, n));
      while (framer.next(reply)) ++frames;
    }
    benchmark::DoNotOptimize(reply);
  }
  if (frames != state.iterations() * kFrames) state.SkipWithError("framer lost frames");
  state.SetItemsProcessed(frames);
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(stream.size()));
}
BENCHMARK(BM_FramerBx);

// framer + parser together: what the acquisition thread does per BX reply
void BM_FramerBxParse(benchmark::State& state) {
  const std::vector<std::uint8_t> frame = ndi::formatBx(twoToolsEightStrays(), kOptions);
  ndi::ReplyFramer framer;
  ndi::ReplyFrame reply;
  TrackerFrame out;
  std::string error;
  std::int64_t frames = 0;
  for (auto _ : state) {
    framer.feed(frame);
    while (framer.next(reply)) frames += ndi::parseBx(reply.body, kOptions, &out, &error) ? 1 : 0;
    benchmark::DoNotOptimize(out);
  }
  if (frames != state.iterations()) state.SkipWithError("framer or parser lost frames");
  state.SetItemsProcessed(frames);
}
BENCHMARK(BM_FramerBxParse);

}  // namespace
