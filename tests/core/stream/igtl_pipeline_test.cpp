// What is streamed is what the pipeline measured: carrier poses, the joint rotation and the
// clinical angles of a two-carrier knee, and a STATUS when a carrier is hidden.
#include <map>

#include <Eigen/Geometry>
#include <doctest/doctest.h>

#include "core/stream/igtl_frame.h"
#include "core/stream/igtl_server.h"
#include "core/sim/exam_model.h"
#include "tests/core/stream/igtl_fixture.h"
#include "tests/core/stream/igtl_test_client.h"

using namespace romscope;
using namespace romscope::test;

namespace {

CarrierObservation observe(const CarrierDefinition& def, const Eigen::Matrix3d& r,
                           const Eigen::Vector3d& t, int hidden = 0) {
  CarrierObservation o;
  o.count = static_cast<int>(def.markers_mm.size());
  for (int i = 0; i < o.count; ++i) {
    o.position_mm[static_cast<std::size_t>(i)] =
        r * def.markers_mm[static_cast<std::size_t>(i)] + t;
    o.visible[static_cast<std::size_t>(i)] = i >= hidden;
  }
  return o;
}

struct Streamed {
  std::map<std::string, Received> by_name;
};

Streamed readFrame(TestClient& c, int messages) {
  Streamed s;
  for (int m = 0; m < messages; ++m) {
    auto r = c.read();
    REQUIRE(r);
    CHECK(r->crc_ok);
    s.by_name[r->header.name] = *r;
  }
  return s;
}

Eigen::Matrix4d matrixOf(const Received& r) {
  auto t = unpackWithLibrary<igtl::TransformMessage>(r);
  REQUIRE(t.IsNotNull());
  igtl::Matrix4x4 m;
  t->GetMatrix(m);
  Eigen::Matrix4d out;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) out(i, j) = m[i][j];
  return out;
}

}  // namespace

TEST_CASE("the stream carries the pipeline's poses, joint rotation and clinical angles") {
  PipelineConfig config;
  config.preset = jointPreset(Joint::Knee, Side::Right);
  config.sequence = config.preset->sequence;
  config.distal = ExamConfig::defaultDistalCarrier();
  config.proximal = ExamConfig::defaultProximalCarrier();
  MeasurementPipeline pipeline(config);
  const Eigen::Vector3d tp(100, 0, -1500), td(100, -400, -1500);
  pipeline.beginNeutral();
  for (int i = 0; i < 5; ++i) {
    const CarrierObservation p = observe(*config.proximal, Eigen::Matrix3d::Identity(), tp);
    pipeline.addNeutral(observe(config.distal, Eigen::Matrix3d::Identity(), td), &p);
  }
  REQUIRE(pipeline.finishNeutral());

  IgtlServer server(loopbackAnyPort());
  TestClient client(server.port());
  REQUIRE(waitUntil([&] { return server.hasClients(); }));
  IgtlFrameBuilder builder(config);
  CHECK(builder.carrierNames() == std::vector<std::string>{"DistalToTracker", "ProximalToTracker"});
  CHECK(builder.jointName() == "DistalToProximal");
  CHECK(builder.angleNames()[0] == "RKneeFlexion");

  const auto stream = [&](const CarrierObservation& d, const CarrierObservation& p,
                          AngleFrame* angles) {
    *angles = pipeline.process(d, &p);
    const std::array<CarrierPose, 2> poses = {pipeline.solveDistal(d), pipeline.solveProximal(p)};
    server.publish(builder.build(1, steadyNowNs(), poses,
                                 pipeline.jointRotation(poses[0], &poses[1]), *angles));
    return poses;
  };

  const Eigen::Matrix3d bent = Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitX()).matrix() *
                               Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()).matrix();
  const CarrierObservation d = observe(config.distal, bent, td);
  const CarrierObservation p = observe(*config.proximal, Eigen::Matrix3d::Identity(), tp);
  AngleFrame angles;
  const auto poses = stream(d, p, &angles);
  REQUIRE(angles.valid);
  const Streamed s = readFrame(client, 6);
  const Eigen::Matrix4d distal = matrixOf(s.by_name.at("DistalToTracker"));
  CHECK((distal.topLeftCorner<3, 3>() - poses[0].frame).norm() < 1e-5);
  CHECK((distal.topRightCorner<3, 1>() - poses[0].origin_mm).norm() < 1e-3);
  const Eigen::Matrix4d joint = matrixOf(s.by_name.at("DistalToProximal"));
  CHECK((joint.topLeftCorner<3, 3>() - *pipeline.jointRotation(poses[0], &poses[1])).norm() < 1e-5);
  for (int k = 0; k < 3; ++k) {
    auto text = unpackWithLibrary<igtl::StringMessage>(
        s.by_name.at(builder.angleNames()[static_cast<std::size_t>(k)]));
    REQUIRE(text.IsNotNull());
    CHECK(std::abs(std::stod(text->GetString()) - angles.clinical_deg[k]) <= 0.0051);  // %.2f
  }
  CHECK(angles.clinical_deg.cwiseAbs().maxCoeff() > 10);  // a real bend, not zeros

  // the distal carrier hidden: its transform, the joint and the angles go, a STATUS says why
  stream(observe(config.distal, bent, td, 2), p, &angles);
  CHECK(!angles.valid);
  const Streamed hidden = readFrame(client, 2);
  CHECK(hidden.by_name.count("ProximalToTracker") == 1);
  const Received& status = hidden.by_name.at("DistalToProximal");
  CHECK(status.header.type == "STATUS");
  const auto body = status.body();
  CHECK(((body[0] << 8) | body[1]) == 16);  // not present
  CHECK(std::string(body.begin() + 30, body.end()).find("distal carrier") != std::string::npos);

  // visible again: the frame, and a STATUS OK once
  stream(d, p, &angles);
  const Streamed back = readFrame(client, 7);
  CHECK(back.by_name.at("DistalToProximal").header.type == "STATUS");
  stream(d, p, &angles);
  CHECK(readFrame(client, 6).by_name.at("DistalToProximal").header.type == "TRANSFORM");
}
