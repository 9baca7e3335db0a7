#include "render/plot/marker_view.h"

#include <cmath>

#include <doctest/doctest.h>

using namespace romscope::plot;

TEST_CASE("a point on the camera axis lands at the centre of the view") {
  const OrbitCamera camera = defaultOrbitCamera();
  const ViewProjection vp = makeViewProjection(camera, {100, 50}, {640, 480});
  const ProjectedPoint target = projectPoint(vp, camera.target_mm);
  REQUIRE(target.visible);
  CHECK(target.screen_px.x == doctest::Approx(420.0f).epsilon(1e-4));
  CHECK(target.screen_px.y == doctest::Approx(290.0f).epsilon(1e-4));
  CHECK(target.depth_mm == doctest::Approx(camera.distance_mm).epsilon(1e-4));
  // halfway between camera and target, still on the axis
  const glm::vec3 mid = 0.5f * (cameraPosition(camera) + camera.target_mm);
  const ProjectedPoint m = projectPoint(vp, mid);
  CHECK(m.screen_px.x == doctest::Approx(420.0f).epsilon(1e-3));
  CHECK(m.depth_mm == doctest::Approx(0.5f * camera.distance_mm).epsilon(1e-4));
}

TEST_CASE("the tracker's own view: x right, y up, farther points smaller") {
  OrbitCamera camera;
  camera.target_mm = {0, 0, -1500};
  camera.yaw_rad = camera.pitch_rad = 0;  // on +z, looking down −z
  camera.distance_mm = 1500;              // at the tracker
  const ViewProjection vp = makeViewProjection(camera, {0, 0}, {400, 400});
  const ProjectedPoint right = projectPoint(vp, {100, 0, -1000});
  const ProjectedPoint up = projectPoint(vp, {0, 100, -1000});
  REQUIRE(right.visible);
  REQUIRE(up.visible);
  CHECK(right.screen_px.x > 200);
  CHECK(right.screen_px.y == doctest::Approx(200));
  CHECK(up.screen_px.y < 200);  // screen y grows downwards
  // same lateral offset, twice as far: half the offset on screen, half the radius
  const ProjectedPoint far = projectPoint(vp, {100, 0, -2000});
  CHECK(far.depth_mm == doctest::Approx(2000));
  CHECK(far.screen_px.x - 200 == doctest::Approx(0.5f * (right.screen_px.x - 200)));
  CHECK(projectedRadius(vp, 10, far.depth_mm) ==
        doctest::Approx(0.5f * projectedRadius(vp, 10, right.depth_mm)));
  // focal length from the vertical field of view
  CHECK(vp.focal_px == doctest::Approx(200.0f / std::tan(0.5f * camera.fov_y_rad)));
}

TEST_CASE("points behind the camera are culled and segments clipped to the near plane") {
  OrbitCamera camera;
  camera.target_mm = {0, 0, -1000};
  camera.yaw_rad = camera.pitch_rad = 0;
  camera.distance_mm = 1000;  // camera at the origin
  const ViewProjection vp = makeViewProjection(camera, {0, 0}, {300, 200});
  CHECK_FALSE(projectPoint(vp, {0, 0, 500}).visible);
  CHECK_FALSE(projectPoint(vp, {0, 0, -1}).visible);  // inside the near plane
  CHECK(projectedRadius(vp, 10, -5) == 0);
  glm::vec2 a, b;
  CHECK_FALSE(projectSegment(vp, {0, 0, 100}, {50, 0, 200}, &a, &b));
  REQUIRE(projectSegment(vp, {0, 0, 100}, {100, 0, -1000}, &a, &b));
  CHECK(std::isfinite(a.x));
  CHECK(a.x > b.x);  // the clipped end is nearer, so farther out to the right
}

TEST_CASE("fit to markers frames them, reset restores the default view") {
  MarkerViewState state;
  const MarkerViewMarker markers[] = {
      {{-50, 0, -1400}, 0, "D1"}, {{50, 30, -1450}, 0, "D2"}, {{0, -40, -1500}, 0, "D3"}};
  fitMarkerViewToMarkers(&state, markers);
  CHECK(state.camera.target_mm.z == doctest::Approx(-1450));
  CHECK(state.camera.distance_mm < 1000);
  const ViewProjection vp = makeViewProjection(state.camera, {0, 0}, {400, 300});
  for (const MarkerViewMarker& m : markers) {
    const ProjectedPoint p = projectPoint(vp, m.position_mm);
    REQUIRE(p.visible);
    CHECK(p.screen_px.x > 0);
    CHECK(p.screen_px.x < 400);
    CHECK(p.screen_px.y > 0);
    CHECK(p.screen_px.y < 300);
  }
  fitMarkerViewToMarkers(&state, {});  // nothing to fit: unchanged
  CHECK(state.camera.target_mm.z == doctest::Approx(-1450));
  resetMarkerView(&state);
  CHECK(state.camera.target_mm.z == doctest::Approx(-1675));
}

