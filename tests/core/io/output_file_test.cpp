// core/io/output_file.h: the same file by any path, refused outputs, and outputs written beside
// their target and renamed, so a failure never leaves half a file where a good one was.
#include "core/io/output_file.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

#include <doctest/doctest.h>

#include "core/io/recording.h"
#include "input_error_capture.h"

using namespace romscope;
namespace fs = std::filesystem;

namespace {

fs::path freshDir(const char* name) {
  const fs::path d =
      fs::temp_directory_path() / ("romscope_out_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d / "sub");
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void spit(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

std::size_t entries(const fs::path& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

std::string refusal(const std::function<void()>& f) {
  try {
    f();
  } catch (const OutputRefused& e) {
    return e.what();
  }
  return "<not refused>";
}

}  // namespace

TEST_CASE("sameFile: by device and inode, whatever the path") {
  const fs::path d = freshDir("same");
  spit(d / "x.trc", "x");
  spit(d / "y.trc", "x");
  CHECK(sameFile(d / "x.trc", d / "x.trc"));
  CHECK(sameFile(d / "x.trc", d / "sub" / ".." / "x.trc"));
  fs::create_hard_link(d / "x.trc", d / "hard.trc");
  fs::create_symlink(d / "x.trc", d / "soft.trc");
  CHECK(sameFile(d / "x.trc", d / "hard.trc"));
  CHECK(sameFile(d / "soft.trc", d / "x.trc"));
  CHECK_FALSE(sameFile(d / "x.trc", d / "y.trc"));  // same bytes, another file
  CHECK_FALSE(sameFile(d / "x.trc", d / "missing.trc"));
  fs::remove_all(d);
}

TEST_CASE("refuseOverwritingInput names the output, the input and why") {
  const fs::path d = freshDir("refuse");
  spit(d / "x.trc", "x");
  const std::string direct = refusal([&] {
    refuseOverwritingInput(d / "x.trc", {{d / "x.trc", "the input FILE"}});
  });
  CHECK(direct.find("x.trc is the input FILE") != std::string::npos);
  CHECK(direct.find("would destroy it") != std::string::npos);
  const std::string indirect = refusal([&] {
    refuseOverwritingInput(d / "sub" / ".." / "x.trc", {{d / "x.trc", "the input"}});
  });
  CHECK(indirect.find("by another path") != std::string::npos);
  CHECK(refusal([&] {
          refuseOverwritingInput(d / "new.csv", {{d / "x.trc", "the input"}, {"", "none"}});
        }) == "<not refused>");
  CHECK(refusal([&] { refuseOverwritingInput("-", {{"-", "stdin"}}); }) == "<not refused>");
  fs::remove_all(d);
}

TEST_CASE("an existing recording is refused unless overwrite") {
  const fs::path d = freshDir("rec");
  spit(d / "r.rsrec", "old");
  CHECK(refusal([&] { refuseExistingRecording(d / "r.rsrec", false); }).find("--overwrite") !=
        std::string::npos);
  CHECK(refusal([&] { refuseExistingRecording(d / "r.rsrec", true); }) == "<not refused>");
  CHECK(refusal([&] { refuseExistingRecording(d / "new.rsrec", false); }) == "<not refused>");
  // the writer itself refuses, before anything is written
  CHECK(refusal([&] {
          RecordingWriter w(d / "r.rsrec", RecordingHeader{});
        }).find("never written over") != std::string::npos);
  CHECK(slurp(d / "r.rsrec") == "old");
  fs::remove_all(d);
}

TEST_CASE("a recording written over with overwrite replaces the old one only when closed") {
  const fs::path d = freshDir("rec_over");
  const fs::path path = d / "r.rsrec";
  { RecordingWriter first(path, RecordingHeader{"first", "", 60, ""}); }
  const std::string old = slurp(path);
  {
    RecordingWriter second(path, RecordingHeader{"second", "", 60, ""}, true);
    second.append(TrackerFrame{});
    second.flush();
    CHECK(slurp(path) == old);  // still the old one, whole
    second.close();
  }
  CHECK(readRecording(path).header.device == "second");
  CHECK(readRecording(path).frames.size() == 1);
  CHECK(entries(d) == 2);  // r.rsrec and sub/: no temporary left
  fs::remove_all(d);
}

TEST_CASE("AtomicOutputFile: committed, the target is replaced; abandoned, it is as it was") {
  const fs::path d = freshDir("atomic");
  const fs::path target = d / "out.csv";
  spit(target, "old,csv\n");
  ::chmod(target.c_str(), 0640);
  {
    AtomicOutputFile out(target);
    CHECK(out.tempPath().parent_path() == d);
    CHECK(out.tempPath().filename().string().rfind(".out.csv.tmp", 0) == 0);
    out.write("half a ");
    out.flush();
    CHECK(slurp(target) == "old,csv\n");
  }  // destroyed without commit: a failure
  CHECK(slurp(target) == "old,csv\n");
  CHECK(entries(d) == 2);  // out.csv and sub/: the temporary is gone
  {
    AtomicOutputFile out(target);
    std::fputs("new,", out.stream());
    out.write("csv\n");
    out.commit();
    CHECK(out.committed());
  }
  CHECK(slurp(target) == "new,csv\n");
  struct stat st {};
  REQUIRE(::stat(target.c_str(), &st) == 0);
  CHECK((st.st_mode & 0777) == 0640);  // a replaced file keeps its permissions
  CHECK(entries(d) == 2);
  fs::remove_all(d);
}

TEST_CASE("AtomicOutputFile: a path-based writer fills tempPath(), commit renames it") {
  const fs::path d = freshDir("path_writer");
  AtomicOutputFile out(d / "report.pdf");
  spit(out.tempPath(), "%PDF-1.7 written by a C library");
  out.commit();
  CHECK(slurp(d / "report.pdf") == "%PDF-1.7 written by a C library");
  fs::remove_all(d);
}

TEST_CASE("AtomicOutputFile: a target it cannot write says so, naming it") {
  const fs::path d = freshDir("bad");
  CHECK(test::errorOf([&] { AtomicOutputFile out(d / "sub"); }).find("is a folder") !=
        std::string::npos);
  CHECK(test::errorOf([&] {
          writeFileAtomically(d / "no" / "such" / "x.csv", "x");
        }).find("x.csv: cannot be written") != std::string::npos);
  fs::remove_all(d);
}
