// The report's tables: ROM per direction (with the grading per direction), the grading summary
// and every trial.
#include <algorithm>

#include "core/exam/direction.h"
#include "core/exam/plausibility.h"
#include "core/exam/protocol.h"
#include "core/io/angle_text.h"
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
  return numberText(v, 0);
}  // "0", not "-0", for -0.3 %

std::string gradeName(Language lang, int grade) {
  if (lang == Language::English) return "grade " + std::to_string(grade);
  static const char* zh[] = {"",     "一级", "二级", "三级", "四级", "五级",
                             "六级", "七级", "八级", "九级", "十级"};
  return grade >= 1 && grade <= 10 ? zh[grade] : std::to_string(grade);
}

// Uncalibrated trials whose undriven angles swung (core/exam/plausibility.h), in the report's
// language, before the grading that marks their readings uncertain.
void drawPlausibility(Canvas& c, const ReportInput& in, const ReportExam& x) {
  std::vector<MisalignmentFinding> worst;  // one line per side and mode: its widest swing
  for (const MisalignmentFinding& f : examAlignment(x.exam)) {
    const auto same = std::find_if(worst.begin(), worst.end(), [&](const auto& w) {
      return w.side == f.side && w.mode == f.mode;
    });
    if (same == worst.end())
      worst.push_back(f);
    else if (f.range_deg > same->range_deg)
      *same = f;
  }
  for (const MisalignmentFinding& f : worst) {
    c.need(14);
    const std::string trial =
        sideLabel(in.lang, f.side) + " " +
        (f.mode == ExamMode::Active ? labels(in.lang).active : labels(in.lang).passive) + " " +
        f.started_at;
    c.y += c.text(kMarginPt, c.y, kContentWidthPt,
                  misalignmentLabel(in.lang, trial, f.range_deg, f.limit_deg, f.driven_deg),
                  {8.5, true}) +
           2;
  }
}

bool plausibilityNote(const GradeResult& g, const std::string& note) {
  for (const SideGrade* side : {&g.injured, g.contralateral ? &*g.contralateral : nullptr})
    if (side)
      for (const DirectionGrade& d : side->directions)
        if (d.uncertain_reading == note) return true;
  return false;
}

}  // namespace

std::vector<std::string> reportDirections(const ReportInput& in, const ReportExam& x) {
  std::vector<std::string> out;
  if (in.standard == Standard::Cn2016) out = gradedDirections(x.exam.joint);
  for (const Measurement& m : x.exam.measurements)
    if (std::find(out.begin(), out.end(), m.direction) == out.end()) out.push_back(m.direction);
  return out;
}

// The AAOS table: the reading, AAOS's normal, % of normal, the deficit, the contralateral side.
void drawAaosRomTable(Canvas& c, const ReportInput& in, const ReportExam& x) {
  const ReportLabels& L = labels(in.lang);
  const AaosLabels& A = aaosLabels(in.lang);
  heading(c, L.rom_table, 80);
  const std::vector<Column> cols = {{L.direction, 92, Align::Left},
                                    {L.active, 44, Align::Right},
                                    {L.passive, 44, Align::Right},
                                    {A.normal, 48, Align::Right},
                                    {A.percent_normal, 46, Align::Right},
                                    {A.deficit, 44, Align::Right},
                                    {L.contralateral, 48, Align::Right},
                                    {A.percent_contralateral, 46, Align::Right},
                                    {L.sd, 34, Align::Right},
                                    {"", kContentWidthPt - 446, Align::Left}};
  std::vector<std::string> titles;
  for (const Column& col : cols) titles.push_back(col.title);
  row(c, cols, titles, {7.5, true}, 0.88);
  const Joint joint = x.exam.joint;
  int n = 0;
  for (const std::string& slug : reportDirections(in, x)) {
    const auto active = bestTrial(x.exam.measurements, x.exam.side, slug, ExamMode::Active);
    const auto passive = bestTrial(x.exam.measurements, x.exam.side, slug, ExamMode::Passive);
    std::vector<std::string> cells(cols.size(), "—");
    cells[0] = directionLabel(in.lang, joint, slug);
    if (active) cells[1] = formatDeg(measurementReading(joint, *active).deg);
    if (passive) cells[2] = formatDeg(measurementReading(joint, *passive).deg);
    const auto* best = passive ? &*passive : active ? &*active : nullptr;
    if (best) cells[8] = formatDeg(2 * best->sd_deg, 2);
    cells[9] = "";
    if (const AaosDirection* a = aaosOf(x.aaos, slug)) {
      if (a->normal_deg > 0 || a->deficit_deg) cells[3] = formatDeg(a->normal_deg, 0);
      if (a->percent_of_normal) cells[4] = pct(*a->percent_of_normal);
      if (a->deficit_deg) cells[5] = formatDeg(*a->deficit_deg);
      if (a->contralateral_rom_deg) cells[6] = formatDeg(*a->contralateral_rom_deg);
      if (a->percent_of_contralateral) cells[7] = pct(*a->percent_of_contralateral);
      if (!a->uncertain_reading.empty()) cells[9] = uncertainReadingLabel(in.lang);
    }
    row(c, cols, cells, {8}, n++ % 2 ? 0.96 : 1.0);
  }
  c.y += 2;
  c.y += c.text(kMarginPt, c.y, kContentWidthPt, A.note, {7, false, Align::Left, 0.4});
}

