// Presentation mode: the technician's panels are hidden, the three angles are drawn with digits
// at least 64 px tall at 1080p (in both languages), one plot is shown, and F11's toggle brings
// the panels back. HiDPI: a content scale of 2 doubles the fonts and the widget sizes.
#include <imgui.h>
#include <imgui_internal.h>
#include <tuple>
#include <vector>

#include <doctest/doctest.h>

#include "app/gui/app.h"
#include "app/gui/humanoid_view.h"
#include "offscreen_options.h"

using namespace romscope;
using namespace romscope::app;

namespace {

AppOptions presenting(int w, int h) {
  return test::offscreenScripted(w, h, /*present=*/true);
}

// Whether the ImGui window with this ###id was begun in the last frame.
bool drawn(const char* id) {
  const ImGuiWindow* w = ImGui::FindWindowByName(id);
  return w && w->Active;
}

constexpr const char* kTechnicianPanels[] = {"###device",  "###exam",      "###angles",  "###plots",
                                             "###markers", "###recording", "###teaching"};

}  // namespace

TEST_CASE("presentation mode hides the technician's panels and draws the angles ≥ 64 px tall") {
  App app(presenting(1920, 1080));
  for (int i = 0; i < 240; ++i) app.frame();  // the exam runs: the angles have values
  CHECK(app.glErrors().empty());
  REQUIRE(app.presenting());
  for (const char* id : kTechnicianPanels) {
    CAPTURE(id);
    CHECK_FALSE(drawn(id));
  }
  CHECK(drawn("###present_angles"));
  CHECK(drawn("###present_side"));
  const PresentationMetrics& m = app.presentationMetrics();
  CHECK(m.angles_drawn == 3);
  CHECK(m.plot_drawn);
  CHECK(m.value_digit_height >= 64.0f);  // the glyph of '0' as rasterised
  CHECK(m.value_item_height >= 64.0f);
  CHECK(m.label_glyph_height >= 32.0f);
  // the body fills most of the screen below the angles
  const PanelState& p = app.panels();
  CHECK(p.scene_w * p.scene_h > 0.45 * 1920 * 1080);

  // 中文: the angle names in the large label font have their glyphs (not boxes)
  app.translator().setLanguage(Language::Chinese);
  for (int i = 0; i < 5; ++i) app.frame();
  CHECK(app.glErrors().empty());
  if (app.fonts().cjk) {
    const std::string name = app.session().angleName(0, true);
    unsigned int c = 0;
    ImTextCharFromUtf8(&c, name.c_str(), nullptr);
    CHECK(c > 0x2E80);
    CHECK(app.fonts().present_label->FindGlyphNoFallback(static_cast<ImWchar>(c)) != nullptr);
  }
  CHECK(app.presentationMetrics().value_digit_height >= 64.0f);

  // F11's toggle: the technician's layout returns
  app.setPresenting(false);
  for (int i = 0; i < 3; ++i) app.frame();
  for (const char* id : kTechnicianPanels) {
    CAPTURE(id);
    CHECK(drawn(id));
  }
  CHECK_FALSE(drawn("###present_angles"));
}

TEST_CASE("the technician's layout does not present; --present's option opens presenting") {
  AppOptions o = presenting(1280, 720);
  o.present = false;
  App app(o);
  for (int i = 0; i < 3; ++i) app.frame();
  CHECK_FALSE(app.presenting());
  CHECK(drawn("###device"));
  CHECK_FALSE(drawn("###present_angles"));
}

TEST_CASE("a content scale of 2 (HiDPI) doubles the fonts and the widget sizes") {
  AppOptions o = presenting(1280, 720);
  o.present = false;
  App one(o);
  one.frame();
  const float text_1 = one.fonts().text->FontSize;
  const float padding_1 = ImGui::GetStyle().WindowPadding.x;
  const float frame_1 = ImGui::GetStyle().FramePadding.y;
  one.setContentScale(2.0f);  // what the window's content-scale callback leads to
  for (int i = 0; i < 2; ++i) one.frame();
  CHECK(one.glErrors().empty());
  CHECK(one.contentScale() == 2.0f);
  CHECK(one.fonts().text->FontSize == doctest::Approx(2.0f * text_1));
  CHECK(one.fonts().present_value->FontSize == doctest::Approx(2.0f * kPresentValuePx));
  CHECK(ImGui::GetStyle().WindowPadding.x == doctest::Approx(2.0f * padding_1));
  CHECK(ImGui::GetStyle().FramePadding.y == doctest::Approx(2.0f * frame_1));
}

TEST_CASE("presentation mode: every joint's angle names and ranges fit their cells and the side") {
  // 1280x720 is the tightest size: every joint there, in both languages; at 1080p the ankle,
  // whose names are the longest
  std::vector<std::tuple<int, int, Joint>> cases;
  for (const Joint joint : allJoints()) cases.emplace_back(1280, 720, joint);
  cases.emplace_back(1920, 1080, Joint::Ankle);
  for (const auto& [w, h, joint] : cases)
    for (const Language language : {Language::English, Language::Chinese}) {
      AppOptions o = presenting(w, h);
      o.joint = joint;
      o.language = language;
      App app(o);
      for (int i = 0; i < 150; ++i) app.frame();  // past the neutral: both range lines show
      REQUIRE_FALSE(app.session().rom().extents()[0].empty());
      CAPTURE(w);
      CAPTURE(static_cast<int>(language));
      CAPTURE(std::string(jointName(joint)));
      const PresentationMetrics& m = app.presentationMetrics();
      CHECK(m.angles_drawn == 3);
      CHECK(m.text_overflow_px <= 0.5f);  // no name cut mid-word, no range past the edge
      CHECK(m.label_glyph_height >= (h >= 1080 ? 24.0f : 16.0f));  // shrunk, still readable
    }
}
