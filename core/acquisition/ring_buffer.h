#pragma once
// Fixed-capacity ring buffers for the live plots (the ImPlot ScrollingBuffer shape): storage is
// allocated once, a push overwrites the oldest sample, indices run oldest-first. UI-free, so the
// session models (app/session) hold them without linking the ImGui widgets (render/plot) that
// draw them.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace romscope {

// A ring of T. Default-constructed it holds nothing and ignores pushes until given a capacity.
template <typename T>
class RingBuffer {
 public:
  RingBuffer() = default;
  explicit RingBuffer(std::size_t capacity) : data_(capacity) {}

  // Drops the contents and reallocates (the only call that allocates after construction).
  void setCapacity(std::size_t capacity) {
    data_.assign(capacity, T{});
    head_ = count_ = 0;
  }

  void push(const T& item) {
    if (data_.empty()) return;
    if (count_ < data_.size()) {
      data_[wrap(head_ + count_)] = item;
      ++count_;
    } else {
      data_[head_] = item;  // full: the oldest slot becomes the newest
      head_ = wrap(head_ + 1);
    }
  }
  void clear() { head_ = count_ = 0; }

  std::size_t size() const { return count_; }
  std::size_t capacity() const { return data_.size(); }
  bool empty() const { return count_ == 0; }
  bool full() const { return count_ == data_.size() && count_ > 0; }

  // i = 0 is the oldest, size() − 1 the newest; no bounds check (like std::vector).
  const T& operator[](std::size_t i) const { return data_[wrap(head_ + i)]; }
  const T& front() const { return (*this)[0]; }
  const T& back() const { return (*this)[count_ - 1]; }

 private:
  std::size_t wrap(std::size_t i) const { return i >= data_.size() ? i - data_.size() : i; }

  std::vector<T> data_;
  std::size_t head_ = 0;   // index of the oldest item in data_
  std::size_t count_ = 0;  // items held
};

struct TimedSample {
  double time_s = 0;
  double value = std::numeric_limits<double>::quiet_NaN();  // NaN = no valid sample (a gap)
};

// One plotted quantity: samples with non-decreasing times, e.g. 60 s × 120 Hz = 7200 samples.
class TimeSeries {
 public:
  TimeSeries() = default;
  explicit TimeSeries(std::size_t capacity) : samples_(capacity) {}
  // Capacity for `seconds` of history at `rate_hz` (at least one sample).
  static TimeSeries forDuration(double seconds, double rate_hz) {
    return TimeSeries(static_cast<std::size_t>(std::max(1.0, std::ceil(seconds * rate_hz))));
  }

  void setCapacity(std::size_t capacity) { samples_.setCapacity(capacity); }

  // A time earlier than the newest sample means the clock restarted: the old samples are dropped
  // so the times stay sorted for lowerBound. NaN value = no valid sample at that time.
  void push(double time_s, double value) {
    if (!samples_.empty() && time_s < samples_.back().time_s) samples_.clear();
    samples_.push({time_s, value});
  }
  void pushGap(double time_s) { push(time_s, std::numeric_limits<double>::quiet_NaN()); }
  void clear() { samples_.clear(); }

  std::size_t size() const { return samples_.size(); }
  std::size_t capacity() const { return samples_.capacity(); }
  bool empty() const { return samples_.empty(); }

  // Oldest-first access.
  const TimedSample& operator[](std::size_t i) const { return samples_[i]; }
  double time(std::size_t i) const { return samples_[i].time_s; }
  double value(std::size_t i) const { return samples_[i].value; }
  const TimedSample& newest() const { return samples_.back(); }
  const TimedSample& oldest() const { return samples_.front(); }

  // First index whose time is ≥ time_s (size() if none): binary search.
  std::size_t lowerBound(double time_s) const {
    std::size_t lo = 0, hi = samples_.size();
    while (lo < hi) {
      const std::size_t mid = lo + (hi - lo) / 2;
      if (samples_[mid].time_s < time_s) {
        lo = mid + 1;
      } else {
        hi = mid;
      }
    }
    return lo;
  }
  // Index of the sample closest in time to time_s (0 if empty: check empty() first).
  std::size_t nearest(double time_s) const {
    if (empty()) return 0;
    const std::size_t i = lowerBound(time_s);
    if (i == 0) return 0;
    if (i == size()) return size() - 1;
    return time_s - time(i - 1) <= time(i) - time_s ? i - 1 : i;
  }

 private:
  RingBuffer<TimedSample> samples_;
};

}  // namespace romscope
