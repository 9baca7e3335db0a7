// TRC data rows in parallel chunks (trc_rows.h): count, then parse in place; errors in file order.
#include "core/io/trc_rows.h"

#include <algorithm>
#include <exception>
#include <limits>
#include <optional>

#include "core/io/input_error.h"
#include "core/io/mapped_file.h"
#include "core/io/parallel.h"
#include "core/io/trc_text.h"

namespace romscope {
namespace {

using namespace trc_text;

constexpr std::size_t kMinChunkBytes = 16 * 1024;  // smaller chunks cost more than they save

// What a chunk's parse left for the merge: its first error, and its first and last times for the
// one check that crosses chunks (each row's time is after the previous row's).
struct ChunkOutcome {
  std::exception_ptr error;
  std::size_t error_line = 0;
  bool error_before_time_order = false;  // in the first row's Frame# or Time cell
  std::optional<double> first_time;
  std::size_t first_row_line = 0;
  double last_time = 0;
};

class ChunkParser {
 public:
  ChunkParser(RowChunk& chunk, const RowLayout& layout, const std::string& source, TrcData& data,
              ChunkOutcome& outcome)
      : chunk_(chunk),
        layout_(layout),
        source_(source),
        data_(data),
        outcome_(outcome),
        lines_(chunk.text, chunk.first_line_no) {}

  void parse() {
    std::string_view line;
    std::size_t row = chunk_.first_row;
    while (lines_.next(line)) {
      if (line.empty() || isBlank(line)) continue;
      parseRow(line, row++);
    }
    if (row > chunk_.first_row) outcome_.last_time = data_.times_s[row - 1];
  }

  [[noreturn]] void fail(const std::string& message) const {
    throw InputError(source_, lines_.lineNumber(), message);
  }
  std::size_t lineNumber() const { return lines_.lineNumber(); }

 private:
  void parseRow(std::string_view line, std::size_t row);
  void parseMarker(const char*& p, const char* end, std::size_t m, double* xyz);

