// The report's tables: ROM per direction (with the grading per direction), the grading summary
// and every trial.
#include <algorithm>
#include <cstdio>

#include "core/exam/direction.h"
#include "core/exam/protocol.h"
#include "render/report/report_sections.h"
#include "render/report/report_text.h"

namespace romscope::report {
namespace {

struct Column {
  const char* title;
  double width;
  Align align;
};

void row(Canvas& c, const std::vector<Column>& cols, const std::vector<std::string>& cells,
         const TextStyle& base, double shade) {
  double h = 0;
  for (std::size_t k = 0; k < cols.size(); ++k)
    h = std::max(h, c.textHeight(cols[k].width - 4, cells[k], base));
  c.need(h + 4);
  if (shade < 1) c.fillRect(kMarginPt, c.y, kContentWidthPt, h + 3, shade, shade, shade);
  double x = kMarginPt;
  for (std::size_t k = 0; k < cols.size(); ++k) {
    TextStyle s = base;
    s.align = cols[k].align;
    c.text(x + 2, c.y + 1.5, cols[k].width - 4, cells[k], s);
    x += cols[k].width;
  }
  c.y += h + 3;
}

const DirectionGrade* gradeOf(const SideGrade& side, const std::string& slug) {
  for (const DirectionGrade& d : side.directions)
    if (d.direction == slug) return &d;
  return nullptr;
}

const AaosDirection* aaosOf(const std::optional<AaosResult>& r, const std::string& slug) {
  if (!r) return nullptr;
  for (const AaosDirection& d : r->directions)
    if (d.direction == slug) return &d;
  return nullptr;
}

std::string pct(double v) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "%.0f", v);
  return buf;
}

std::string gradeName(Lang lang, int grade) {
  if (lang == Lang::En) return "grade " + std::to_string(grade);
  static const char* zh[] = {"",     "一级", "二级", "三级", "四级", "五级",
                             "六级", "七级", "八级", "九级", "十级"};
  return grade >= 1 && grade <= 10 ? zh[grade] : std::to_string(grade);
}

}  // namespace

std::vector<std::string> reportDirections(const ReportInput& in, const ReportExam& x) {
  std::vector<std::string> out;
  if (in.standard == Standard::Cn2016) out = gradedDirections(x.exam.joint);
  for (const Measurement& m : x.exam.measurements)
    if (std::find(out.begin(), out.end(), m.direction) == out.end()) out.push_back(m.direction);
  return out;
}

void drawRomTable(Canvas& c, const ReportInput& in, const ReportExam& x) {
  const ReportLabels& L = labels(in.lang);
  heading(c, L.rom_table, 80);
  const std::vector<Column> cols = {{L.direction, 92, Align::Left},
                                    {L.active, 42, Align::Right},
                                    {L.passive, 42, Align::Right},
                                    {L.normal, 40, Align::Right},
                                    {L.percent_normal, 44, Align::Right},
                                    {L.contralateral, 48, Align::Right},
                                    {L.band, 46, Align::Center},
                                    {L.muscle, 34, Align::Center},
                                    {L.loss, 40, Align::Right},
                                    {L.sd, 34, Align::Right},
                                    {"", kContentWidthPt - 462, Align::Left}};
  std::vector<std::string> titles;
  for (const Column& col : cols) titles.push_back(col.title);
  row(c, cols, titles, {7.5, true}, 0.88);
  const JointPreset preset = jointPreset(x.exam.joint, x.exam.side);
  const Side other = otherSide(x.exam.side);
  int n = 0;
  for (const std::string& slug : reportDirections(in, x)) {
    const auto active = bestTrial(x.exam.measurements, x.exam.side, slug, ExamMode::Active);
    const auto passive = bestTrial(x.exam.measurements, x.exam.side, slug, ExamMode::Passive);
    const auto contra = bestTrial(x.exam.measurements, other, slug, ExamMode::Passive);
    const auto direction = findDirection(preset, slug);
    const double normal = direction ? direction->normal_deg : 0;
    std::vector<std::string> cells(cols.size(), "—");
    cells[0] = directionLabel(in.lang, x.exam.joint, slug);
    if (active) cells[1] = formatDeg(active->rom_deg);
    if (passive) cells[2] = formatDeg(passive->rom_deg) + (passive->confined ? "*" : "");
    if (normal > 0) cells[3] = formatDeg(normal, 0);
    const auto* best = passive ? &*passive : active ? &*active : nullptr;
    if (best && normal > 0) cells[4] = pct(100 * best->rom_deg / normal);
    if (contra) cells[5] = formatDeg(contra->rom_deg);
    if (best) cells[9] = formatDeg(2 * best->sd_deg, 2);
    cells[10] = "";
    if (x.cn2016) {
      if (const DirectionGrade* g = gradeOf(x.cn2016->injured, slug)) {
        cells[6] = g->band_range;
        cells[7] = "M" + std::to_string(g->muscle);
        cells[8] = pct(g->loss_pct);
        if (g->confined) cells[10] = L.confined;
        if (g->borderline)
          cells[10] = std::string(L.borderline) + " " + pct(g->borderline->loss_min_pct) + "–" +
                      pct(g->borderline->loss_max_pct);
      }
    } else if (const AaosDirection* a = aaosOf(x.aaos, slug)) {
      if (a->percent_of_normal) cells[4] = pct(*a->percent_of_normal);
    }
    row(c, cols, cells, {8}, n++ % 2 ? 0.96 : 1.0);
  }
  c.y += 2;
  c.y += c.text(kMarginPt, c.y, kContentWidthPt,
                std::string(L.sd) + " = 2 × predicted SD. * " + L.confined + " (CN-2016 C.7 (2)).",
                {7, false, Align::Left, 0.4});
}

