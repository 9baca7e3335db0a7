// Presentation mode on a small projector (1280x720): an angle name or range too wide for its cell
// is drawn with the label face loaded at a smaller size, at that size, not a large face scaled down
// by the texture's filtering (blurred strokes at the back of the room). Both languages, every
// joint.
#include <doctest/doctest.h>

#include "app/gui/app.h"
#include "app/gui/fonts.h"
#include "offscreen_options.h"

using namespace romscope;
using namespace romscope::app;

TEST_CASE("presentLabelFace: the largest step that fits, the smallest scaled when none does") {
  UiFonts fonts;
  ImFont faces[4];
  for (std::size_t i = 0; i < 4; ++i) fonts.present_label_steps[i] = &faces[i];
  fonts.present_label = &faces[0];
  CHECK(presentLabelFace(fonts, 1.0f).font == &faces[0]);
  CHECK(presentLabelFace(fonts, 1.0f).scale == 1.0f);
  CHECK(presentLabelFace(fonts, 0.9f).font == &faces[1]);   // 0.8 of the size
  CHECK(presentLabelFace(fonts, 0.81f).font == &faces[2]);  // 0.8 leaves no 2 % to spare
  CHECK(presentLabelFace(fonts, 0.7f).font == &faces[2]);
  CHECK(presentLabelFace(fonts, 0.7f).scale == 1.0f);
  const LabelFace tiny = presentLabelFace(fonts, 0.4f);
  CHECK(tiny.font == &faces[3]);
  CHECK(tiny.scale == doctest::Approx(0.8f));  // 0.4 of the size from the 0.5 step
  fonts.present_label_steps = {};              // no steps loaded (no DejaVu): the one face, scaled
  CHECK(presentLabelFace(fonts, 0.6f).font == &faces[0]);
  CHECK(presentLabelFace(fonts, 0.6f).scale == doctest::Approx(0.6f));
}

TEST_CASE("presentation mode at 1280x720: every label at its atlas size, none past its cell") {
  for (const Joint joint : {Joint::Ankle, Joint::Shoulder, Joint::Wrist})
    for (const Language language : {Language::English, Language::Chinese}) {
      AppOptions o = test::offscreenScripted(1280, 720, /*present=*/true);
      o.joint = joint;
      o.language = language;
      App app(o);
      for (int i = 0; i < 150; ++i) app.frame();
      CAPTURE(std::string(jointName(joint)));
      CAPTURE(static_cast<int>(language));
      REQUIRE(app.fonts().present_label_steps[3] != nullptr);
      const PresentationMetrics& m = app.presentationMetrics();
      CHECK(m.angles_drawn == 3);
      CHECK(m.label_texture_scale == 1.0f);  // sharp: drawn at the size it was rasterised at
      CHECK(m.text_overflow_px <= 0.5f);
      CHECK(m.label_glyph_height >= 16.0f);
    }
}