TEST_CASE("the default view shows the whole measurement volume and the tracker") {
  const MeasurementVolume v;
  const ViewProjection vp = makeViewProjection(defaultOrbitCamera(v), {0, 0}, {640, 480});
  for (const float z : {v.z_near_mm, v.z_far_mm}) {
    const float hx = v.half_width_per_depth * -z, hy = v.half_height_per_depth * -z;
    for (const glm::vec3 corner : {glm::vec3{-hx, -hy, z}, glm::vec3{hx, hy, z},
                                   glm::vec3{-hx, hy, z}, glm::vec3{hx, -hy, z}}) {
      const ProjectedPoint p = projectPoint(vp, corner);
      REQUIRE(p.visible);
      CHECK(p.screen_px.x > 0);
      CHECK(p.screen_px.x < 640);
      CHECK(p.screen_px.y > 0);
      CHECK(p.screen_px.y < 480);
    }
  }
  const ProjectedPoint tracker = projectPoint(vp, {0, 0, 0});
  CHECK(tracker.visible);
  CHECK(tracker.screen_px.y < 480);
  // a marker 1.5 m out is drawn bigger than the 3.5 px floor
  const ProjectedPoint m = projectPoint(vp, {0, 0, -1500});
  CHECK(projectedRadius(vp, MarkerViewState{}.marker_radius_mm, m.depth_mm) > 3.5f);
}

TEST_CASE("labels of markers seen on top of each other take the free places around them") {
  std::vector<LabelRect> placed;
  const glm::vec2 size{20.0f, 14.0f};
  for (int i = 0; i < 4; ++i) {  // four markers 1 px apart: four distinct places
    const auto r = placeLabel(placed, {100.0f + static_cast<float>(i), 100.0f}, 8.0f, size);
    REQUIRE(r);
    for (const LabelRect& o : placed)
      CHECK((r->max.x <= o.min.x || o.max.x <= r->min.x || r->max.y <= o.min.y ||
             o.max.y <= r->min.y));
    placed.push_back(*r);
  }
  CHECK(placed[0].min == glm::vec2(110.0f, 90.0f));  // the usual place: right of it, above
  // a fifth goes one ring further out (drawn with a leader line); when that ring is full too, left
  // out
  const auto fifth = placeLabel(placed, {102.0f, 100.0f}, 8.0f, size);
  REQUIRE(fifth);
  CHECK(fifth->min == glm::vec2(102.0f + 10.0f + 21.0f, 100.0f - 10.0f - 21.0f));
  placed.push_back(*fifth);
  for (int i = 0; i < 3; ++i) placed.push_back(*placeLabel(placed, {102.0f, 100.0f}, 8.0f, size));
  CHECK_FALSE(placeLabel(placed, {102.0f, 100.0f}, 8.0f, size));
  // a marker far away gets the usual place
  const auto far = placeLabel(placed, {300.0f, 100.0f}, 8.0f, size);
  REQUIRE(far);
  CHECK(far->min == glm::vec2(310.0f, 90.0f));
}

TEST_CASE("a label covers no other marker's dot") {
  const glm::vec2 size{20.0f, 14.0f};
  // a marker at (100, 100) with a neighbour's dot where its usual place (right, above) would be
  const std::vector<LabelRect> dots = {{{92, 92}, {108, 108}}, {{112, 86}, {128, 102}}};
  const auto r = placeLabel(dots, {100.0f, 100.0f}, 8.0f, size);
  REQUIRE(r);
  for (const LabelRect& o : dots)
    CHECK(
        (r->max.x <= o.min.x || o.max.x <= r->min.x || r->max.y <= o.min.y || o.max.y <= r->min.y));
  CHECK(r->min == glm::vec2(110.0f, 104.0f));  // right of it, a line lower
}

TEST_CASE("the tracker's marker information: codes 0-3 named and coloured, others unknown") {
  CHECK(trackerMarkerUse(3) == TrackerMarkerUse::Used);
  CHECK(trackerMarkerUse(0) == TrackerMarkerUse::Missing);
  CHECK(trackerMarkerUse(1) == TrackerMarkerUse::MaxAngle);
  CHECK(trackerMarkerUse(2) == TrackerMarkerUse::MaxError);
  CHECK(trackerMarkerUse(0x0F) == TrackerMarkerUse::Unknown);
  CHECK(std::string_view(trackerMarkerUseName(TrackerMarkerUse::Used)) == "used");
  CHECK(std::string_view(trackerMarkerUseName(TrackerMarkerUse::Missing)) == "missing");
  CHECK(trackerMarkerUseColour(TrackerMarkerUse::Used) !=
        trackerMarkerUseColour(TrackerMarkerUse::Missing));
  // markers listed through the last one reported, at least three
  const std::uint8_t four[20] = {3, 0, 3, 3};
  CHECK(trackerMarkersToShow(four, 20) == 4);
  const std::uint8_t none[20] = {};
  CHECK(trackerMarkersToShow(none, 20) == 3);
  const std::uint8_t last[20] = {3, 3, 3, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2};
  CHECK(trackerMarkersToShow(last, 20) == 20);
}
