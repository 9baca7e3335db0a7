// The whole visualiser in a hidden window under Xvfb/Mesa: frames with every panel open must
// raise no GL error and no ImGui assertion (an assertion aborts the test), show the exam, and
// survive a language switch, a resize and the controls a user reaches for.
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <imgui.h>
#include <string>

#include <doctest/doctest.h>

#include "app/gui/app.h"
#include "app/gui/humanoid_view.h"
#include "run_romscope.h"

using namespace romscope;
using namespace romscope::app;

namespace {

AppOptions scripted(int w = 960, int h = 600) {
  AppOptions o;
  o.width = w;
  o.height = h;
  o.offscreen = true;
  o.scripted = true;
  return o;
}

// Distinct colours in a pixel buffer (coarse): a blank or single-colour frame has few.
int distinctColours(const std::vector<std::uint8_t>& rgba) {
  std::vector<bool> seen(1 << 12);
  int n = 0;
  for (std::size_t i = 0; i + 3 < rgba.size(); i += 4 * 7) {
    const int key = (rgba[i] >> 4) << 8 | (rgba[i + 1] >> 4) << 4 | (rgba[i + 2] >> 4);
    if (!seen[static_cast<std::size_t>(key)]) {
      seen[static_cast<std::size_t>(key)] = true;
      ++n;
    }
  }
  return n;
}

}  // namespace

TEST_CASE("every panel draws for seconds of an exam with no GL error") {
  App app(scripted());
  PanelState& p = app.panels();
  CHECK((p.show_device && p.show_exam && p.show_angles && p.show_plots && p.show_markers &&
         p.show_recording && p.show_teaching));
  for (int i = 0; i < 240; ++i) app.frame();  // 4 s: neutral captured, the exam started
  CHECK(app.glErrors().empty());
  CHECK(app.session().neutralState() == NeutralState::Ready);
  CHECK(app.session().examRunning());
  CHECK(app.session().last().valid);
  const auto pixels = app.readPixels();
  REQUIRE(pixels.size() == 960u * 600u * 4u);
  CHECK(distinctColours(pixels) > 40);
  // the humanoid's elbow is flexed mid-exam: the palette is not the bind pose
  const auto& palette = app.humanoid().palette();
  const int elbow = app.humanoid().mesh().jointIndex("elbow_R");
  REQUIRE(elbow >= 0);
  CHECK(palette[static_cast<std::size_t>(elbow)] != glm::mat4(1.0f));

  // 简体中文 at run time, then a resize (the layout follows the new size)
  app.translator().setLanguage(Language::Chinese);
  for (int i = 0; i < 30; ++i) app.frame();
  CHECK(app.glErrors().empty());
  app.translator().setLanguage(Language::English);
  p.plots.plot_view.paused = true;  // paused plots, scrolled back
  p.plots.plot_view.paused_right_s = 1.0;
  for (int i = 0; i < 30; ++i) app.frame();
  CHECK(app.glErrors().empty());
}

TEST_CASE("changing the exam rebuilds the model and the humanoid follows the joint") {
  App app(scripted(800, 600));
  for (int i = 0; i < 30; ++i) app.frame();
  for (Joint j : allJoints()) {
    ExamSettings s = app.session().settings();
    s.joint = j;
    s.side = j == Joint::Knee ? Side::Left : Side::Right;
    app.session().apply(s);
    for (int i = 0; i < 5; ++i) app.frame();
    CHECK(app.glErrors().empty());
  }
  ExamSettings s = app.session().settings();
  s.custom_sequence = allEulerSequences()[11];
  app.session().apply(s);
  for (int i = 0; i < 5; ++i) app.frame();
  CHECK(app.session().angleName(0, false) == "a1 (Z)");
  CHECK(app.glErrors().empty());
}

TEST_CASE("romscope --screenshot writes the PNG and exits 0") {
  const auto png = test::scratchDir() / "shot.png";
  const test::Result r =
      test::runRomscope("--screenshot " + png.string() + " --frames 90 --size 640x400");
  INFO(r.err);
  CHECK(r.code == 0);
  REQUIRE(std::filesystem::exists(png));
  CHECK(std::filesystem::file_size(png) > 10000);
  const auto knee = test::scratchDir() / "knee.png";
  const test::Result left_knee = test::runRomscope("--screenshot " + knee.string() +
                                                   " --frames 60 --size 640x400 --joint knee "
                                                   "--side left --lang zh");
  INFO(left_knee.err);
  CHECK(left_knee.code == 0);
  CHECK(std::filesystem::exists(knee));
  const test::Result toe = test::runRomscope("--screenshot x.png --joint toe");
  CHECK(toe.code == 2);
  CHECK(toe.err.find("unknown joint \"toe\"") != std::string::npos);
  const test::Result bad = test::runRomscope("--screenshot x.png --size 12by7");
  CHECK(bad.code == 2);
  CHECK(bad.err.find("--size") != std::string::npos);
}

