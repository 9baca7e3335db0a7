// Debian's own example client (openigtlink-examples: Receiver/ReceiveClient.cxx, built unchanged
// as romscope_igtl_receive_client) reads the stream: it unpacks every TRANSFORM, STRING and
// STATUS with CRC checking and prints them. It loops for ever and exits 0 when the server closes
// the connection, so the test ends the server after N frames and reads what it printed.
#include <fcntl.h>
#include <fstream>
#include <signal.h>
#include <spawn.h>
#include <sstream>
#include <sys/wait.h>

#include <doctest/doctest.h>

#include "tests/core/stream/igtl_fixture.h"

using namespace romscope;
using namespace romscope::test;

namespace {

int countOf(const std::string& text, const std::string& what) {
  int n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// Waits for the child up to seconds; kills it after that. Its exit code, or -1.
int waitChild(pid_t pid, double seconds) {
  int status = 0;
  const bool exited = waitUntil([&] { return ::waitpid(pid, &status, WNOHANG) == pid; },
                                std::chrono::milliseconds(static_cast<int>(seconds * 1000)));
  if (!exited) {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &status, 0);
    return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST_CASE("Debian's ReceiveClient reads every message with a correct CRC") {
#ifndef ROMSCOPE_IGTL_RECEIVE_CLIENT
  MESSAGE("openigtlink-examples is not installed: ReceiveClient not built, test skipped");
#else
  auto server = std::make_unique<IgtlServer>(loopbackAnyPort());
  const std::string log = "/tmp/romscope_receive_client_" + std::to_string(::getpid()) + ".txt";
  const std::string port = std::to_string(server->port());
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  std::string exe = ROMSCOPE_IGTL_RECEIVE_CLIENT, host = "127.0.0.1";
  char* argv[] = {exe.data(), host.data(), const_cast<char*>(port.c_str()), nullptr};
  pid_t pid = 0;
  REQUIRE(posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv, environ) == 0);
  posix_spawn_file_actions_destroy(&actions);

  REQUIRE(waitUntil([&] { return server->hasClients(); }));
  constexpr int kFrames = 20;
  for (int i = 0; i < kFrames; ++i) {
    IgtlFrame f = syntheticFrame(static_cast<std::uint32_t>(i));
    if (i == 10) {  // one invalid frame: a STATUS, no joint, no angles
      f.valid = false;
      f.joint.valid = false;
      f.angles.clear();
      f.send_status = true;
      f.status_reason = "occluded";
      f.status_text = "distal carrier: 2 markers visible";
    }
    server->publish(f);
  }
  REQUIRE(waitUntil([&] { return server->stats().clients.at(0).frames_sent == kFrames; }));
  server.reset();  // closes the connection: ReceiveClient exits
  CHECK(waitChild(pid, 10) == 0);

  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  const std::string out = text.str();
  std::remove(log.c_str());
  CHECK(countOf(out, "Receiving TRANSFORM data type.") == 3 * kFrames - 1);
  CHECK(countOf(out, "Receiving STRING data type.") == 3 * (kFrames - 1));
  CHECK(countOf(out, "Receiving STATUS data type.") == 1);
  CHECK(countOf(out, "Receiving : ") == 0);  // no type it did not know
  // the values, as it printed them after its CRC check passed
  CHECK(countOf(out, "String: 21.00") == 1);  // frame 19, angle 3
  CHECK(countOf(out, "distal carrier: 2 markers visible") == 1);
  CHECK(countOf(out, "Time stamp: 1700000000.") == 6 * (kFrames - 1) + 3);  // every message
  MESSAGE("ReceiveClient printed " << out.size() << " bytes");
#endif
}
