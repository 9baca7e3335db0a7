// Presentation mode tells the room when the off-axis angles are the carriers' misalignment: the
// emulator's uncalibrated subject wears its carriers 12–38° off the anatomy, so while the elbow
// flexes the carrying angle swings with it. The Live angles panel says so; presenting, the same
// line goes under the ranges, in the room's language, with its glyphs in the atlas.
#include <imgui.h>
#include <imgui_internal.h>
#include <string>

#include <doctest/doctest.h>

#include "app/gui/app.h"
#include "app/gui/fonts.h"
#include "offscreen_options.h"

using namespace romscope;
using namespace romscope::app;

TEST_CASE("presenting, the uncalibrated carriers' cross-talk is said under the ranges") {
  App app(test::offscreenScripted(1920, 1080, /*present=*/true));
  for (int i = 0; i < 30; ++i) app.frame();  // at rest: nothing has swung yet
  CHECK_FALSE(app.presentationMetrics().misalignment_shown);
  CHECK(misalignmentLine(app.session(), app.translator()).empty());
  for (int i = 0; i < 200; ++i) app.frame();  // the elbow flexed: the carrying angle swung
  CHECK(app.presentationMetrics().misalignment_shown);
  CHECK(app.presentationMetrics().plot_drawn);
  const std::string en = misalignmentLine(app.session(), app.translator());
  CHECK(en.find("misaligned") != std::string::npos);
  CHECK(en.find("carrying angle") == 0);

  app.translator().setLanguage(Language::Chinese);
  for (int i = 0; i < 3; ++i) app.frame();
  CHECK(app.presentationMetrics().misalignment_shown);
  if (app.fonts().cjk) {  // every character of the zh line has its glyph in the face drawn
    const std::string zh = misalignmentLine(app.session(), app.translator());
    const ImFont* face = presentLabelFace(app.fonts(), 0.5f).font;
    for (const char* p = zh.c_str(); *p;) {
      unsigned int c = 0;
      p += ImTextCharFromUtf8(&c, p, nullptr);
      CAPTURE(c);
      CHECK(face->FindGlyphNoFallback(static_cast<ImWchar>(c)) != nullptr);
    }
  }
}
