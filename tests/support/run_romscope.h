#pragma once
// Shared by the command-line tests: run the built romscope with arguments, as a user would from a
// shell, and capture its exit code, standard output and standard error.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace romscope::test {

struct Result {
  int code = -1;
  std::string out, err;
};

// A scratch folder per test process.
inline std::filesystem::path scratchDir() {
  static const std::filesystem::path dir = [] {
    auto d =
        std::filesystem::temp_directory_path() / ("romscope_cli_" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void spit(const std::filesystem::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

// `prefix` goes before the program: "env NAME=VALUE", "setsid -w" (no controlling terminal).
inline Result runRomscope(const std::string& args, const std::string& prefix = "") {
  const auto out = scratchDir() / "stdout.txt", err = scratchDir() / "stderr.txt";
  const std::string cmd = prefix + (prefix.empty() ? "" : " ") + std::string(ROMSCOPE_EXE) + " " +
                          args + " >" + out.string() + " 2>" + err.string();
  const int status = std::system(cmd.c_str());
  Result r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

}  // namespace romscope::test
