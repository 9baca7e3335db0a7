#include "app/gui/presentation.h"

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "app/gui/humanoid_view.h"
#include "app/gui/panels.h"
#include "core/exam/direction.h"
#include "render/plot/palette.h"

namespace romscope::app {
namespace {

constexpr ImGuiWindowFlags kBareWindow = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                         ImGuiWindowFlags_NoSavedSettings |
                                         ImGuiWindowFlags_NoBringToFrontOnFocus;

const ImU32 kBandShadeTop = IM_COL32(0, 0, 0, 235);
const ImU32 kBandShadeBottom = IM_COL32(0, 0, 0, 0);

// The ROM arc's and the normal range's colours on the body (humanoid_view.cpp), for the legend.
const ImVec4 kArcColour(1.0f, 0.6f, 0.1f, 1.0f);
const ImVec4 kNormalColour(0.3f, 1.0f, 0.45f, 1.0f);

// The angle the side shows, and whether it has a normal range (the shoulder's plane of
// elevation has none: its scale 0°–90° is not a range of motion)
int shownAngle(const ExamSession& session) {
  return session.preset() ? primaryAngle(*session.preset()) : 0;
}
bool hasNormal(const ExamSession& session, int k) {
  return session.preset() && hasNormalRange(*session.preset(), k);
}

float digitHeight(const ImFont* font) {
  const ImFontGlyph* g = font ? font->FindGlyphNoFallback('0') : nullptr;
  return g ? g->Y1 - g->Y0 : 0.0f;
}

// The scale (≤ 1) at which every one of texts fits width in the current font: one scale for a
// row of labels keeps them on one line each and their columns aligned (a name wrapped mid-word,
// "plantarflexi-on", reads as broken).
float fitScale(const std::vector<std::string>& texts, float width) {
  float scale = 1.0f;
  for (const std::string& t : texts) {
    const float w = ImGui::CalcTextSize(t.c_str()).x;
    if (w > width && w > 0) scale = std::min(scale, width / w);
  }
  return scale;
}

// The last item's overhang past right (the edge of its cell or window), kept when the largest.
void noteOverflow(PresentationMetrics* m, float right) {
  m->text_overflow_px = std::max(m->text_overflow_px, ImGui::GetItemRectMax().x - right);
}

void drawAngle(PanelContext& ctx, int k, float label_scale, PresentationMetrics* m) {
  const ExamSession& session = ctx.session;
  const AngleFrame& a = session.last();
  const LabelFace face = presentLabelFace(ctx.fonts, label_scale);
  ImGui::PushFont(face.font);
  ImGui::PushStyleColor(ImGuiCol_Text, plot::carrierColour(k));
  ImGui::SetWindowFontScale(face.scale);
  const float cell_right = ImGui::GetCursorScreenPos().x + ImGui::GetContentRegionAvail().x;
  ImGui::TextUnformatted(session.angleName(k, ctx.tr.chinese()).c_str());
  noteOverflow(m, cell_right);
  ImGui::SetWindowFontScale(1.0f);
  ImGui::PopStyleColor();
  m->label_glyph_height = ImGui::GetItemRectSize().y;
  m->label_texture_scale = std::min(m->label_texture_scale, face.scale);
  ImGui::PopFont();
  ImGui::PushFont(ctx.fonts.present_value);
  ImGui::TextUnformatted(a.valid ? formatDeg(a.clinical_deg[k], 0).c_str() : "\xE2\x80\x94");
  m->value_item_height = ImGui::GetItemRectSize().y;
  m->value_digit_height = digitHeight(ctx.fonts.present_value);
  ImGui::PopFont();
  if (const ClinicalAngle* c = session.clinical(k)) {
    const Joint joint = session.preset()->joint;
    ImGui::PushFont(ctx.fonts.present_label);
    ImGui::TextDisabled("+ %s", ctx.tr.direction(joint, c->positive).c_str());
    ImGui::PopFont();
  }
  ++m->angles_drawn;
}

void drawAnglesBand(PanelContext& ctx, const PresentationLayout& l, PresentationMetrics* m) {
  ImGui::SetNextWindowPos(l.angles_pos);
  ImGui::SetNextWindowSize(l.angles_size);
  // the figure goes on behind the band: a shade from black at the top (the values' lines) to
  // clear at the bottom, so the angles stay white on black and no edge crosses the figure
  ImGui::SetNextWindowBgAlpha(0.0f);
  const bool open = ImGui::Begin("###present_angles", nullptr, kBareWindow);
  const ImVec2 top = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
  ImGui::GetWindowDrawList()->AddRectFilledMultiColor(top, ImVec2(top.x + size.x, top.y + size.y),
                                                      kBandShadeTop, kBandShadeTop,
                                                      kBandShadeBottom, kBandShadeBottom);
  if (open && ImGui::BeginTable("present_angles", 3, ImGuiTableFlags_SizingStretchSame)) {
    std::vector<std::string> names;
    for (int k = 0; k < 3; ++k) names.push_back(ctx.session.angleName(k, ctx.tr.chinese()));
    float label_scale = 1.0f;
    for (int k = 0; k < 3; ++k) {
      ImGui::TableNextColumn();
      if (k == 0) {  // the columns are equal: the first cell's width holds for all three
        ImGui::PushFont(ctx.fonts.present_label);
        label_scale = fitScale(names, ImGui::GetContentRegionAvail().x);
        ImGui::PopFont();
      }
      drawAngle(ctx, k, label_scale, m);
    }
    ImGui::EndTable();
  }
  ImGui::End();
}

// "ROM  +0° – +119°", after a dash in the colour the body shows that range in
std::string rangeText(const char* what, double lo, double hi) {
  return std::string(what) + "  " + formatDeg(lo, 0) + " \xE2\x80\x93 " + formatDeg(hi, 0);
}

void rangeLine(const std::string& text, ImVec4 colour) {
  ImGui::TextColored(colour, "\xE2\x80\x94");
  ImGui::SameLine();
  ImGui::TextUnformatted(text.c_str());
}

void drawSide(PanelContext& ctx, const PresentationLayout& l, PresentationMetrics* m) {
  ImGui::SetNextWindowPos(l.side_pos);
  ImGui::SetNextWindowSize(l.side_size);
  const ExamSession& session = ctx.session;
  const Translator& tr = ctx.tr;
  if (ImGui::Begin("###present_side", nullptr, kBareWindow)) {
    const int k = shownAngle(session);
    const RomExtent& e = session.rom().extents()[static_cast<std::size_t>(k)];
    const ClinicalAngle* c = session.clinical(k);
    const bool normal_shown = c && hasNormal(session, k);
    const std::string title = presetTitle(session.isbPreset(), tr);
    const std::string rom = e.empty() ? "" : rangeText(tr("ROM"), e.min_deg, e.max_deg);
    const std::string normal =
        normal_shown ? rangeText(tr("normal"), -c->normal.negative_deg, c->normal.positive_deg)
                     : "";
    ImGui::PushFont(ctx.fonts.present_label);
    // the title and both ranges in one size, small enough that the widest fits the side
    const float dash_w = ImGui::CalcTextSize("\xE2\x80\x94").x + ImGui::GetStyle().ItemSpacing.x;
    const float avail = ImGui::GetContentRegionAvail().x;
    const LabelFace face = presentLabelFace(
        ctx.fonts, std::min(fitScale({title}, avail), fitScale({rom, normal}, avail - dash_w)));
    ImGui::PopFont();
    ImGui::PushFont(face.font);
    ImGui::SetWindowFontScale(face.scale);
    m->label_texture_scale = std::min(m->label_texture_scale, face.scale);
    const float right = ImGui::GetCursorScreenPos().x + avail;
    ImGui::TextUnformatted(title.c_str());
    noteOverflow(m, right);
    if (!rom.empty()) rangeLine(rom, kArcColour), noteOverflow(m, right);
    if (!normal.empty()) rangeLine(normal, kNormalColour), noteOverflow(m, right);
    ImGui::SetWindowFontScale(1.0f);
    ImGui::PopFont();
    // the room sees the values: say when the off-axis ones are the carriers' misalignment
    if (const std::string warning = misalignmentLine(session, tr); !warning.empty()) {
      ImGui::PushFont(presentLabelFace(ctx.fonts, 0.5f).font);
      ImGui::PushTextWrapPos(0.0f);
      ImGui::TextColored(kMisalignmentColour, "%s", warning.c_str());
      ImGui::PopTextWrapPos();
      ImGui::PopFont();
      m->misalignment_shown = true;
    }
    plot::StripChartInput in;
    const std::string label = session.angleName(k, tr.chinese());
    in.series.samples = &session.series(k);
    in.series.colour = plot::carrierColour(k);
    in.series.label = label.c_str();
    if (!e.empty()) in.rom = plot::ValueRange{e.min_deg, e.max_deg};
    if (normal_shown) in.normal = plot::ValueRange{-c->normal.negative_deg, c->normal.positive_deg};
    const float hint_h = ImGui::GetTextLineHeightWithSpacing();
    const float plot_h = std::max(80.0f, ImGui::GetContentRegionAvail().y - hint_h);
    plot::drawStripChart("##present_plot", ImVec2(-1, plot_h), in, &ctx.state.plots.plot_view,
                         ctx.now_s);
    m->plot_drawn = true;
    ImGui::TextDisabled("%s", tr("F11: the technician's layout"));
  }
  ImGui::End();
}

}  // namespace

void applyUiTheme(UiTheme theme, float content_scale) {
  ImGuiStyle& style = ImGui::GetStyle();
  style = ImGuiStyle();
  ImGui::StyleColorsDark(&style);
  style.WindowRounding = 4.0f;
  style.FrameRounding = 3.0f;
  style.WindowBorderSize = 1.0f;
  style.WindowPadding = ImVec2(8, 6);
  style.ItemSpacing = ImVec2(6, 4);
  style.Colors[ImGuiCol_WindowBg].w = 0.94f;
  if (theme == UiTheme::Presentation) {  // white on black, no translucency, a bright accent
    style.WindowRounding = 0.0f;
    style.WindowBorderSize = 0.0f;
    style.WindowPadding = ImVec2(24, 16);
    style.Colors[ImGuiCol_WindowBg] = ImVec4(0, 0, 0, 1);
    style.Colors[ImGuiCol_ChildBg] = ImVec4(0, 0, 0, 1);
    style.Colors[ImGuiCol_Text] = ImVec4(1, 1, 1, 1);
    style.Colors[ImGuiCol_TextDisabled] = ImVec4(0.8f, 0.8f, 0.8f, 1);
    style.Colors[ImGuiCol_FrameBg] = ImVec4(0.1f, 0.1f, 0.1f, 1);
    style.Colors[ImGuiCol_Button] = ImVec4(0.2f, 0.2f, 0.2f, 1);
    style.Colors[ImGuiCol_ButtonHovered] = ImVec4(1.0f, 0.75f, 0.0f, 1);
    style.Colors[ImGuiCol_Border] = ImVec4(1, 1, 1, 0.6f);
  }
  style.ScaleAllSizes(content_scale);
}

PresentationLayout presentationLayout(int width, int height, float content_scale) {
  const float w = static_cast<float>(width), h = static_cast<float>(height);
  PresentationLayout l;
  // the band: a label line, the value line (the large font) and a direction line, whole at any
  // size (the fonts do not shrink with the screen: 250 px of 720 on a small projector)
  const float band_h = std::round(std::max(0.26f * h, 250.0f * content_scale));
  const float side_w = std::round(std::clamp(0.3f * w, 300.0f, 640.0f * content_scale));
  l.angles_pos = ImVec2(0, 0);
  l.angles_size = ImVec2(w, band_h);
  l.side_pos = ImVec2(w - side_w, band_h);
  l.side_size = ImVec2(side_w, std::max(1.0f, h - band_h));
  l.scene_x = 0;
  l.scene_y = static_cast<int>(band_h);
  l.scene_w = static_cast<int>(std::max(1.0f, w - side_w));
  l.scene_h = static_cast<int>(std::max(1.0f, h - band_h));
  l.scene_behind_band = l.scene_y;
  return l;
}

PresentationMetrics drawPresentation(PanelContext& ctx, const PresentationLayout& layout) {
  PresentationMetrics m;
  drawAnglesBand(ctx, layout, &m);
  drawSide(ctx, layout, &m);
  return m;
}

std::optional<CameraView> parseCameraView(std::string_view name) {
  static constexpr std::pair<std::string_view, CameraView> kNames[] = {
      {"joint", CameraView::Joint},     {"closeup", CameraView::CloseUp},
      {"whole", CameraView::WholeBody}, {"sagittal", CameraView::Sagittal},
      {"frontal", CameraView::Frontal}, {"transverse", CameraView::Transverse}};
  for (const auto& [n, v] : kNames)
    if (n == name) return v;
  return std::nullopt;
}

namespace {
void applyCameraView(HumanoidView& view, CameraView choice) {
  view.close_up = choice == CameraView::CloseUp;
  switch (choice) {
    case CameraView::Joint:
      view.frameJoint();
      break;
    case CameraView::CloseUp:  // from the front: the palm, the thumb, the forearm's turn
      view.lookFrom(render::ClinicalView::Frontal);
      break;
    case CameraView::WholeBody:
      view.wholeBody();
      break;
    case CameraView::Sagittal:
      view.lookFrom(render::ClinicalView::Sagittal);
      break;
    case CameraView::Frontal:
      view.lookFrom(render::ClinicalView::Frontal);
      break;
    case CameraView::Transverse:
      view.lookFrom(render::ClinicalView::Transverse);
      break;
  }
}
}  // namespace

void drawViewBar(PanelContext& ctx, ImVec2 scene_pos, float scene_w, bool* present) {
  HumanoidView& view = ctx.humanoid;
  const Translator& tr = ctx.tr;
  std::optional<CameraView>& request = ctx.state.view_request;
  if (request && ImGui::GetFrameCount() > 2) {  // the view was drawn: its aspect is known
    applyCameraView(view, *request);
    request.reset();
  }
  const float pad = 6.0f * ImGui::GetStyle().WindowPadding.x / 8.0f;
  if (*present) {  // pivot (0, 1): the bar's bottom-left corner, whatever its rows
    ImGui::SetNextWindowPos(ImVec2(scene_pos.x + pad, ImGui::GetIO().DisplaySize.y - pad), 0,
                            ImVec2(0.0f, 1.0f));
  } else {
    ImGui::SetNextWindowPos(ImVec2(scene_pos.x + pad, scene_pos.y + pad));
  }
  ImGui::SetNextWindowBgAlpha(0.55f);
  if (ImGui::Begin("###view_bar", nullptr, kBareWindow | ImGuiWindowFlags_AlwaysAutoResize)) {
    // a button goes on the next row where it would pass the 3D view's right edge (1366×768)
    const float right = scene_pos.x + scene_w - 2.0f * pad;
    bool first = true;
    const auto place = [&](const char* label) {
      const float w = ImGui::CalcTextSize(label).x + 2.0f * ImGui::GetStyle().FramePadding.x +
                      ImGui::GetFrameHeight();  // room for a checkbox's box too
      if (!first) {
        ImGui::SameLine();
        if (ImGui::GetCursorScreenPos().x + w > right) ImGui::NewLine();
      }
      first = false;
    };
    place(tr("Whole body"));
    if (ImGui::SmallButton(tr("Whole body"))) applyCameraView(view, CameraView::WholeBody);
    place(tr("Fit view"));
    if (ImGui::SmallButton(tr("Fit view"))) applyCameraView(view, CameraView::Joint);
    place(tr("Close-up"));
    ImGui::Checkbox(tr("Close-up"), &view.close_up);
    place(tr("Sagittal"));
    if (ImGui::SmallButton(tr("Sagittal"))) view.lookFrom(render::ClinicalView::Sagittal);
    place(tr("Frontal"));
    if (ImGui::SmallButton(tr("Frontal"))) view.lookFrom(render::ClinicalView::Frontal);
    place(tr("Transverse"));
    if (ImGui::SmallButton(tr("Transverse"))) view.lookFrom(render::ClinicalView::Transverse);
    place(tr("Turntable"));
    ImGui::Checkbox(tr("Turntable"), &view.turntable);
    const char* toggle = *present ? tr("Technician (F11)") : tr("Present (F11)");
    place(toggle);
    if (ImGui::SmallButton(toggle)) *present = !*present;
  }
  ImGui::End();
}

}  // namespace romscope::app
