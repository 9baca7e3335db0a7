#pragma once
// The one home for the files commands write, so that no command destroys what was measured:
// an output that is one of the command's inputs (the same file by any path) is refused, a
// recording is never written over by accident, and every output is written beside its target
// and renamed into place, so a failure or a kill never leaves half a file where a good one was.
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/error/error.h"

namespace romscope {

// An output the command must not write (one of its inputs, an existing recording): a usage
// error, the message says which file and why.
class OutputRefused : public Error {
 public:
  explicit OutputRefused(const std::string& what) : Error(ErrorKind::Usage, what) {}
};

// The same file by device and inode (hard links, symbolic links, "sub/../x" all count); false
// when either does not exist.
bool sameFile(const std::filesystem::path& a, const std::filesystem::path& b);

// Throws OutputRefused when output is one of inputs (empty paths and "-" are skipped), e.g.
// "X.trc is the input FILE: writing the output there would destroy it".
struct NamedInput {
  std::filesystem::path path;
  std::string role;  // "the input", "--carriers", … for the message
};
void refuseOverwritingInput(const std::filesystem::path& output,
                            const std::vector<NamedInput>& inputs);

// Throws OutputRefused when path is an existing file and overwrite is false: recordings are raw
// data that reports cite by hash, so replacing one takes --overwrite. (A FIFO or a device is not
// refused.)
void refuseExistingRecording(const std::filesystem::path& path, bool overwrite);

// A file written as ".NAME.tmpXXXXXX" in the target's folder and renamed onto the target by
// commit() (after fsync of the file, then of the folder). Destroyed without commit, the temporary
// is removed and the target is as it was. A path-based writer (a C library's) may write
// tempPath() itself and then call commit(). Throws InputError naming the target.
class AtomicOutputFile {
 public:
  explicit AtomicOutputFile(std::filesystem::path target);
  ~AtomicOutputFile();
  AtomicOutputFile(const AtomicOutputFile&) = delete;
  AtomicOutputFile& operator=(const AtomicOutputFile&) = delete;

  const std::filesystem::path& target() const { return target_; }
  const std::filesystem::path& tempPath() const { return temp_; }
  std::FILE* stream() { return file_; }  // the open temporary, for writers that take a FILE*
  void write(std::string_view bytes);    // throws InputError on a write failure
  void flush();                          // to the OS (not to disk): what a crash may keep
  void commit();                         // flush, fsync, rename onto the target, fsync the folder
  bool committed() const { return committed_; }

 private:
  [[noreturn]] void fail(const std::string& what) const;
  std::filesystem::path target_, temp_;
  std::FILE* file_ = nullptr;
  bool committed_ = false;
};

// The whole file at once through an AtomicOutputFile.
void writeFileAtomically(const std::filesystem::path& target, std::string_view bytes);

}  // namespace romscope
