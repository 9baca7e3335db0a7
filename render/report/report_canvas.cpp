#include "render/report/report_canvas.h"

#include <memory>

namespace romscope::report {
namespace {

struct GObjectFree {
  void operator()(void* p) const { g_object_unref(p); }
};
struct FontFree {
  void operator()(PangoFontDescription* d) const { pango_font_description_free(d); }
};

}  // namespace

Canvas::Canvas(cairo_t* cr, std::string family) : cr_(cr), family_(std::move(family)) {}

PangoLayout* Canvas::layout(double width, const std::string& utf8, const TextStyle& style) {
  PangoLayout* l = pango_cairo_create_layout(cr_);
  std::unique_ptr<PangoFontDescription, FontFree> font(pango_font_description_new());
  pango_font_description_set_family(font.get(), family_.c_str());
  pango_font_description_set_absolute_size(font.get(), style.size_pt * PANGO_SCALE);
  pango_font_description_set_weight(font.get(),
                                    style.bold ? PANGO_WEIGHT_BOLD : PANGO_WEIGHT_NORMAL);
  pango_layout_set_font_description(l, font.get());
  pango_layout_set_width(l, static_cast<int>(width * PANGO_SCALE));
  pango_layout_set_wrap(l, PANGO_WRAP_WORD_CHAR);
  pango_layout_set_alignment(l, style.align == Align::Left     ? PANGO_ALIGN_LEFT
                                : style.align == Align::Center ? PANGO_ALIGN_CENTER
                                                               : PANGO_ALIGN_RIGHT);
  pango_layout_set_text(l, utf8.c_str(), static_cast<int>(utf8.size()));
  return l;
}

double Canvas::text(double x, double y_top, double width, const std::string& utf8,
                    const TextStyle& style) {
  std::unique_ptr<PangoLayout, GObjectFree> l(layout(width, utf8, style));
  cairo_save(cr_);
  cairo_set_source_rgb(cr_, style.gray, style.gray, style.gray);
  cairo_move_to(cr_, x, y_top);
  pango_cairo_show_layout(cr_, l.get());
  cairo_restore(cr_);
  int w = 0, h = 0;
  pango_layout_get_size(l.get(), &w, &h);
  return static_cast<double>(h) / PANGO_SCALE;
}

double Canvas::textHeight(double width, const std::string& utf8, const TextStyle& style) {
  std::unique_ptr<PangoLayout, GObjectFree> l(layout(width, utf8, style));
  int w = 0, h = 0;
  pango_layout_get_size(l.get(), &w, &h);
  return static_cast<double>(h) / PANGO_SCALE;
}

void Canvas::line(double x0, double y0, double x1, double y1, double width_pt, double gray) {
  cairo_save(cr_);
  cairo_set_source_rgb(cr_, gray, gray, gray);
  cairo_set_line_width(cr_, width_pt);
  cairo_move_to(cr_, x0, y0);
  cairo_line_to(cr_, x1, y1);
  cairo_stroke(cr_);
  cairo_restore(cr_);
}

void Canvas::fillRect(double x, double y0, double w, double h, double r, double g, double b) {
  cairo_save(cr_);
  cairo_set_source_rgb(cr_, r, g, b);
  cairo_rectangle(cr_, x, y0, w, h);
  cairo_fill(cr_);
  cairo_restore(cr_);
}

void Canvas::need(double h) {
  if (y + h > kA4HeightPt - kMarginPt - 14) newPage();
}

void Canvas::newPage() {
  if (on_page_end) on_page_end(*this);
  cairo_show_page(cr_);
  ++page_;
  y = kMarginPt;
  if (on_new_page) on_new_page(*this);
}

}  // namespace romscope::report