void drawGrading(Canvas& c, const ReportInput& in, const ReportExam& x) {
  const ReportLabels& L = labels(in.lang);
  heading(c, std::string(L.grading) + " (" + std::string(standardName(in.standard)) + ")", 60);
  const TextStyle body{9};
  if (in.standard == Standard::Aaos) {
    c.y += c.text(kMarginPt, c.y, kContentWidthPt, std::string(L.percent_normal) + ": AAOS", body);
    return;
  }
  if (!x.cn2016) {
    c.y += c.text(kMarginPt, c.y, kContentWidthPt,
                  std::string(L.grading_none) + ": " + x.grade_error, body) +
           2;
    return;
  }
  const GradeResult& g = *x.cn2016;
  c.y += c.text(kMarginPt, c.y, kContentWidthPt,
                std::string(L.joint_loss) + ": " + pct(g.injured.joint_loss_pct) + " %", body);
  if (g.contralateral)
    c.y += c.text(
        kMarginPt, c.y, kContentWidthPt,
        std::string(L.contralateral_loss) + ": " + pct(g.contralateral->joint_loss_pct) + " %",
        body);
  c.y += c.text(kMarginPt, c.y, kContentWidthPt,
                std::string(L.net_loss) + ": " + pct(g.net_loss_pct) + " %", {10, true});
  c.y += 3;
  c.y += c.text(kMarginPt, c.y, kContentWidthPt, std::string(L.clauses) + ":", body);
  if (g.clauses.empty())
    c.y += c.text(kMarginPt + 10, c.y, kContentWidthPt - 10, L.no_clause, body);
  for (const Clause& cl : g.clauses) {
    c.need(14);
    c.y += c.text(kMarginPt + 10, c.y, kContentWidthPt - 10,
                  cl.id + " (" + gradeName(in.lang, cl.grade) + ", ≥ " + pct(cl.threshold_pct) +
                      " %): " + (in.lang == Lang::Zh ? cl.text_zh : cl.text),
                  body);
  }
  if (!g.notes.empty()) {
    c.y += 3;
    c.y += c.text(kMarginPt, c.y, kContentWidthPt, std::string(L.notes) + ":", {8, true});
    for (const std::string& note : g.notes) {
      c.need(12);
      const std::string shown = in.lang == Lang::Zh ? std::string(noteInChinese(note)) : note;
      c.y += c.text(kMarginPt + 10, c.y, kContentWidthPt - 10, "• " + shown,
                    {7.5, false, Align::Left, 0.25});
    }
  }
}

void drawTrials(Canvas& c, const ReportInput& in, const ReportExam& x) {
  const ReportLabels& L = labels(in.lang);
  heading(c, L.trials, 50);
  const double w[8] = {50, 110, 56, 36, 60, 60, 60, kContentWidthPt - 432};
  std::vector<Column> cols;
  for (int k = 0; k < 8; ++k)
    cols.push_back({L.trial_columns[k], w[k], k < 3 ? Align::Left : Align::Right});
  row(c, cols, {std::begin(L.trial_columns), std::end(L.trial_columns)}, {7.5, true}, 0.88);
  std::vector<const Measurement*> ms;
  for (const Measurement& m : x.exam.measurements) ms.push_back(&m);
  const std::vector<std::string> order = reportDirections(in, x);
  const auto rank = [&](const Measurement* m) {
    return std::find(order.begin(), order.end(), m->direction) - order.begin();
  };
  std::stable_sort(ms.begin(), ms.end(), [&](const Measurement* a, const Measurement* b) {
    if (a->side != b->side) return a->side == x.exam.side;
    if (rank(a) != rank(b)) return rank(a) < rank(b);
    if (a->mode != b->mode) return a->mode == ExamMode::Active;
    return a->trial < b->trial;
  });
  int n = 0;
  for (const Measurement* m : ms) {
    row(c, cols,
        {sideLabel(in.lang, m->side), directionLabel(in.lang, x.exam.joint, m->direction),
         m->mode == ExamMode::Active ? L.active : L.passive, std::to_string(m->trial),
         formatDeg(m->min_deg), formatDeg(m->max_deg), formatDeg(m->rom_deg),
         pct(100 * m->valid_fraction) + " %"},
        {7.5}, n++ % 2 ? 0.96 : 1.0);
  }
}

}  // namespace romscope::report