TEST_CASE("romscope --markerset: the subject wears the set's carriers, picked by segment") {
  // forearm listed first: the elbow's proximal (humerus) and distal (forearm) come by segment
  const auto set = test::scratchDir() / "arm_set.json";
  test::spit(set, R"({"carriers": [
    {"name": "fore", "segment": "forearm", "side": "right",
     "markers_mm": [[0, 0, 0], [80, 0, 0], [20, 60, 0], [50, 20, 35]]},
    {"name": "upper", "segment": "humerus", "side": "right",
     "markers_mm": [[0, 0, 0], [0, 70, 0], [-40, 20, 30], [30, 40, 10]]}]})");
  const auto png = test::scratchDir() / "markerset.png";
  const test::Result r = test::runRomscope(
      "--screenshot " + png.string() + " --frames 60 --size 640x400 --markerset " + set.string());
  INFO(r.err);
  CHECK(r.code == 0);
  CHECK(std::filesystem::exists(png));
  const auto one = test::scratchDir() / "one_carrier.json";
  test::spit(one, R"({"carriers": [{"name": "a", "markers_mm": [[0,0,0],[50,0,0],[0,40,0]]}]})");
  const test::Result single = test::runRomscope("--screenshot x.png --carriers " + one.string());
  CHECK(single.code == 1);
  CHECK(single.err.find("needs two carriers") != std::string::npos);
  const test::Result missing = test::runRomscope("--screenshot x.png --carriers /nonexistent.json");
  CHECK(missing.code == 1);
  CHECK(missing.err.find("/nonexistent.json") != std::string::npos);
}

TEST_CASE("romscope bench render prints the figures as JSON") {
  const test::Result r = test::runRomscope("bench render --frames 30 --size 640x400 --json");
  INFO(r.err);
  REQUIRE(r.code == 0);
  for (const char* key : {"\"fps\":", "\"frame_ms_p50\":", "\"frame_ms_p99\":",
                          "\"gpu_skinning_ms\":", "\"cpu_skinning_ms\":", "\"cpu_ms_p99\":"})
    CHECK_MESSAGE(r.out.find(key) != std::string::npos, key);
  CHECK(r.out.find("\"window\":false") != std::string::npos);
  // a real window under the test's X server, each frame ending at its buffer swap
  const test::Result w =
      test::runRomscope("bench render --frames 20 --size 640x400 --json --window");
  INFO(w.err);
  REQUIRE(w.code == 0);
  CHECK(w.out.find("\"window\":true") != std::string::npos);
  CHECK(w.out.find("\"queue_to_screen_ms_p50\":") != std::string::npos);
  CHECK(w.out.find("\"gl_errors\":\"\"") != std::string::npos);
}

TEST_CASE("the default source is the live emulator through the NDI session and the queue") {
  AppOptions o;
  o.width = 800;
  o.height = 600;
  o.offscreen = true;  // not scripted: the emulator on a pty, as `romscope` opens it
  App app(o);
  CHECK(app.source().request().kind == SourceKind::Emulator);
  const auto start = std::chrono::steady_clock::now();
  while (app.session().frames() < 120 &&
         std::chrono::steady_clock::now() - start < std::chrono::seconds(20))
    app.frame();
  CHECK(app.session().frames() >= 120);
  CHECK(app.source().status().state == AcquisitionState::Tracking);
  CHECK(app.source().status().description.find("emulator") != std::string::npos);
  CHECK(app.glErrors().empty());

  // record from the Recording panel's path, then replay it through the Device panel's request
  const auto path = test::scratchDir() / "gui_recording.rsrec";
  app.source().startRecording(path.string());
  const std::uint64_t before = app.session().frames();
  while (app.session().frames() < before + 60 &&
         std::chrono::steady_clock::now() - start < std::chrono::seconds(30))
    app.frame();
  app.source().stopRecording();
  CHECK(std::filesystem::file_size(path) > 1000);
  SourceRequest replay;
  replay.kind = SourceKind::Recording;
  replay.address = path.string();
  app.panels().device.pending_source = replay;
  app.frame();  // applied before drawing
  REQUIRE(app.source().replaying());
  CHECK(app.source().replayRecording()->frames.size() >= 60);
  for (int i = 0; i < 20; ++i) app.frame();
  CHECK(app.glErrors().empty());
}

TEST_CASE("a damaged humanoid asset falls back to the built-in generator") {
  const auto dir = test::scratchDir() / "broken_assets";
  std::filesystem::create_directories(dir);
  test::spit(dir / "humanoid.md5mesh", "MD5Version 10\ncommandline \"\"\nnumJoints 0\n");
  ::setenv("ROMSCOPE_ASSETS", dir.c_str(), 1);
  CHECK(findHumanoidAsset() ==
        std::filesystem::weakly_canonical(dir / "humanoid.md5mesh").string());
  {
    App app(scripted(640, 480));
    CHECK(app.humanoid().mesh().vertices.size() > 5000);
    for (int i = 0; i < 5; ++i) app.frame();
    CHECK(app.glErrors().empty());
  }
  ::unsetenv("ROMSCOPE_ASSETS");
}
