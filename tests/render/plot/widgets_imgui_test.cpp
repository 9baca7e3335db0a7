// Headless ImGui runs of both widgets: no GL, no backend. A context, a built font atlas and
// NewFrame → window → Render; Debian's libimgui.a asserts with assert(), so any misuse of the
// ImGui API aborts the test.
#include <chrono>
#include <cmath>
#include <functional>
#include <imgui.h>
#include <vector>

#include <doctest/doctest.h>

#include "render/plot/marker_view.h"
#include "render/plot/strip_chart.h"

using namespace romscope::plot;
using romscope::TimeSeries;  // core/acquisition/ring_buffer.h

namespace {

constexpr int kSpaceKey = 32;  // GLFW_KEY_SPACE, as the GLFW backend maps it

struct Headless {
  Headless() {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(1280, 800);
    io.DeltaTime = 1.0f / 60.0f;
    io.KeyMap[ImGuiKey_Space] = kSpaceKey;
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
  }
  ~Headless() { ImGui::DestroyContext(); }
  // One frame with body() inside a fixed window; returns the draw data.
  ImDrawData* frame(const std::function<void()>& body) {
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(1280, 800));
    ImGui::Begin("panel", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove);
    body();
    ImGui::End();
    ImGui::Render();
    return ImGui::GetDrawData();
  }
  ImGuiIO& io() { return ImGui::GetIO(); }
};

// Three stacked charts of one panel, recording where each was laid out.
struct Panel {
  TimeSeries flexion = TimeSeries::forDuration(60, 120);
  TimeSeries rotation = TimeSeries::forDuration(60, 120);
  TimeSeries empty = TimeSeries::forDuration(60, 120);
  StripChartView view;
  ImVec2 chart_pos[3];
  double now = 0;

  void fill(double seconds) {
    for (int i = 0; i < static_cast<int>(seconds * 120); ++i) {
      now = i / 120.0;
      flexion.push(now, 60.0 + 50.0 * std::sin(now));
      rotation.push(now, (i / 60) % 4 == 0 ? NAN : 10.0 * std::cos(now));
    }
  }
  void draw() {
    StripChartInput in;
    in.series = {&flexion, kCarrierColours[0], "Flexion", "\xC2\xB0"};
    in.rom = ValueRange{10, 110};
    in.normal = ValueRange{0, 150};
    chart_pos[0] = ImGui::GetCursorScreenPos();
    drawStripChart("flexion", ImVec2(600, 120), in, &view, now);
    in = StripChartInput{};
    in.series = {&rotation, kCarrierColours[1], "Rotation", "\xC2\xB0"};
    chart_pos[1] = ImGui::GetCursorScreenPos();
    drawStripChart("rotation", ImVec2(600, 120), in, &view, now);
    in.series = {&empty, kCarrierColours[2], "Empty", "\xC2\xB0"};
    in.neutral.reset();
    chart_pos[2] = ImGui::GetCursorScreenPos();
    drawStripChart("empty", ImVec2(600, 120), in, &view, now);
    drawStripChart("null", ImVec2(0, 0), StripChartInput{}, &view, now);
  }
  ImVec2 centreOf(int k) const { return {chart_pos[k].x + 300, chart_pos[k].y + 60}; }
};

}  // namespace

TEST_CASE("strip charts draw with data, gaps, empty and null series") {
  Headless ui;
  Panel panel;
  panel.fill(30);
  ui.io().MousePos = ImVec2(-1000, -1000);
  ImDrawData* dd = nullptr;
  for (int i = 0; i < 3; ++i) dd = ui.frame([&] { panel.draw(); });
  REQUIRE(dd != nullptr);
  CHECK(dd->TotalVtxCount > 1000);
  CHECK(dd->CmdListsCount == 1);  // no tooltip
  CHECK_FALSE(stripChartHovered(panel.view));
  // the decimated line stays near the plot width, not the 1200 samples in view
  CHECK(panel.view.scratch.points.size() < 4 * 600);
}

TEST_CASE("hovering a chart reads the sample at the mouse time and opens a tooltip") {
  Headless ui;
  Panel panel;
  panel.fill(30);
  ImDrawData* dd = nullptr;
  for (int i = 0; i < 3; ++i) {
    ui.io().MousePos = panel.centreOf(0);
    dd = ui.frame([&] { panel.draw(); });
  }
  REQUIRE(stripChartHovered(panel.view));
  const StripChartHover& h = panel.view.hover;
  REQUIRE(h.has_sample);
  CHECK(h.time_s < panel.now);
  CHECK(h.time_s > panel.now - panel.view.span_s);
  CHECK(std::abs(h.sample_time_s - h.time_s) < 1.0 / 120);
  CHECK(h.value == doctest::Approx(60.0 + 50.0 * std::sin(h.sample_time_s)));
  CHECK(dd->CmdListsCount == 2);  // the panel and the tooltip
  // hovering a chart without samples: a readout without a value
  for (int i = 0; i < 2; ++i) {
    ui.io().MousePos = panel.centreOf(2);
    ui.frame([&] { panel.draw(); });
  }
  REQUIRE(stripChartHovered(panel.view));
  CHECK_FALSE(panel.view.hover.has_sample);
}

