#include "core/sign/pdf_structure.h"

#include <cctype>
#include <charconv>
#include <cstdio>
#include <limits>

#include "core/sign/signing_key.h"

namespace romscope::sign {
namespace {

constexpr int kMaxXrefSections = 64;  // a chain of /Prev longer than this is not ours

bool isDelimiter(char c) {
  return std::isspace(static_cast<unsigned char>(c)) || c == '/' || c == '[' || c == ']' ||
         c == '<' || c == '>' || c == '(' || c == ')';
}

std::size_t skipSpace(std::string_view s, std::size_t at) {
  while (at < s.size() && std::isspace(static_cast<unsigned char>(s[at]))) ++at;
  return at;
}

// A key found as a whole name ("/Size", not "/SizeX").
std::size_t findKey(std::string_view text, std::string_view key, std::size_t from = 0) {
  for (std::size_t at = text.find(key, from); at != std::string_view::npos;
       at = text.find(key, at + 1)) {
    const std::size_t end = at + key.size();
    if (end >= text.size() || isDelimiter(text[end])) return at;
  }
  return std::string_view::npos;
}

bool readInteger(std::string_view s, std::size_t& at, long long& value) {
  at = skipSpace(s, at);
  if (at >= s.size()) return false;
  const auto [end, ec] = std::from_chars(s.data() + at, s.data() + s.size(), value);
  if (ec != std::errc()) return false;
  at = static_cast<std::size_t>(end - s.data());
  return true;
}

// Looks `number` up in the classic xref section at `offset`; −1 when not there.
long long lookUp(std::string_view pdf, long long offset, int number, long long& prev) {
  prev = -1;
  std::size_t at = skipSpace(pdf, static_cast<std::size_t>(offset));
  if (pdf.substr(at, 4) != "xref")
    throw SigningError("the PDF uses a cross-reference stream (not a classic xref table)");
  at += 4;
  long long found = -1;
  for (long long first = 0, count = 0;
       readInteger(pdf, at, first) && readInteger(pdf, at, count);) {
    // object numbers are ints: a larger first or count would overflow `first + i` below
    if (first < 0 || count < 0 || first > std::numeric_limits<int>::max() - count)
      throw SigningError("the PDF's xref subsection \"" + std::to_string(first) + " " +
                         std::to_string(count) + "\" is not a range of object numbers");
    at = skipSpace(pdf, at);
    for (long long i = 0; i < count; ++i, at += 20) {
      if (at + 18 > pdf.size()) throw SigningError("the PDF's xref table is cut short");
      if (first + i != number || pdf[at + 17] != 'n') continue;
      std::size_t digits = at;
      if (!readInteger(pdf.substr(0, at + 10), digits, found) || found < 0)
        throw SigningError("the PDF's xref entry for object " + std::to_string(number) +
                           " is not an offset");
    }
  }
  const std::size_t trailer = pdf.find("trailer", at);
  if (trailer == std::string_view::npos) throw SigningError("the PDF's xref has no trailer");
  prev = integerAfter(pdf.substr(trailer, 4096), "/Prev");
  return found;
}

}  // namespace

long long integerAfter(std::string_view text, std::string_view key) {
  const std::size_t k = findKey(text, key);
  if (k == std::string_view::npos) return -1;
  std::size_t at = k + key.size();
  long long v = 0;
  return readInteger(text, at, v) ? v : -1;
}

int referenceAfter(std::string_view text, std::string_view key) {
  const std::size_t k = findKey(text, key);
  if (k == std::string_view::npos) return -1;
  std::size_t at = k + key.size();
  long long number = 0, generation = 0;
  if (!readInteger(text, at, number) || !readInteger(text, at, generation)) return -1;
  at = skipSpace(text, at);
  const bool plausible = number > 0 && number <= 8388607;  // the largest object number
  return plausible && at < text.size() && text[at] == 'R' ? static_cast<int>(number) : -1;
}

PdfTrailer readTrailer(std::string_view pdf) {
  if (pdf.substr(0, 5) != "%PDF-") throw SigningError("not a PDF (no %PDF- header)");
  const std::size_t sx = pdf.rfind("startxref");
  if (sx == std::string_view::npos || pdf.size() - sx > 1024)
    throw SigningError("the PDF has no startxref at its end");
  PdfTrailer t;
  std::size_t at = sx + 9;
  if (!readInteger(pdf, at, t.startxref) || t.startxref <= 0 ||
      t.startxref >= static_cast<long long>(sx))
    throw SigningError("the PDF's startxref offset is not valid");
  const std::size_t tr = pdf.rfind("trailer", sx);
  if (tr == std::string_view::npos || tr < static_cast<std::size_t>(t.startxref))
    throw SigningError("the PDF uses a cross-reference stream (no classic trailer)");
  const std::string_view dict = pdf.substr(tr, sx - tr);
  const long long size = integerAfter(dict, "/Size");
  constexpr long long kMaxObjects = 8388607;  // ISO 32000-1 Annex C: the largest object number
  t.size = size > 0 && size <= kMaxObjects ? static_cast<int>(size) : 0;
  t.root = referenceAfter(dict, "/Root");
  if (t.size <= 0 || t.root <= 0) throw SigningError("the PDF's trailer lacks /Size or /Root");
  const int info = referenceAfter(dict, "/Info");
  if (info > 0) t.info = "/Info " + std::to_string(info) + " 0 R";
  const std::size_t id = findKey(dict, "/ID");
  if (id != std::string_view::npos) {
    const std::size_t close = dict.find(']', id);
    if (close != std::string_view::npos) t.id = std::string(dict.substr(id, close + 1 - id));
  }
  return t;
}

std::string objectText(std::string_view pdf, const PdfTrailer& trailer, int number) {
  long long offset = -1;
  long long section = trailer.startxref;
  for (int n = 0; offset < 0 && section > 0 && n < kMaxXrefSections; ++n) {
    if (section >= static_cast<long long>(pdf.size()))
      throw SigningError("an xref /Prev offset lies past the end of the PDF");
    long long prev = -1;
    offset = lookUp(pdf, section, number, prev);
    section = prev;
  }
  if (offset < 0 || offset >= static_cast<long long>(pdf.size()))
    throw SigningError("object " + std::to_string(number) + " is not in the PDF's xref");
  const std::string head = std::to_string(number) + " ";
  std::size_t at = static_cast<std::size_t>(offset);
  const std::size_t obj = pdf.find("obj", at);
  const std::size_t end = pdf.find("endobj", at);
  if (pdf.substr(at, head.size()) != head || obj == std::string_view::npos ||
      end == std::string_view::npos || end < obj)
    throw SigningError("object " + std::to_string(number) + " is not where the xref says");
  std::size_t from = skipSpace(pdf, obj + 3), to = end;
  while (to > from && std::isspace(static_cast<unsigned char>(pdf[to - 1]))) --to;
  return std::string(pdf.substr(from, to - from));
}

int firstPage(std::string_view pdf, const PdfTrailer& trailer) {
  int node = referenceAfter(objectText(pdf, trailer, trailer.root), "/Pages");
  for (int depth = 0; node > 0 && depth < 32; ++depth) {
    const std::string text = objectText(pdf, trailer, node);
    const std::size_t kids = findKey(text, "/Kids");
    if (kids == std::string::npos) return node;  // a /Page
    std::size_t at = text.find('[', kids);
    long long number = 0;
    if (at == std::string::npos || !readInteger(text, ++at, number) || number <= 0 ||
        number > 8388607)
      break;
    node = static_cast<int>(number);
  }
  throw SigningError("the PDF's page tree has no first page");
}

std::string withEntry(std::string_view dictionary, std::string_view entry) {
  const std::size_t close = dictionary.rfind(">>");
  if (dictionary.substr(0, 2) != "<<" || close == std::string_view::npos)
    throw SigningError("an object to extend is not a dictionary");
  // on lines of their own: cairo ends dictionary lines with comments ("/Type /Page % 1")
  return std::string(dictionary.substr(0, close)) + "\n" + std::string(entry) + "\n>>";
}

std::string pdfTextString(std::string_view utf8) {
  bool ascii = true;
  for (const char c : utf8) ascii = ascii && c >= 0x20 && c < 0x7f;
  if (ascii) {
    std::string out = "(";
    for (const char c : utf8) {
      if (c == '(' || c == ')' || c == '\\') out += '\\';
      out += c;
    }
    return out + ")";
  }
  std::string out = "<FEFF";
  char hex[8];
  const auto unit = [&](unsigned u) {
    std::snprintf(hex, sizeof hex, "%04X", u);
    out += hex;
  };
  for (std::size_t i = 0; i < utf8.size();) {
    const auto b = static_cast<unsigned char>(utf8[i]);
    const int n = b < 0x80 ? 1 : b < 0xE0 ? 2 : b < 0xF0 ? 3 : 4;
    unsigned cp = n == 1 ? b : n == 2 ? b & 0x1F : n == 3 ? b & 0x0F : b & 0x07;
    for (int k = 1; k < n && i + k < utf8.size(); ++k)
      cp = (cp << 6) | (static_cast<unsigned char>(utf8[i + k]) & 0x3F);
    i += static_cast<std::size_t>(n);
    if (cp >= 0x10000) {
      cp -= 0x10000;
      unit(0xD800 + (cp >> 10));
      unit(0xDC00 + (cp & 0x3FF));
    } else {
      unit(cp);
    }
  }
  return out + ">";
}

}  // namespace romscope::sign
