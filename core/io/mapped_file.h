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

}  // namespace romscope
