#pragma once
// waitUntil(condition, deadline): a test waits for an event — a counter reaching a value, a state,
// a file or a line appearing — instead of sleeping for a guessed time. It returns as soon as the
// condition holds (true) or once the deadline has passed (false, so the test's CHECK fails and
// says what never happened). The deadline is generous (seconds): on a loaded machine the event
// comes late, never wrong; it only bounds how long a broken behaviour makes the test hang.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

namespace romscope::test {

inline constexpr std::chrono::milliseconds kEventDeadline{10000};

template <class Condition>
bool waitUntil(Condition&& condition, std::chrono::milliseconds deadline = kEventDeadline) {
  const auto until = std::chrono::steady_clock::now() + deadline;
  while (!condition()) {
    if (std::chrono::steady_clock::now() >= until) return condition();
    // the one poll interval of the test suite: short against any deadline, long enough that a
    // waiting test leaves the CPU to the threads it waits for
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

// true once `path` exists and contains `text`
inline bool fileContains(const std::filesystem::path& path, const std::string& text) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  const std::string all{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  return all.find(text) != std::string::npos;
}

}  // namespace romscope::test
