#pragma once
// RomscopeChild: the built romscope started as a child process (through /bin/sh, so arguments
// are written as on a command line), its stdout and stderr going to files, so a test can wait for
// a line or a file to appear, send it a signal, and wait for it to exit, each with a deadline
// (tests/support/wait_until.h) instead of a guessed sleep.
#include <csignal>
#include <filesystem>
#include <string>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include "support/run_romscope.h"
#include "support/wait_until.h"

namespace romscope::test {

class RomscopeChild {
 public:
  RomscopeChild(const std::string& args, const std::filesystem::path& dir, const std::string& tag)
      : out_(dir / (tag + ".out")), err_(dir / (tag + ".err")) {
    std::filesystem::remove(out_);
    std::filesystem::remove(err_);
    const std::string cmd = "exec " + std::string(ROMSCOPE_EXE) + " " + args + " >" +
                            out_.string() + " 2>" + err_.string();
    pid_ = ::fork();
    if (pid_ == 0) {
      ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
      ::_exit(127);
    }
  }
  ~RomscopeChild() {
    if (pid_ > 0 && code_ < 0) {  // a test that failed early leaves no process behind
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  RomscopeChild(const RomscopeChild&) = delete;
  RomscopeChild& operator=(const RomscopeChild&) = delete;

  bool started() const { return pid_ > 0; }
  // true once stderr holds `text` (false at the deadline, or when the child ended without it)
  bool waitForErr(const std::string& text) {
    return waitUntil([&] { return fileContains(err_, text) || exited(); }) &&
           fileContains(err_, text);
  }
  void signal(int signal_number) const { ::kill(pid_, signal_number); }
  // The exit code once it has exited (128 + the signal when a signal ended it); -1 at the deadline.
  int waitForExit() {
    waitUntil([&] { return exited(); });
    return code_;
  }
  std::string out() const { return slurp(out_); }
  std::string err() const { return slurp(err_); }

 private:
  bool exited() {
    if (code_ >= 0) return true;
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) != pid_) return false;
    code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return true;
  }

  std::filesystem::path out_, err_;
  pid_t pid_ = -1;
  int code_ = -1;
};

}  // namespace romscope::test