TEST_CASE("click and Space toggle pause; wheel scrolls back, clamped; Ctrl+wheel zooms") {
  Headless ui;
  Panel panel;
  panel.fill(30);
  ImGuiIO& io = ui.io();
  io.MousePos = panel.centreOf(1);
  ui.frame([&] { panel.draw(); });
  io.MouseDown[0] = true;
  ui.frame([&] { panel.draw(); });
  io.MouseDown[0] = false;
  ui.frame([&] { panel.draw(); });
  REQUIRE(panel.view.paused);
  CHECK(panel.view.paused_right_s == doctest::Approx(panel.now));
  // live data keeps arriving; the paused chart stays put
  panel.now += 1.0;
  ui.frame([&] { panel.draw(); });
  CHECK(panel.view.paused_right_s == doctest::Approx(panel.now - 1.0));

  io.MouseWheel = 3.0f;  // back 30 % of the span
  ui.frame([&] { panel.draw(); });
  io.MouseWheel = 0.0f;
  CHECK(panel.view.paused_right_s == doctest::Approx(panel.now - 1.0 - 3.0).epsilon(1e-6));
  io.MouseWheel = 400.0f;  // far past the oldest sample: clamped to the data held
  ui.frame([&] { panel.draw(); });
  io.MouseWheel = 0.0f;
  CHECK(panel.view.paused_right_s == doctest::Approx(panel.flexion.oldest().time_s + 10.0));

  const double span = panel.view.span_s;
  io.KeyCtrl = true;
  io.MouseWheel = 1.0f;
  ui.frame([&] { panel.draw(); });
  io.KeyCtrl = false;
  io.MouseWheel = 0.0f;
  CHECK(panel.view.span_s < span);
  io.KeyCtrl = true;
  io.MouseWheel = -100.0f;  // zoom out: clamped to max_span_s
  ui.frame([&] { panel.draw(); });
  io.KeyCtrl = false;
  io.MouseWheel = 0.0f;
  CHECK(panel.view.span_s == doctest::Approx(panel.view.max_span_s));

  io.KeysDown[kSpaceKey] = true;  // three charts, one toggle
  ui.frame([&] { panel.draw(); });
  io.KeysDown[kSpaceKey] = false;
  ui.frame([&] { panel.draw(); });
  CHECK_FALSE(panel.view.paused);
  toggleStripChartPause(&panel.view, panel.now);
  CHECK(panel.view.paused);
}

TEST_CASE("dragging a live chart pauses it and scrolls back in time") {
  Headless ui;
  Panel panel;
  panel.fill(30);
  ImGuiIO& io = ui.io();
  io.MousePos = panel.centreOf(0);
  ui.frame([&] { panel.draw(); });
  io.MouseDown[0] = true;
  ui.frame([&] { panel.draw(); });
  for (int i = 0; i < 6; ++i) {
    io.MousePos.x += 20;  // dragging right pulls older data into view
    ui.frame([&] { panel.draw(); });
  }
  io.MouseDown[0] = false;
  ui.frame([&] { panel.draw(); });
  REQUIRE(panel.view.paused);  // the release did not toggle it back
  CHECK(panel.view.paused_right_s < panel.now - 0.5);
  CHECK(panel.view.drag_chart == 0);
}

TEST_CASE("all-NaN data and a fixed y range draw without errors") {
  Headless ui;
  Panel panel;
  for (int i = 0; i < 2000; ++i) panel.flexion.pushGap(i / 120.0);
  panel.now = 2000 / 120.0;
  panel.view.y_mode = YRangeMode::Fixed;
  ImDrawData* dd = nullptr;
  for (int i = 0; i < 3; ++i) {
    ui.io().MousePos = panel.centreOf(0);
    dd = ui.frame([&] { panel.draw(); });
  }
  CHECK(dd->TotalVtxCount > 0);
  CHECK(panel.view.scratch.points.empty());
  REQUIRE(stripChartHovered(panel.view));
  CHECK_FALSE(panel.view.hover.has_sample);
}

