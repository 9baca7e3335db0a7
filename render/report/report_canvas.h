#pragma once
// Drawing on an A4 PDF page with cairo, text laid out by pango (wrapping, CJK, bold), and a
// cursor that starts a new page when the next block does not fit.
#include <cairo.h>
#include <functional>
#include <pango/pangocairo.h>
#include <string>

namespace romscope::report {

inline constexpr double kA4WidthPt = 595.2756, kA4HeightPt = 841.8898;
inline constexpr double kMarginPt = 42;

enum class Align { Left, Center, Right };

struct TextStyle {
  double size_pt = 9;
  bool bold = false;
  Align align = Align::Left;
  double gray = 0;  // 0 black … 1 white
};

class Canvas {
 public:
  // family: a fontconfig family list, pinned so that the embedded fonts are known
  Canvas(cairo_t* cr, std::string family);
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  cairo_t* cr() const { return cr_; }
  // Draws UTF-8 text in a box of the given width at (x, y) (top); returns its height.
  double text(double x, double y, double width, const std::string& utf8, const TextStyle& style);
  double textHeight(double width, const std::string& utf8, const TextStyle& style);
  void line(double x0, double y0, double x1, double y1, double width_pt = 0.5, double gray = 0);
  void fillRect(double x, double y, double w, double h, double r, double g, double b);

  // The cursor: the top of the next block. need() starts a new page (drawing its footer and
  // the next one's header through on_new_page) when h points do not fit.
  double y = kMarginPt;
  void need(double h);
  void newPage();
  int page() const { return page_; }
  std::function<void(Canvas&)> on_new_page;  // draws the running header; sets y below it
  std::function<void(Canvas&)> on_page_end;  // draws the footer of the page being left

 private:
  PangoLayout* layout(double width, const std::string& utf8, const TextStyle& style);
  cairo_t* cr_;
  std::string family_;
  int page_ = 1;
};

}  // namespace romscope::report
