#pragma once
// One tracker frame as it travels from the acquisition thread to the frame loop
// (docs/architecture.md §1.1): a fixed-size plain record, so the queue never allocates.
#include <array>
#include <chrono>
#include <cstdint>

#include "core/tracking/carrier.h"

namespace romscope {

inline constexpr int kMaxTools = 8;
inline constexpr int kMaxToolMarkers = 20;  // markers A…T of a tool definition

// Marker information codes (reply option 0x0002), one per marker A…T.
inline constexpr std::uint8_t kMarkerMissing = 0, kMarkerMaxAngle = 1, kMarkerMaxError = 2,
                              kMarkerUsed = 3;

struct TrackedTool {
  std::uint8_t handle = 0;
  std::uint8_t status = 0;        // BX handle status: 0x01 valid, 0x02 missing, 0x04 disabled
  bool has_marker_info = false;   // the reply carried option 0x0002 for this tool
  std::uint8_t tool_info = 0;     // 0x01 bad fit, 0x02 too few markers, 0x70 the face used
  std::uint32_t port_status = 0;  // TX/BX port status bits (0x40 out of volume, …)
  std::uint32_t frame = 0;        // the tool's frame number
  // marker i's code in the low nibble of byte i / 2 (i even) or its high nibble (i odd):
  // packed so that eight tools stay inside the queue element
  std::array<std::uint8_t, kMaxToolMarkers / 2> marker_codes{};
  double q[4] = {1, 0, 0, 0};  // rotation quaternion (w, x, y, z), valid tools only
  double t_mm[3] = {0, 0, 0};  // translation, mm
  double error_mm = 0;         // RMS fit error reported by the tracker
  bool valid() const { return status == 0x01; }
  std::uint8_t markerInfo(int i) const {  // 0…15; kMarkerMissing outside 0…19
    if (i < 0 || i >= kMaxToolMarkers) return kMarkerMissing;
    const std::uint8_t b = marker_codes[static_cast<std::size_t>(i / 2)];
    return static_cast<std::uint8_t>(i % 2 ? b >> 4 : b & 0x0F);
  }
  void setMarkerInfo(int i, std::uint8_t code) {
    if (i < 0 || i >= kMaxToolMarkers) return;
    std::uint8_t& b = marker_codes[static_cast<std::size_t>(i / 2)];
    b = static_cast<std::uint8_t>(i % 2 ? (b & 0x0F) | ((code & 0x0F) << 4)
                                        : (b & 0xF0) | (code & 0x0F));
  }
};

// float: the device reports float32 (BX) or 0.01 mm (TX); float resolves 0.25 µm at 2.4 m
struct StrayMarker {
  float x_mm = 0, y_mm = 0, z_mm = 0;
  bool out_of_volume = false;
};

// The host clock of TrackerFrame::host_time_ns and queued_ns: steady, in nanoseconds.
inline std::int64_t steadyNowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

struct TrackerFrame {
  std::uint32_t device_frame = 0;  // the tracker's own frame counter
  std::int64_t host_time_ns = 0;   // steady clock at reception of the reply's last byte
  std::int64_t queued_ns = 0;      // steady clock when the acquisition thread queued it
  std::uint16_t system_status = 0;
  std::uint8_t tool_count = 0;
  std::uint8_t stray_count = 0;      // ≤ kMaxStrays
  std::uint16_t strays_dropped = 0;  // strays the device reported beyond kMaxStrays
  std::array<TrackedTool, kMaxTools> tools{};
  std::array<StrayMarker, kMaxStrays> strays{};
};
static_assert(sizeof(TrackerFrame) <= 1536,
              "TrackerFrame is the queue's element: keep it fixed and small");

}  // namespace romscope