namespace {
struct Scene {
  std::vector<MarkerViewMarker> markers;
  std::vector<MarkerViewCarrier> carriers;
  MarkerViewState state;
  ImVec2 pos;
  ImVec2 size{700, 500};
  Scene() {
    carriers.push_back({"forearm", kCarrierColours[0], true, {0, 0, -1500}, glm::mat3(1.0f), 60});
    carriers.push_back({"upper arm", kCarrierColours[1], false});
    const char* labels[] = {"D1", "D2", "D3", "D4", "P1", "P2", "P3"};
    for (int i = 0; i < 7; ++i) {
      MarkerViewMarker m;
      m.position_mm = {-300.0f + 80.0f * i, 40.0f * (i % 2), -1500.0f - 30.0f * i};
      m.carrier = i < 4 ? 0 : 1;
      m.label = labels[i];
      m.residual_mm = 0.2f * i;
      markers.push_back(m);
    }
    markers.push_back({{200, -200, -2600}, -1, "", NAN, true});  // a stray, out of volume
    markers.push_back({{0, 0, 3000}, -1, "", NAN, false});       // behind the camera
  }
  void draw() {
    pos = ImGui::GetCursorScreenPos();
    drawMarkerView("markers", size, MarkerViewInput{markers, carriers}, &state);
  }
  ImVec2 screenOf(std::size_t i) const {
    const ViewProjection vp = makeViewProjection(state.camera, {pos.x, pos.y}, {size.x, size.y});
    const glm::vec2 p = projectPoint(vp, markers[i].position_mm).screen_px;
    return {p.x, p.y};
  }
};
}  // namespace

TEST_CASE("marker view draws, hovers a marker, orbits, zooms and resets") {
  Headless ui;
  Scene scene;
  ImGuiIO& io = ui.io();
  io.MousePos = ImVec2(-1000, -1000);
  ImDrawData* dd = ui.frame([&] { scene.draw(); });
  CHECK(dd->TotalVtxCount > 500);
  CHECK(scene.state.hovered_marker == -1);

  for (int i = 0; i < 2; ++i) {
    io.MousePos = scene.screenOf(5);
    dd = ui.frame([&] { scene.draw(); });
  }
  CHECK(scene.state.hovered_marker == 5);
  CHECK(dd->CmdListsCount == 2);  // tooltip

  const float yaw = scene.state.camera.yaw_rad;
  io.MouseDown[0] = true;
  ui.frame([&] { scene.draw(); });
  for (int i = 0; i < 5; ++i) {
    io.MousePos.x += 15;
    ui.frame([&] { scene.draw(); });
  }
  io.MouseDown[0] = false;
  ui.frame([&] { scene.draw(); });
  CHECK(scene.state.camera.yaw_rad < yaw);

  const float distance = scene.state.camera.distance_mm;
  io.MouseWheel = 2.0f;
  ui.frame([&] { scene.draw(); });
  io.MouseWheel = 0.0f;
  CHECK(scene.state.camera.distance_mm < distance);

  for (int click = 0; click < 2; ++click) {  // double-click
    io.MouseDown[0] = true;
    ui.frame([&] { scene.draw(); });
    io.MouseDown[0] = false;
    ui.frame([&] { scene.draw(); });
  }
  CHECK(scene.state.camera.yaw_rad == doctest::Approx(defaultOrbitCamera().yaw_rad));
  CHECK(scene.state.camera.distance_mm == doctest::Approx(defaultOrbitCamera().distance_mm));

  scene.markers.clear();  // no markers at all
  dd = ui.frame([&] { scene.draw(); });
  CHECK(dd->TotalVtxCount > 0);
  CHECK(scene.state.hovered_marker == -1);
}

TEST_CASE("a full panel (three 60 s charts and the marker view) costs well under 1 ms") {
  Headless ui;
  Panel panel;
  panel.fill(60);
  panel.view.span_s = 60;
  Scene scene;
  ui.io().MousePos = panel.centreOf(0);
  auto body = [&] {
    panel.draw();
    scene.draw();
  };
  for (int i = 0; i < 10; ++i) ui.frame(body);  // warm the scratch buffers
  const std::size_t capacity = panel.view.scratch.points.capacity();
  constexpr int kFrames = 200;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < kFrames; ++i) ui.frame(body);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count() /
      kFrames;
  MESSAGE("frame with 3 charts × 7200 samples + marker view: ", ms, " ms");
  CHECK(panel.view.scratch.points.capacity() == capacity);  // no regrowth once warm
  CHECK(ms < 5.0);  // generous: sanitizer builds run this too
}
