#include "core/io/output_file.h"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <random>
#include <sys/stat.h>
#include <unistd.h>

#include "core/io/input_error.h"

namespace romscope {
namespace {

std::string errnoText(int err) {
  return err ? std::strerror(err) : "unknown error";
}

// Six letters or digits, different in each call and process.
std::string randomSuffix() {
  static constexpr char kChars[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
  static std::atomic<unsigned> counter{0};
  std::random_device device;
  std::mt19937 gen(device() ^ (static_cast<unsigned>(::getpid()) << 8) ^ counter.fetch_add(1));
  std::uniform_int_distribution<std::size_t> pick(0, sizeof kChars - 2);
  std::string s(6, 'x');
  for (char& c : s) c = kChars[pick(gen)];
  return s;
}

// The folder's entry is what a rename changes: sync it too, so the new name survives a power cut.
void syncFolder(const std::filesystem::path& folder) {
  const int fd = ::open(folder.empty() ? "." : folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;  // best effort: the file itself is synced
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

bool sameFile(const std::filesystem::path& a, const std::filesystem::path& b) {
  struct stat sa {
  }, sb{};
  if (a.empty() || b.empty() || ::stat(a.c_str(), &sa) != 0 || ::stat(b.c_str(), &sb) != 0)
    return false;
  return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

void refuseOverwritingInput(const std::filesystem::path& output,
                            const std::vector<NamedInput>& inputs) {
  if (output.empty() || output == "-") return;
  for (const NamedInput& in : inputs) {
    if (in.path.empty() || in.path == "-" || !sameFile(output, in.path)) continue;
    const std::string same = in.path == output ? "" : " (" + in.path.string() + " by another path)";
    throw OutputRefused(output.string() + " is " + in.role + same +
                        ": writing the output there would destroy it; name another file");
  }
}

void refuseExistingRecording(const std::filesystem::path& path, bool overwrite) {
  std::error_code ec;  // a FIFO or a device (/dev/null) holds no recording to keep
  if (overwrite || path.empty() || !std::filesystem::is_regular_file(path, ec)) return;
  throw OutputRefused(path.string() +
                      " exists: a recording is never written over (give --overwrite to replace "
                      "it, or name another file)");
}

AtomicOutputFile::AtomicOutputFile(std::filesystem::path target) : target_(std::move(target)) {
  std::error_code ec;
  if (std::filesystem::is_directory(target_, ec)) fail("cannot be written: it is a folder");
  const std::filesystem::path folder = target_.parent_path();
  const std::string name = "." + target_.filename().string() + ".tmp";
  struct stat old {};
  const bool exists = ::stat(target_.c_str(), &old) == 0;
  for (int attempt = 0; attempt < 100 && !file_; ++attempt) {
    temp_ = folder / (name + randomSuffix());
    const int fd = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0) {
      if (errno == EEXIST) continue;
      const int err = errno;
      temp_.clear();
      fail("cannot be written: " + errnoText(err));
    }
    if (exists) ::fchmod(fd, old.st_mode & 07777);  // a replaced file keeps its permissions
    file_ = ::fdopen(fd, "wb");
    if (!file_) {
      const int err = errno;
      ::close(fd);
      std::filesystem::remove(temp_, ec);
      temp_.clear();
      fail("cannot be written: " + errnoText(err));
    }
  }
  if (!file_) fail("cannot be written: no free temporary name beside it");
}

AtomicOutputFile::~AtomicOutputFile() {
  if (file_) std::fclose(file_);
  if (!committed_ && !temp_.empty()) {
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
  }
}

void AtomicOutputFile::fail(const std::string& what) const {
  throw InputError(target_.string(), what);
}

void AtomicOutputFile::write(std::string_view bytes) {
  if (!file_) fail("cannot be written: the file is closed");
  if (!bytes.empty() && std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size())
    fail("write failed: " + errnoText(errno));
}

void AtomicOutputFile::flush() {
  if (file_ && std::fflush(file_) != 0) fail("write failed: " + errnoText(errno));
}

void AtomicOutputFile::commit() {
  if (committed_) return;
  if (!file_) fail("cannot be written: the file is closed");
  flush();
  if (::fsync(::fileno(file_)) != 0) fail("write failed (fsync): " + errnoText(errno));
  std::FILE* f = file_;
  file_ = nullptr;
  if (std::fclose(f) != 0) fail("write failed: " + errnoText(errno));
  if (::rename(temp_.c_str(), target_.c_str()) != 0)
    fail("cannot be written: the rename into place failed: " + errnoText(errno));
  committed_ = true;
  syncFolder(target_.parent_path());
}

void writeFileAtomically(const std::filesystem::path& target, std::string_view bytes) {
  AtomicOutputFile out(target);
  out.write(bytes);
  out.commit();
}

}  // namespace romscope