void drawRomTable(Canvas& c, const ReportInput& in, const ReportExam& x) {
  if (in.standard == Standard::Aaos) return drawAaosRomTable(c, in, x);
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
    // the readings of core/exam/direction.h, as the grading takes them
    const Joint joint = x.exam.joint;
    if (active) cells[1] = formatDeg(measurementReading(joint, *active).deg);
    if (passive) {
      const DirectionReading r = measurementReading(joint, *passive);
      cells[2] = formatDeg(r.deg) + (r.confined ? "*" : "");
    }
    if (normal > 0) cells[3] = formatDeg(normal, 0);
    const auto* best = passive ? &*passive : active ? &*active : nullptr;
    if (best && normal > 0)
      cells[4] = pct(100 * std::max(measurementReading(joint, *best).deg, 0.0) / normal);
    if (contra) cells[5] = formatDeg(measurementReading(joint, *contra).deg);
    if (best) cells[9] = formatDeg(2 * best->sd_deg, 2);
    cells[10] = "";
    if (x.cn2016) {
      if (const DirectionGrade* g = gradeOf(x.cn2016->injured, slug)) {
        cells[6] = g->confined ? L.band_note2 : g->band_range;
        cells[7] = "M" + std::to_string(g->muscle);
        cells[8] = pct(g->loss_pct);
        if (g->confined) cells[10] = L.confined;
        if (g->borderline)
          cells[10] = std::string(L.borderline) + " " + pct(g->borderline->loss_min_pct) + "–" +
                      pct(g->borderline->loss_max_pct);
        if (!g->uncertain_reading.empty()) cells[10] = uncertainReadingLabel(in.lang);
      }
    }
    row(c, cols, cells, {8}, n++ % 2 ? 0.96 : 1.0);
  }
  c.y += 2;
  c.y += c.text(kMarginPt, c.y, kContentWidthPt, L.sd_note, {7, false, Align::Left, 0.4});
}

void drawGrading(Canvas& c, const ReportInput& in, const ReportExam& x) {
  const ReportLabels& L = labels(in.lang);
  heading(c,
          std::string(L.grading) + (in.lang == Language::Chinese ? "（" : " (") +
              standardLabel(in.lang, in.standard) + (in.lang == Language::Chinese ? "）" : ")"),
          60);
  const TextStyle body{9};
  drawPlausibility(c, in, x);
  if (in.standard == Standard::Aaos) {
    c.y += c.text(kMarginPt, c.y, kContentWidthPt, aaosLabels(in.lang).method, body) + 2;
    if (!x.aaos)
      c.y += c.text(kMarginPt, c.y, kContentWidthPt,
                    std::string(L.grading_none) + ": " + x.grade_error, body) +
             2;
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
                      " %): " + (in.lang == Language::Chinese ? cl.text_zh : cl.text),
                  body);
  }
  if (!g.notes.empty()) {
    c.y += 3;
    c.y += c.text(kMarginPt, c.y, kContentWidthPt, std::string(L.notes) + ":", {8, true});
    for (const std::string& note : g.notes) {
      if (plausibilityNote(g, note)) continue;  // drawPlausibility said it in the report's words
      c.need(12);
      const std::string shown =
          in.lang == Language::Chinese ? std::string(noteInChinese(note)) : note;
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
         formatDeg(m->min_deg), formatDeg(m->max_deg), formatDeg(storedReadingDeg(*m)),
         pct(100 * m->valid_fraction) + " %"},
        {7.5}, n++ % 2 ? 0.96 : 1.0);
  }
}

}  // namespace romscope::report
