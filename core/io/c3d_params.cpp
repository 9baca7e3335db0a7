// C3D parameter section: groups and parameters as views into the file's bytes.
#include <cmath>
#include <cstdlib>
#include <map>

#include "core/io/c3d_format.h"
#include "core/io/input_error.h"

namespace romscope::c3d {

namespace {

std::string upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) {
    if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  }
  return out;
}

std::string rtrim(std::string_view s) {
  while (!s.empty() && (s.back() == ' ' || s.back() == '\0')) s.remove_suffix(1);
  return std::string(s);
}

class ParameterParser {
 public:
  ParameterParser(std::string_view file, const std::string& source)
      : bytes_(reinterpret_cast<const unsigned char*>(file.data())),
        size_(file.size()),
        file_(file),
        source_(source) {}

  Parameters parse(std::size_t block) {
    const std::size_t start = (block - 1) * kBlockBytes;
    if (block == 0 || start + 4 > size_) {
      fail("the parameter section starts at block " + std::to_string(block) +
           ", past the end of the file (" + std::to_string(size_) + " bytes)");
    }
    const unsigned char processor = bytes_[start + 3];
    if (processor < 84 || processor > 86) {
      fail("unknown processor type " + std::to_string(int(processor) - 83) +
           " in the parameter section (expected 1 Intel, 2 DEC or 3 MIPS)");
    }
    out_.order.processor = static_cast<Processor>(processor);
    readRecords(start + 4);
    for (std::size_t i = 0; i < out_.list.size(); ++i) {
      const auto it = group_names_.find(group_ids_[i]);
      if (it != group_names_.end()) out_.list[i].group = it->second;
    }
    return std::move(out_);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(source_, "is not a valid C3D file: " + what);
  }

  void need(std::size_t pos, std::size_t n, const std::string& what) const {
    if (pos > size_ || n > size_ - pos) {
      fail(what + " at byte " + std::to_string(pos) + " runs past the end of the file (" +
           std::to_string(size_) + " bytes)");
    }
  }

  // Walks the records; each offset must move forward, so the walk ends.
  void readRecords(std::size_t pos) {
    while (pos + 2 <= size_) {
      const int name_length = std::abs(static_cast<signed char>(bytes_[pos]));  // < 0: locked
      const int id = static_cast<signed char>(bytes_[pos + 1]);
      if (name_length == 0 || id == 0) return;  // the end of the list
      need(pos + 2, static_cast<std::size_t>(name_length) + 2, "a parameter record");
      const std::string name = upper(file_.substr(pos + 2, static_cast<std::size_t>(name_length)));
      const std::size_t offset_at = pos + 2 + static_cast<std::size_t>(name_length);
      const int offset = out_.order.i16(bytes_ + offset_at);
      if (id < 0) {
        group_names_[-id] = name;
      } else {
        readParameter(name, id, offset_at + 2);
      }
      if (offset == 0) return;
      if (offset < 0) {
        fail("the parameter record " + name + " points back to byte " +
             std::to_string(static_cast<long>(offset_at) + offset) +
             " (parameter offsets must go forward)");
      }
      if (offset < 2) fail("the parameter record " + name + " points into itself");
      pos = offset_at + static_cast<std::size_t>(offset);
    }
  }

  void readParameter(const std::string& name, int group_id, std::size_t pos) {
    need(pos, 2, "parameter " + name);
    Parameter p;
    p.name = name;
    p.element_size = static_cast<signed char>(bytes_[pos]);
    if (p.element_size != -1 && p.element_size != 1 && p.element_size != 2 && p.element_size != 4) {
      fail("parameter " + name + " has element size " + std::to_string(p.element_size) +
           " (expected -1, 1, 2 or 4)");
    }
    const int dim_count = bytes_[pos + 1];
    if (dim_count > 7) {
      fail("parameter " + name + " has " + std::to_string(dim_count) + " dimensions (at most 7)");
    }
    need(pos + 2, static_cast<std::size_t>(dim_count), "parameter " + name);
    for (int d = 0; d < dim_count; ++d) p.dims.push_back(bytes_[pos + 2 + d]);
    const std::size_t data_at = pos + 2 + static_cast<std::size_t>(dim_count);
    const std::size_t data_bytes = p.count() * static_cast<std::size_t>(std::abs(p.element_size));
    need(data_at, data_bytes, "the data of parameter " + name);
    p.data = file_.substr(data_at, data_bytes);
    out_.list.push_back(std::move(p));
    group_ids_.push_back(group_id);  // named once every group is known
  }

  const unsigned char* bytes_;
  std::size_t size_;
  std::string_view file_;
  const std::string& source_;
  std::map<int, std::string> group_names_;
  std::vector<int> group_ids_;  // one per out_.list entry
  Parameters out_;
};

}  // namespace

float ByteOrder::decFloat(const unsigned char* p) {
  // the first 16-bit word holds sign, exponent and the high mantissa bits
  const std::uint32_t bits = std::uint32_t(p[1]) << 24 | std::uint32_t(p[0]) << 16 |
                             std::uint32_t(p[3]) << 8 | std::uint32_t(p[2]);
  const std::uint32_t exponent = (bits >> 23) & 0xFF;
  if (exponent == 0) return 0.0f;  // DEC zero (a set sign bit is a reserved operand)
  if (exponent > 2) {
    const std::uint32_t ieee = bits - (2u << 23);  // value / 4: bias 129 → 127
    float f;
    std::memcpy(&f, &ieee, 4);
    return f;
  }
  // exponents 1 and 2 are IEEE subnormals
  const double mantissa = 1.0 + static_cast<double>(bits & 0x7FFFFF) / 8388608.0;
  const double v = std::ldexp(mantissa, static_cast<int>(exponent) - 129);
  return static_cast<float>((bits >> 31) ? -v : v);
}

std::size_t Parameter::count() const {
  std::size_t n = 1;
  for (int d : dims) n *= static_cast<std::size_t>(d);
  return n;
}

const Parameter* Parameters::find(std::string_view group, std::string_view name) const {
  for (const Parameter& p : list) {
    if (p.group == group && p.name == name) return &p;
  }
  return nullptr;
}

std::optional<double> Parameters::number(std::string_view group, std::string_view name,
                                         std::size_t i, bool unsigned16) const {
  const Parameter* p = find(group, name);
  if (!p || p->element_size == -1 || i >= p->count()) return std::nullopt;
  const auto* at = reinterpret_cast<const unsigned char*>(p->data.data()) +
                   i * static_cast<std::size_t>(p->element_size);
  if (p->element_size == 1) return static_cast<double>(static_cast<signed char>(*at));
  if (p->element_size == 2) return unsigned16 ? order.u16(at) : order.i16(at);
  return static_cast<double>(order.f32(at));
}

std::vector<std::string> Parameters::strings(const Parameter& p) const {
  std::vector<std::string> out;
  if (p.element_size != -1) return out;
  if (p.dims.size() < 2) return {rtrim(p.data)};
  // [length, n, …]: a zero length still names n (empty) strings
  const std::size_t length = static_cast<std::size_t>(p.dims[0]);
  std::size_t n = 1;
  for (std::size_t d = 1; d < p.dims.size(); ++d) n *= static_cast<std::size_t>(p.dims[d]);
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) out.push_back(rtrim(p.data.substr(i * length, length)));
  return out;
}

Parameters parseParameters(std::string_view file, std::size_t block, const std::string& source) {
  return ParameterParser(file, source).parse(block);
}

}  // namespace romscope::c3d
