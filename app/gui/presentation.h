#pragma once
// Presentation mode (romscope --present, F11): for a teacher projecting to a room or a demo at a
// stand. The body fills the screen, the three angles are in type readable from the back of a
// room, one plot shows the primary angle, the ROM reached and the normal range are drawn on the
// body, the technician's panels are hidden and the theme is high-contrast. Also the view bar over
// the 3D scene (the clinical planes, the turntable) that both layouts share.
#include <imgui.h>

namespace romscope::app {

struct PanelContext;
class HumanoidView;

enum class UiTheme { Technician, Presentation };
// The style of a theme, its sizes multiplied by the window's content scale (HiDPI).
void applyUiTheme(UiTheme theme, float content_scale);

struct PresentationLayout {
  ImVec2 angles_pos, angles_size;  // the band of large angles across the top
  ImVec2 side_pos, side_size;      // the plot and the ranges' legend on the right
  int scene_x = 0, scene_y = 0, scene_w = 1, scene_h = 1;  // the body: everything else
  // the 3D view goes on upwards behind the (translucent) angle band, this many rows, so the
  // figure is not cut at the band's edge; the camera frames the joint in the rows below it
  int scene_behind_band = 0;
};
PresentationLayout presentationLayout(int width, int height, float content_scale);

// What the last drawPresentation drew, for tests: the angle values' line height (the item rect)
// and the height of a digit's glyph in the font they used, in pixels.
struct PresentationMetrics {
  float value_item_height = 0;
  float value_digit_height = 0;
  float label_glyph_height = 0;
  // the smallest scale a label's atlas glyphs were drawn at (1: every label at its own size, sharp)
  float label_texture_scale = 1.0f;
  bool misalignment_shown = false;  // the uncalibrated carriers' warning, under the ranges
  int angles_drawn = 0;
  bool plot_drawn = false;
  // how far the widest band label or side line reaches past its cell or window, px (≤ 0: all fit)
  float text_overflow_px = -1e9f;
};

// Draws the angles band and the plot for the layout; the App draws the scene in its rect.
PresentationMetrics drawPresentation(PanelContext& ctx, const PresentationLayout& layout);

// The camera's bar: whole body, fit the joint, the close-up, the sagittal, frontal and transverse
// views, the turntable and the presentation toggle. At the top-left of the 3D view in the
// technician's layout; presenting, at the screen's bottom-left corner, over the floor, so that it
// covers neither the figure framed under the angle band nor its axes. Buttons wrap to a second
// row where the view is narrow.
void drawViewBar(PanelContext& ctx, ImVec2 scene_pos, float scene_w, bool* present);

}  // namespace romscope::app
