#include "core/io/mapped_file.h"

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fcntl.h>
#include <string>
#include <sys/mman.h>
#include <sys/stat.h>
#include <system_error>
#include <unistd.h>

#include "core/io/input_error.h"

namespace romscope {
namespace {

// Closes the descriptor on every path out of the constructor; the mapping outlives it.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

std::string reason(int err) {
  return err ? std::strerror(err) : "unknown error";
}

}  // namespace

void MappedFile::readAll(int fd, const std::string& source) {
  char buffer[1 << 16];
  while (true) {
    const ::ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      throw InputError(source, "cannot be read: the read failed");
    }
    copy_.append(buffer, static_cast<std::size_t>(n));
  }
  data_ = copy_.data();
  size_ = copy_.size();
}

MappedFile::MappedFile(const std::filesystem::path& path, std::string_view what) {
  const std::string source = path.string();
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(source, "cannot be read: it is a directory, not " + std::string(what));
  const Descriptor file{::open(source.c_str(), O_RDONLY | O_CLOEXEC)};
  if (file.fd < 0) throw InputError(source, "cannot be opened: " + reason(errno));
  struct stat st {};
  if (::fstat(file.fd, &st) != 0) throw InputError(source, "cannot be read: " + reason(errno));
  if (!S_ISREG(st.st_mode)) {
    readAll(file.fd, source);
    return;
  }
  size_ = static_cast<std::size_t>(st.st_size);
  if (size_ == 0) {
    data_ = "";
    return;
  }
  // MAP_POPULATE: the pages are read ahead in one go instead of faulted in one by one
  void* m = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE | MAP_POPULATE, file.fd, 0);
  if (m == MAP_FAILED) throw InputError(source, "cannot be read: " + reason(errno));
  mapping_ = m;
  data_ = static_cast<const char*>(m);
}

MappedFile::~MappedFile() {
  if (mapping_) ::munmap(mapping_, size_);
}

void adviseHugePages(const void* data, std::size_t bytes) {
  constexpr std::uintptr_t kPage = 4096;
  const auto begin = (reinterpret_cast<std::uintptr_t>(data) + kPage - 1) & ~(kPage - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kPage - 1);
#ifdef MADV_HUGEPAGE
  if (end > begin)  // advice only: a kernel without THP refuses it, and nothing changes
    (void)::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#endif
}

}  // namespace romscope
