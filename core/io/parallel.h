#pragma once
// Work split over the machine's cores for the file commands (analyze, convert, export): n tasks on
// n threads, joined before the call returns (std::jthread, RAII), the calling thread running one
// of them. An exception leaves its task's thread as the first one by index, rethrown after the
// join, so that a failure is reported as a sequential run would report it.
#include <algorithm>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace romscope {

// requested, or the hardware's threads for 0; at least 1, at most 16.
inline unsigned workerThreads(unsigned requested = 0) {
  const unsigned n = requested ? requested : std::thread::hardware_concurrency();
  return std::clamp(n, 1u, 16u);
}

// task(i) for every i in [0, n), each on its own thread.
template <class Task>
void runInParallel(std::size_t n, const Task& task) {
  std::vector<std::exception_ptr> errors(n);
  const auto run = [&](std::size_t i) {
    try {
      task(i);
    } catch (...) {
      errors[i] = std::current_exception();
    }
  };
  {
    std::vector<std::jthread> threads;
    threads.reserve(n > 0 ? n - 1 : 0);
    for (std::size_t i = 0; i + 1 < n; ++i) threads.emplace_back(run, i);
    if (n > 0) run(n - 1);
  }  // joined here
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace romscope
