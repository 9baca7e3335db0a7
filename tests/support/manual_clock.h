#pragma once
// ManualClock: a clock a test moves by hand. Give its reader() to a component that takes a clock
// (EmulatorConfig::clock) and time only passes when the test says so, so timers — the
// emulator's disconnect fault, a link's silence — fire at the step the test chose, whatever the
// machine's load. reads() counts how often the component has looked at it: once the count has
// moved on after an advance(), the component has seen the new time.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>

namespace romscope::test {

class ManualClock {
 public:
  double now() const {
    state_->reads.fetch_add(1, std::memory_order_acq_rel);
    return state_->seconds.load(std::memory_order_acquire);
  }
  void advance(double seconds) {
    double t = state_->seconds.load();
    while (!state_->seconds.compare_exchange_weak(t, t + seconds)) {
    }
  }
  std::uint64_t reads() const { return state_->reads.load(std::memory_order_acquire); }
  // A copyable reader sharing this clock's time (the clock may be moved; the state is shared).
  std::function<double()> reader() const {
    return [state = state_] {
      state->reads.fetch_add(1, std::memory_order_acq_rel);
      return state->seconds.load(std::memory_order_acquire);
    };
  }

 private:
  struct State {
    std::atomic<double> seconds{0};
    std::atomic<std::uint64_t> reads{0};
  };
  std::shared_ptr<State> state_ = std::make_shared<State>();
};

}  // namespace romscope::test
