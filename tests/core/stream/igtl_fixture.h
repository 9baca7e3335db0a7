#pragma once
// Frames for the server tests: synthetic ones at a chosen tracker time, and waiting helpers.
#include <chrono>
#include <functional>
#include <thread>

#include "core/stream/igtl_frame.h"
#include "core/stream/igtl_server.h"
#include "support/wait_until.h"

namespace romscope::test {

// Frame i of a 400 Hz stream: two carriers, the joint and three angles (angle k = i + k).
inline IgtlFrame syntheticFrame(std::uint32_t i, double rate_hz = 400) {
  IgtlFrame f;
  f.device_frame = i;
  f.timestamp_ns = 1'700'000'000'000'000'000ull + static_cast<std::uint64_t>(i * 1e9 / rate_hz);
  f.carriers = {{"DistalToTracker", Eigen::Matrix3d::Identity(), {double(i), 0, 0}, true},
                {"ProximalToTracker", Eigen::Matrix3d::Identity(), {0, double(i), 0}, true}};
  f.joint = {"DistalToProximal", Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), true};
  for (int k = 0; k < 3; ++k)
    f.angles.push_back({"Angle" + std::to_string(k + 1), static_cast<double>(i + k)});
  f.valid = true;
  return f;
}

// waitUntil: the shared wait on an event with a deadline (tests/support/wait_until.h)

inline IgtlServerOptions loopbackAnyPort() {
  IgtlServerOptions o;
  o.endpoint.port = 0;
  return o;
}

}  // namespace romscope::test
