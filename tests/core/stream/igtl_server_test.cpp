// The server over real loopback sockets: the address, several clients, the rate, the queries,
// header-v2 messages skipped by their raw BODY_SIZE.
#include <doctest/doctest.h>

#include "core/stream/igtl_messages.h"
#include "tests/core/stream/igtl_fixture.h"
#include "tests/core/stream/igtl_test_client.h"

using namespace romscope;
using namespace romscope::test;

namespace {

constexpr int kMessagesPerFrame = 6;  // 3 TRANSFORM + 3 STRING (TDATA only when asked)

std::vector<std::uint8_t> query(const std::string& type, const std::string& name = "") {
  return packIgtlMessage(type, name, 0);
}

// A header-v2 STATUS as 3D Slicer sends first: extended header, content, metadata.
std::vector<std::uint8_t> sliceFirstMessage() {
  std::vector<std::uint8_t> body(12 + 30 + 10, 0x5a);  // ext header + STATUS + metadata
  std::vector<std::uint8_t> m = packIgtlMessage("STATUS", "", 0, body);
  m[0] = 0;
  m[1] = 2;  // V = 2: what 1.11's MessageHeader::Unpack() refuses
  return m;
}

}  // namespace

TEST_CASE("--igtl values: [HOST:]PORT, loopback unless a host is given") {
  CHECK(parseIgtlEndpoint("18944").host == "127.0.0.1");
  CHECK(parseIgtlEndpoint("18944").port == 18944);
  CHECK(parseIgtlEndpoint("0.0.0.0:18000").host == "0.0.0.0");
  CHECK(parseIgtlEndpoint("0.0.0.0:18000").port == 18000);
  CHECK(parseIgtlEndpoint("[::1]:5").host == "::1");
  for (const char* bad : {"", "abc", "70000", "-1", ":18944", "host:", "18944x"})
    CHECK_THROWS_AS(parseIgtlEndpoint(bad), IgtlError);
}

TEST_CASE("it listens on loopback; a port in use is a clear error") {
  IgtlServer server(loopbackAnyPort());
  CHECK(server.port() > 0);
  CHECK(server.address() == "127.0.0.1:" + std::to_string(server.port()));
  IgtlServerOptions same;
  same.endpoint.port = server.port();
  try {
    IgtlServer second(same);
    FAIL("a second server bound the same port");
  } catch (const IgtlError& e) {
    CHECK(std::string(e.what()).find("in use") != std::string::npos);
  }
}

TEST_CASE("two clients at once get every frame, in order, with correct CRCs and values") {
  IgtlServerOptions options = loopbackAnyPort();
  options.queue_frames = 1000;
  IgtlServer server(options);
  TestClient a(server.port()), b(server.port());
  REQUIRE(a.connected());
  REQUIRE(b.connected());
  REQUIRE(waitUntil([&] { return server.stats().clients.size() == 2; }));
  constexpr std::uint32_t kFrames = 50;
  for (std::uint32_t i = 0; i < kFrames; ++i) server.publish(syntheticFrame(i));
  for (TestClient* c : {&a, &b}) {
    for (std::uint32_t i = 0; i < kFrames; ++i)
      for (int m = 0; m < kMessagesPerFrame; ++m) {
        const auto r = c->read();
        REQUIRE(r);
        CHECK(r->crc_ok);
        CHECK(r->header.version == 1);
        CHECK(igtlTimestampToNs(r->header.timestamp) / 1000 ==
              syntheticFrame(i).timestamp_ns / 1000);
        if (r->header.name == "DistalToTracker") {
          auto t = unpackWithLibrary<igtl::TransformMessage>(*r);
          REQUIRE(t.IsNotNull());
          igtl::Matrix4x4 mat;
          t->GetMatrix(mat);
          CHECK(mat[0][3] == doctest::Approx(i));
        }
        if (r->header.name == "Angle3") {
          auto s = unpackWithLibrary<igtl::StringMessage>(*r);
          REQUIRE(s.IsNotNull());
          CHECK(std::stod(s->GetString()) == doctest::Approx(i + 2));
        }
      }
  }
  const IgtlServerStats s = server.stats();
  REQUIRE(s.clients.size() == 2);
  for (const auto& c : s.clients) {
    CHECK(c.frames_sent == kFrames);
    CHECK(c.messages_sent == kFrames * kMessagesPerFrame);
    CHECK(c.dropped == 0);
  }
}

