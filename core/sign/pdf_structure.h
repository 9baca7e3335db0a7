#pragma once
// The little of a PDF's structure (ISO 32000-1 clause 7.5) that an incremental update needs: the
// last trailer, objects found through the cross-reference tables, the first page, and dictionary
// text to extend. Classic xref tables only (what cairo writes); a file with cross-reference
// streams is refused with a message rather than misread.
#include <string>
#include <string_view>

namespace romscope::sign {

struct PdfTrailer {
  long long startxref = 0;  // offset of the last xref section
  int size = 0;             // /Size: one past the highest object number
  int root = 0;             // /Root N 0 R
  std::string info;         // "/Info N 0 R", or empty
  std::string id;           // "/ID [<…> <…>]", or empty
};

// Throws SigningError saying what it could not find.
PdfTrailer readTrailer(std::string_view pdf);
// The text between "N G obj" and "endobj" of object `number`, trimmed; found through the xref
// sections from the last one back along /Prev.
std::string objectText(std::string_view pdf, const PdfTrailer& trailer, int number);
// The object number of the document's first page (the catalog's /Pages, down its /Kids).
int firstPage(std::string_view pdf, const PdfTrailer& trailer);
// `dictionary` ("<< … >>") with `entry` ("/Key value") added before its closing ">>".
std::string withEntry(std::string_view dictionary, std::string_view entry);
// The integer after `key` ("/Size 23" → 23); −1 when absent.
long long integerAfter(std::string_view text, std::string_view key);
// The object number of "key N G R" in text; −1 when absent.
int referenceAfter(std::string_view text, std::string_view key);
// A PDF text string: (…) with \, ( and ) escaped when printable ASCII, else UTF-16BE <FEFF…>.
std::string pdfTextString(std::string_view utf8);

}  // namespace romscope::sign
