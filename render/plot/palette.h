#pragma once
// Colours shared by the plot widgets. Carriers use the Okabe–Ito palette (Okabe & Ito 2008,
// "Color Universal Design"), which stays distinguishable under the common colour-vision
// deficiencies; on the dark ImGui theme its black is replaced by the unlabelled grey.
#include <array>
#include <imgui.h>

namespace romscope::plot {

// Okabe–Ito, black dropped, in the order carriers receive them.
inline constexpr std::array<ImU32, 7> kCarrierColours = {
    IM_COL32(230, 159, 0, 255),    // orange
    IM_COL32(86, 180, 233, 255),   // sky blue
    IM_COL32(0, 158, 115, 255),    // bluish green
    IM_COL32(240, 228, 66, 255),   // yellow
    IM_COL32(0, 114, 178, 255),    // blue
    IM_COL32(213, 94, 0, 255),     // vermillion
    IM_COL32(204, 121, 167, 255),  // reddish purple
};

inline constexpr ImU32 kUnlabelledGrey = IM_COL32(150, 150, 150, 255);
inline constexpr ImU32 kWarningRed = IM_COL32(255, 60, 40, 255);  // out of volume, errors
inline constexpr ImU32 kPlotBackground = IM_COL32(22, 24, 28, 255);
inline constexpr ImU32 kPlotBorder = IM_COL32(90, 90, 100, 255);
inline constexpr ImU32 kGridLine = IM_COL32(255, 255, 255, 28);
inline constexpr ImU32 kAxisText = IM_COL32(200, 200, 205, 255);
inline constexpr ImU32 kNeutralLine = IM_COL32(255, 255, 255, 110);
inline constexpr ImU32 kNormalRangeFill = IM_COL32(120, 200, 140, 22);
inline constexpr ImU32 kNormalRangeLine = IM_COL32(120, 200, 140, 130);
inline constexpr ImU32 kCursorLine = IM_COL32(255, 255, 255, 150);
// Frame triads: the usual x red, y green, z blue.
inline constexpr ImU32 kAxisX = IM_COL32(230, 70, 60, 255);
inline constexpr ImU32 kAxisY = IM_COL32(80, 200, 80, 255);
inline constexpr ImU32 kAxisZ = IM_COL32(70, 130, 240, 255);

// Colour of carrier `index` (−1 = unlabelled); wraps after seven carriers.
inline ImU32 carrierColour(int index) {
  if (index < 0) return kUnlabelledGrey;
  return kCarrierColours[static_cast<std::size_t>(index) % kCarrierColours.size()];
}

// The same colour with alpha a (0..255).
inline ImU32 withAlpha(ImU32 colour, int a) {
  return (colour & ~IM_COL32_A_MASK) | (static_cast<ImU32>(a & 0xff) << IM_COL32_A_SHIFT);
}

}  // namespace romscope::plot
