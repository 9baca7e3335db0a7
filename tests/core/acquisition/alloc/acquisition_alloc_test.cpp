// 0 heap allocations per frame on the acquisition thread (issue 12's target), counted: this test
// executable replaces the global operator new/delete with counting versions. Only allocations
// made on the acquisition thread are counted (a thread_local flag that the source factory, which
// runs on that thread, sets). The driver tracks the built-in emulator over a real
// pseudo-terminal (the emulator's own thread is not counted); after a warm-up, the count must
// not move over at least 600 delivered frames.
#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <new>

#include <doctest/doctest.h>

#include "core/acquisition/acquisition.h"
#include "core/acquisition/session_source.h"
#include "core/sim/polaris_emulator.h"

namespace {

thread_local bool t_counted = false;  // set on the acquisition thread only
std::atomic<std::uint64_t> g_allocations{0};
std::atomic<std::size_t> g_last_size{0};

void* allocate(std::size_t n) {
  if (t_counted) {
    g_allocations.fetch_add(1, std::memory_order_relaxed);
    g_last_size.store(n, std::memory_order_relaxed);
  }
  return std::malloc(n == 0 ? 1 : n);
}

void* allocateAligned(std::size_t n, std::align_val_t align) {
  if (t_counted) g_allocations.fetch_add(1, std::memory_order_relaxed);
  const auto a = static_cast<std::size_t>(align);
  return std::aligned_alloc(a, (n + a - 1) / a * a);
}

}  // namespace

// GCC sees the inlined malloc behind `new` meet free() in `delete` and warns; they do match here
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

void* operator new(std::size_t n) {
  if (void* p = allocate(n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  if (void* p = allocate(n)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  return allocate(n);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  return allocate(n);
}
void* operator new(std::size_t n, std::align_val_t a) {
  if (void* p = allocateAligned(n, a)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n, std::align_val_t a) {
  if (void* p = allocateAligned(n, a)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}

using namespace romscope;

namespace {

// pops n frames (waiting for each); false if the producer stops delivering
bool popFrames(AcquisitionThread& acq, int n) {
  TrackerFrame f;
  for (int i = 0; i < n; ++i)
    if (!acq.waitPop(&f, 5'000'000)) return false;
  return true;
}

}  // namespace

TEST_CASE("the counting allocator counts the acquisition thread's allocations") {
  // the check below would pass vacuously if the flag or the replacement did nothing
  AcquisitionThread acq([] {
    t_counted = true;
    ndi::SessionConfig sc;
    sc.device = "/nonexistent/tty";
    return std::make_unique<SessionSource>(sc);
  });
  const std::uint64_t before = g_allocations.load();
  acq.start();
  TrackerFrame f;
  AcquisitionEvent e;
  for (int i = 0; i < 500 && !acq.pollEvent(&e); ++i) acq.waitPop(&f, 10'000);
  acq.stop();
  CHECK(g_allocations.load() > before);  // the source, its session, the error text
}

TEST_CASE(
    "steady-state tracking over a pty: 0 heap allocations per frame on the acquisition "
    "thread") {
  sim::EmulatorConfig cfg;
  cfg.time_scale = 10;  // 600 frames/s, so 900 frames take 1.5 s
  auto server = sim::EmulatorServer::startPty(cfg);
  ndi::SessionConfig sc;
  sc.device = server->address();
  sc.rate_hz = 600;
  AcquisitionThread acq([sc] {
    t_counted = true;
    return std::make_unique<SessionSource>(sc);
  });
  acq.start();
  REQUIRE(popFrames(acq, 200));  // warm-up: the session's start-up, buffers grown to size
  const AcquisitionCounters c0 = acq.counters();
  const std::uint64_t before = g_allocations.load();
  REQUIRE(popFrames(acq, 900));
  const std::uint64_t after = g_allocations.load();
  const AcquisitionCounters c1 = acq.counters();
  acq.stop();
  server->stop();
  INFO("last allocation on the acquisition thread: " << g_last_size.load() << " bytes");
  CHECK(c1.reconnects == c0.reconnects);  // steady state: the same link throughout
  CHECK(c1.frames - c0.frames >= 600);
  CHECK(after - before == 0);
}
