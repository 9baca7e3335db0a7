#pragma once
// A whole input file as read-only bytes, mapped rather than copied (mmap): the TRC and C3D readers
// parse it in place, so an hour of data is neither copied into a string nor grown by doubling.
// The mapping lives as long as the object (RAII). What cannot be mapped (a pipe, a FIFO,
// /dev/stdin) is read into memory instead.
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace romscope {

class MappedFile {
 public:
  // Throws InputError naming the file, with the messages of json_text::readFile: "cannot be
  // read: it is a directory, not WHAT", "cannot be opened: REASON", "cannot be read: …".
  MappedFile(const std::filesystem::path& path, std::string_view what);
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;

  std::string_view bytes() const { return {data_, size_}; }

 private:
  void readAll(int fd, const std::string& source);
  const char* data_ = nullptr;
  std::size_t size_ = 0;
  void* mapping_ = nullptr;  // null for an empty file or one read into copy_
  std::string copy_;         // a file that cannot be mapped
};

// Asks the kernel to back [data, data + bytes) with transparent huge pages (madvise), for a large
// buffer about to be written for the first time: an hour's coordinate array is then faulted in
// 2 MiB at a time instead of 4 KiB (7,600 faults of some µs each on a VM). Only the whole pages
// inside the range are advised; a no-op where the kernel has no THP.
void adviseHugePages(const void* data, std::size_t bytes);

// v.reserve(n) with the new storage advised for huge pages before anything touches it.
template <class Vector>
void reserveHugePages(Vector& v, std::size_t n) {
  v.reserve(n);
  adviseHugePages(v.data(), v.capacity() * sizeof(*v.data()));
}

}  // namespace romscope
