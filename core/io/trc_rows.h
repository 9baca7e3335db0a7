#pragma once
// The TRC reader's data rows, parsed in chunks on every core (trc_read.cpp's second half): the
// text after the header is cut at line ends into one chunk per thread; each chunk counts its rows,
// then parses them straight into their place in TrcData's arrays. The first error in file order
// is thrown, with its line, exactly as a parse from the top would throw it.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "core/io/trc.h"

namespace romscope {

struct RowLayout {
  std::size_t markers = 0;
  std::size_t fields = 0;  // 2 + 3 × markers
  double scale_to_mm = 1.0;
  const std::vector<std::string>* labels = nullptr;  // for messages
};

struct RowChunk {
  std::string_view text;
  std::size_t first_line_no = 0;  // the line before the chunk's first
  std::size_t rows = 0, first_row = 0;
  std::size_t zero_gaps = 0;
};

// Parses every row of text (which begins after line first_line_no) into data's frame_numbers,
// times_s and coords_mm (resized to the rows found); threads 0 = one per core.
std::vector<RowChunk> parseRowChunks(std::string_view text, std::size_t first_line_no,
                                     const RowLayout& layout, const std::string& source,
                                     unsigned threads, TrcData& data);

}  // namespace romscope