TEST_CASE("--igtl-rate thins the stream by tracker time") {
  IgtlServerOptions options = loopbackAnyPort();
  options.rate_hz = 50;
  options.queue_frames = 1000;
  IgtlServer server(options);
  TestClient c(server.port());
  REQUIRE(waitUntil([&] { return server.hasClients(); }));
  for (std::uint32_t i = 0; i < 800; ++i) server.publish(syntheticFrame(i));  // 2 s at 400 Hz
  REQUIRE(waitUntil([&] { return server.stats().clients.at(0).queued == 0; }));
  const IgtlServerStats s = server.stats();
  CHECK(s.frames_published == 800);
  CHECK(s.clients.at(0).frames_sent == 100);
  CHECK(s.frames_thinned == 700);
  // the frames sent are 20 ms apart in tracker time
  std::uint64_t last = 0;
  for (int n = 0; n < 100 * kMessagesPerFrame; ++n) {
    const auto r = c.read();
    REQUIRE(r);
    const std::uint64_t t = igtlTimestampToNs(r->header.timestamp);
    if (last != 0 && t != last)
      CHECK(static_cast<double>(t - last) == doctest::Approx(20e6).epsilon(0.01));
    last = t;
  }
}

TEST_CASE("Slicer's header-v2 STATUS is skipped; GET_, STT_ and STP_ are answered") {
  IgtlServer server(loopbackAnyPort());
  TestClient c(server.port());
  REQUIRE(waitUntil([&] { return server.hasClients(); }));
  server.publish(syntheticFrame(1));
  for (int m = 0; m < kMessagesPerFrame; ++m) REQUIRE(c.read());

  REQUIRE(c.send(sliceFirstMessage()));
  REQUIRE(c.send(query("GET_CAPABIL")));  // answered: the stream stayed in step
  auto r = c.read();
  REQUIRE(r);
  CHECK(r->header.type == "CAPABILITY");
  CHECK(r->crc_ok);
  CHECK(r->header.body_size % 12 == 0);  // N × TYPE[12]
  CHECK(std::string(reinterpret_cast<const char*>(r->body().data())) == "TRANSFORM");

  REQUIRE(c.send(query("GET_TRANS", "ProximalToTracker")));
  r = c.read();
  REQUIRE(r);
  CHECK(r->header.type == "TRANSFORM");
  CHECK(r->header.name == "ProximalToTracker");
  CHECK(r->header.body_size == 48);

  REQUIRE(c.send(query("GET_STRING", "NoSuchAngle")));  // none: an empty body of the type
  r = c.read();
  REQUIRE(r);
  CHECK(r->header.type == "STRING");
  CHECK(r->header.name == "NoSuchAngle");
  CHECK(r->header.body_size == 0);

  // STT_TDATA (TrackingDataClient's way): RTS_TDATA, then TDATA with every frame
  std::vector<std::uint8_t> stt_body(36, 0);
  REQUIRE(c.send(packIgtlMessage("STT_TDATA", "TDataClient", 0, stt_body)));
  r = c.read();
  REQUIRE(r);
  CHECK(r->header.type == "RTS_TDATA");
  REQUIRE(c.send(query("STP_STRING")));
  r = c.read();
  REQUIRE(r);
  CHECK(r->header.type == "RTS_STRING");
  server.publish(syntheticFrame(2));
  std::vector<std::string> types;
  for (int m = 0; m < 4; ++m) {
    r = c.read();
    REQUIRE(r);
    types.push_back(r->header.type);
  }
  CHECK(types == std::vector<std::string>{"TRANSFORM", "TRANSFORM", "TRANSFORM", "TDATA"});
  CHECK(!c.read(100));  // no STRING after STP_STRING

  const IgtlClientStats s = server.stats().clients.at(0);
  CHECK(s.skipped == 1);  // the v2 STATUS
  CHECK(s.requests == 5);
  CHECK(s.types == (kIgtlTransform | kIgtlStatus | kIgtlTdata));
}

TEST_CASE("a client that disconnects is removed; the others go on") {
  IgtlServer server(loopbackAnyPort());
  TestClient stays(server.port());
  {
    TestClient leaves(server.port());
    REQUIRE(waitUntil([&] { return server.stats().clients.size() == 2; }));
  }
  REQUIRE(waitUntil([&] { return server.stats().clients.size() == 1; }));
  server.publish(syntheticFrame(3));
  for (int m = 0; m < kMessagesPerFrame; ++m) REQUIRE(stays.read());
  CHECK(server.stats().clients_served == 2);
}