  RowChunk& chunk_;
  const RowLayout& layout_;
  const std::string& source_;
  TrcData& data_;
  ChunkOutcome& outcome_;
  LineReader lines_;
};

void ChunkParser::parseRow(std::string_view line, std::size_t row) {
  const std::size_t expected = layout_.fields;
  std::size_t fields = static_cast<std::size_t>(std::count(line.begin(), line.end(), '\t')) + 1;
  if (fields == expected + 1 && trim(line.substr(line.rfind('\t') + 1)).empty()) {
    line = line.substr(0, line.rfind('\t'));  // one extra trailing empty field
    fields = expected;
  }
  const bool first = row == chunk_.first_row;
  if (first) {
    outcome_.first_row_line = lines_.lineNumber();
    outcome_.error_before_time_order = true;
  }
  if (fields != expected) {
    fail("row has " + std::to_string(fields) + " fields, expected " + std::to_string(expected) +
         " (" + fieldDescription(layout_.markers) + ")");
  }
  const char* p = line.data();
  const char* const end = line.data() + line.size();
  auto nextCell = [&]() {
    const char* tab =
        static_cast<const char*>(std::memchr(p, '\t', static_cast<std::size_t>(end - p)));
    const char* cell_end = tab ? tab : end;
    const std::string_view cell(p, static_cast<std::size_t>(cell_end - p));
    p = tab ? tab + 1 : end;
    return cell;
  };
  const std::string_view frame_cell = nextCell();
  long frame = 0;
  if (!parseLong(frame_cell, frame))
    fail("column 1 (Frame#): " + inQuotes(frame_cell) + " is not a frame number");
  const std::string_view time_cell = nextCell();
  double time = 0;
  if (!parseDouble(time_cell, time) || !std::isfinite(time))
    fail("column 2 (Time): " + inQuotes(time_cell) + " is not a finite time");
  if (first) {
    outcome_.first_time = time;  // checked against the previous chunk's last row after the join
    outcome_.error_before_time_order = false;
  } else if (!(time > data_.times_s[row - 1])) {
    fail("time " + formatNumber(time) + " s is not after the previous row's " +
         formatNumber(data_.times_s[row - 1]) + " s");
  }
  double* xyz = data_.coords_mm.data() + row * layout_.markers * 3;
  for (std::size_t m = 0; m < layout_.markers; ++m, xyz += 3) parseMarker(p, end, m, xyz);
  data_.frame_numbers[row] = frame;
  data_.times_s[row] = time;
}

void ChunkParser::parseMarker(const char*& p, const char* end, std::size_t m, double* xyz) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  const std::string& label = (*layout_.labels)[m];
  bool missing[3];
  for (std::size_t a = 0; a < 3; ++a) {
    const char* tab =
        static_cast<const char*>(std::memchr(p, '\t', static_cast<std::size_t>(end - p)));
    const std::string_view cell(p, static_cast<std::size_t>((tab ? tab : end) - p));
    p = tab ? tab + 1 : end;
    missing[a] = false;
    if (cell.empty() || isBlank(cell)) {
      missing[a] = true;
      xyz[a] = kNaN;
      continue;
    }
    double v = 0;
    if (!parseDouble(cell, v)) {
      fail("column " + std::to_string(3 + 3 * m + a) + " (" + axisName(a) + " of marker " +
           inQuotes(label) + "): " + inQuotes(cell) + " is not a number");
    }
    if (std::isnan(v) && isNanText(cell)) {
      missing[a] = true;
      xyz[a] = kNaN;
      continue;
    }
    v *= layout_.scale_to_mm;
    if (!std::isfinite(v) || std::fabs(v) > kMaxAbsCoordMm) {
      fail("column " + std::to_string(3 + 3 * m + a) + " (" + axisName(a) + " of marker " +
           inQuotes(label) + "): " + inQuotes(cell) +
           " is out of range (|value| must be at most 1e6 mm)");
    }
    xyz[a] = v;
  }
  const int n_missing = int(missing[0]) + int(missing[1]) + int(missing[2]);
  if (n_missing != 0 && n_missing != 3) {
    std::string which;
    for (std::size_t a = 0; a < 3; ++a) {
      if (!missing[a]) continue;
      if (!which.empty()) which += " and ";
      which += axisName(a);
    }
    fail("marker " + inQuotes(label) + " has only some of X/Y/Z (" + which +
         (n_missing == 1 ? " is" : " are") + " empty); a missing sample needs all three empty");
  }
  // exactly (0, 0, 0) is how converters that drop the C3D residual write a gap
  if (n_missing == 0 && xyz[0] == 0 && xyz[1] == 0 && xyz[2] == 0) {
    xyz[0] = xyz[1] = xyz[2] = kNaN;
    ++chunk_.zero_gaps;
  }
}

// The text cut after line ends into about `count` equal pieces.
std::vector<RowChunk> cutIntoChunks(std::string_view text, std::size_t count) {
  std::vector<RowChunk> chunks;
  std::size_t begin = 0;
  for (std::size_t k = 1; k <= count && begin < text.size(); ++k) {
    std::size_t end = k == count ? text.size() : text.size() * k / count;
    if (end < text.size()) {
      end = std::max(end, begin);
      const std::size_t nl = text.find('\n', end);
      end = nl == std::string_view::npos ? text.size() : nl + 1;
    }
    if (end > begin) chunks.push_back({text.substr(begin, end - begin)});
    begin = end;
  }
  return chunks;
}

// Lines and non-blank rows of a chunk (a parse must find exactly these rows).
std::pair<std::size_t, std::size_t> countLines(std::string_view text) {
  LineReader lines(text);
  std::string_view line;
  std::size_t rows = 0;
  while (lines.next(line)) rows += line.empty() || isBlank(line) ? 0 : 1;
  return {lines.lineNumber(), rows};
}

// The first error in file order: a chunk's own, or its first row's time against the row before.
void throwFirstError(const std::vector<RowChunk>& chunks, const std::vector<ChunkOutcome>& out,
                     const std::string& source) {
  std::optional<double> previous;
  for (std::size_t k = 0; k < chunks.size(); ++k) {
    const ChunkOutcome& o = out[k];
    const bool own_first = o.error && o.error_line == o.first_row_line && o.error_before_time_order;
    if (previous && o.first_time && !(*o.first_time > *previous) && !own_first) {
      throw InputError(source, o.first_row_line,
                       "time " + formatNumber(*o.first_time) +
                           " s is not after the previous row's " + formatNumber(*previous) + " s");
    }
    if (o.error) std::rethrow_exception(o.error);
    if (chunks[k].rows > 0) previous = o.last_time;
  }
}

}  // namespace

std::vector<RowChunk> parseRowChunks(std::string_view text, std::size_t first_line_no,
                                     const RowLayout& layout, const std::string& source,
                                     unsigned threads, TrcData& data) {
  const std::size_t wanted = std::max<std::size_t>(1, text.size() / kMinChunkBytes);
  std::vector<RowChunk> chunks =
      cutIntoChunks(text, std::min<std::size_t>(workerThreads(threads), wanted));
  std::vector<std::size_t> lines(chunks.size());
  runInParallel(chunks.size(), [&](std::size_t k) {
    std::tie(lines[k], chunks[k].rows) = countLines(chunks[k].text);
  });
  std::size_t line_no = first_line_no, rows = 0;
  for (std::size_t k = 0; k < chunks.size(); ++k) {
    chunks[k].first_line_no = line_no;
    chunks[k].first_row = rows;
    line_no += lines[k];
    rows += chunks[k].rows;
  }
  data.frame_numbers.resize(rows);
  data.times_s.resize(rows);
  reserveHugePages(data.coords_mm, rows * layout.markers * 3);
  data.coords_mm.resize(rows * layout.markers * 3);
  std::vector<ChunkOutcome> outcomes(chunks.size());
  runInParallel(chunks.size(), [&](std::size_t k) {
    ChunkParser parser(chunks[k], layout, source, data, outcomes[k]);
    try {
      parser.parse();
    } catch (const InputError&) {
      outcomes[k].error = std::current_exception();
      outcomes[k].error_line = parser.lineNumber();
    }
  });
  throwFirstError(chunks, outcomes, source);
  return chunks;
}

}  // namespace romscope
