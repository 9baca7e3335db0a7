#pragma once
// The visualiser's states the layout tests draw (issue 19 items 6 and 9): the exam, the examiner's
// calibration session (the Calibration panel with its pointer section), the exam once that
// calibration is applied, and the shoulder with the store's panels open.
#include <filesystem>
#include <string>
#include <vector>

#include "app/gui/app.h"
#include "run_romscope.h"

namespace romscope::test {

struct ClipScenario {
  const char* name;
  Joint joint = Joint::Elbow;
  bool examiner_calibrates = false;
  bool store = false;             // the Subject and History panels open
  double rate_hz = 15;            // virtual seconds per frame = 1 / this
  int first_frames = 120;         // before the first look
  bool until_calibrated = false;  // go on until the examiner's calibration is applied
};

inline const std::vector<ClipScenario>& clipScenarios() {
  static const std::vector<ClipScenario> all = {
      {"the elbow exam", Joint::Elbow, false, false, 15, 150, false},
      {"the examiner calibrates", Joint::Elbow, true, false, 30, 90, false},
      {"calibrated by the examiner", Joint::Elbow, true, false, 10, 60, true},
      {"the shoulder, the store's panels", Joint::Shoulder, false, true, 15, 150, false},
  };
  return all;
}

inline app::AppOptions scenarioOptions(const ClipScenario& s, int w, int h) {
  app::AppOptions o;
  o.width = w;
  o.height = h;
  o.offscreen = true;
  o.scripted = true;
  o.scripted_rate_hz = s.rate_hz;
  o.joint = s.joint;
  o.examiner_calibrates = s.examiner_calibrates;
  o.db = (scratchDir() / "clip_store.db").string();
  return o;
}

inline void prepare(const ClipScenario& s, app::App* app) {
  if (!s.store) return;
  app->panels().show_subject = true;
  app->panels().show_history = true;
  app->panels().layout_dirty = true;
}

// Frames until the state to look at; later calls (the other language) draw a few more.
inline void runScenario(const ClipScenario& s, app::App* app, bool first) {
  for (int i = 0; i < (first ? s.first_frames : 3); ++i) app->frame();
  if (!first || !s.until_calibrated) return;
  for (int i = 0; i < 4000 && !app->session().calibrated(); ++i) app->frame();
  REQUIRE(app->session().calibrated());
  for (int i = 0; i < 10; ++i) app->frame();
}

}  // namespace romscope::test
