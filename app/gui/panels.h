#pragma once
// The visualiser's panels. Each is a free function of one PanelContext; the state a panel keeps
// between frames (text fields, choices, plot and marker views) is its own struct (DevicePanelState,
// ExamPanelState, ...) in PanelState, owned by the App; the services (the OpenIGTLink server, the
// subject desk) are the App's and reach the panels through the context. Panels act on the session
// at once; a source change is queued in DevicePanelState and the App applies it before the frame
// is drawn.
#include <array>
#include <cstdint>
#include <imgui.h>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "app/gui/fonts.h"
#include "app/gui/i18n.h"
#include "app/session/exam_session.h"
#include "app/session/source_control.h"
#include "app/session/stream_control.h"
#include "app/session/subject_desk.h"
#include "core/sim/exam_model.h"
#include "render/plot/marker_view.h"
#include "render/plot/strip_chart.h"

namespace romscope::app {

class HumanoidView;

enum PanelId {
  kDevicePanel,
  kExamPanel,
  kRecordingPanel,
  kAnglesPanel,
  kMarkersPanel,
  kPlotsPanel,
  kTeachingPanel,
  kCalibrationPanel,
  kSubjectPanel,
  kHistoryPanel,
  kPanelCount
};
struct PanelRect {
  float x = 0, y = 0, w = 100, h = 100;
};

// What each panel keeps between frames, one struct per panel.
struct DevicePanelState {
  int source_kind = 0;  // SourceKind
  std::vector<std::string> ports;
  int port_choice = 0;
  std::array<char, 256> serial_path{};
  std::array<char, 128> tcp_address{};
  std::optional<SourceRequest> pending_source;  // applied by the App before drawing
  // Streaming: the OpenIGTLink server's address and rate (the server is the App's)
  std::array<char, 64> stream_address{'1', '8', '9', '4', '4'};
  float stream_rate_hz = 0;  // 0: every displayed frame
  DevicePanelState();
};

struct ExamPanelState {
  bool auto_exam = true;           // capture the neutral and start as soon as frames arrive
  bool auto_exam_started = false;  // the automatic start happened for this exam
  std::array<char, 512> carriers_path{};
  std::string carriers_message;
};

struct CalibrationPanelState {
  std::array<char, 512> calibration_path{};
  std::string calibration_message;
  std::array<char, 512> pointer_path{};
  std::array<char, 512> save_calibration_path{};
  std::string live_message;
  // following the built-in emulator's examiner through its calibration session
  bool follow_examiner = false;
  bool pointer_section_opened = false;  // opened once for a calibration session (then the user's)
  std::uint64_t follow_from_frame = 0;
  CalibrationSchedule follow_schedule;
  CalibrationPanelState();
};

// Subject (and History): the subject's fields; the store is the App's SubjectDesk
struct SubjectPanelState {
  std::array<char, 65> subject_id{};
  std::array<char, 128> subject_name{};
  int subject_sex = 0;  // 0 not given, 1 F, 2 M
  int subject_birth_year = 0;
};

struct PlotsPanelState {
  plot::StripChartView plot_view;
  std::vector<plot::DrawnLabel> drawn_labels;  // the charts' texts, while audited
  PlotsPanelState() { plot_view.span_s = 20; }
};

struct MarkersPanelState {
  plot::MarkerViewState marker_view;
  std::vector<plot::DrawnLabel> drawn_labels;  // the view's texts, while audited
  bool marker_view_fitted = false;
  float view_bottom_y = 0, below_view_h = 0;  // the panel's height under the view, last frame
  std::vector<plot::MarkerViewMarker> marker_scratch;
  std::vector<plot::MarkerViewCarrier> carrier_scratch;
  std::vector<std::string> label_scratch;
};

struct RecordingPanelState {
  std::array<char, 512> record_path{};
  std::array<char, 512> replay_path{};
  std::string recording_message;
  RecordingPanelState();
};

struct TeachingPanelState {
  int teach_first = 4;   // ZXY (index into allEulerSequences())
  int teach_second = 5;  // ZYX, the paper's
  bool show_ghost = true, show_gizmo = true, show_arc = true;
};

// The display's frame rate as measured over wall time. A few frames (a screenshot's) span too
// little time to claim a rate: none is shown until kMinSpanNs of frames have been counted.
struct FrameRateMeter {
  static constexpr std::int64_t kMinSpanNs = 1'000'000'000;
  std::int64_t window_start_ns = 0;
  int frames_in_window = 0;
  double fps = 0;
  bool measured = false;
};
void noteDisplayedFrame(FrameRateMeter* meter, std::int64_t now_ns);
std::optional<double> measuredFps(const FrameRateMeter& meter);  // nullopt: not yet measured

// The 3D view's camera choices, as the view bar offers them and `romscope --view` names them.
enum class CameraView { Joint, CloseUp, WholeBody, Sagittal, Frontal, Transverse };
// joint, closeup, whole, sagittal, frontal, transverse; nullopt for any other name
std::optional<CameraView> parseCameraView(std::string_view name);

// The App's view state: which panels show, each panel's own state, and the layout.
struct PanelState {
  bool show_device = true, show_exam = true, show_angles = true, show_plots = true;
  bool show_markers = true, show_recording = true, show_teaching = true;
  bool show_calibration = false;  // shown with a calibration or from the View menu
  bool show_subject = false, show_history = false;  // the store: from the View menu
  DevicePanelState device;
  ExamPanelState exam;
  CalibrationPanelState calibration;
  SubjectPanelState subject;
  PlotsPanelState plots;
  MarkersPanelState markers;
  RecordingPanelState recording;
  TeachingPanelState teaching;
  // the layout: panel rects, applied on the first frame and when the size changes (relayout)
  std::array<PanelRect, kPanelCount> rects{};
  bool relayout = true;
  bool layout_dirty = false;  // a panel was shown or hidden: lay out again next frame
  // the height each panel's content needed last frame (0: not drawn yet), which the layout gives
  // it; and the panels the layout has put aside for others the user opened (not drawn meanwhile)
  std::array<float, kPanelCount> needed_h{};
  std::array<bool, kPanelCount> displaced{};
  // the panels the layout gave less than they need (their column is full): they scroll
  std::array<bool, kPanelCount> scrolls{};
  std::array<ImGuiID, kPanelCount> window_ids{};  // each panel's ImGui window (for the audit)
  // --view: the camera the view bar sets once the 3D view has been drawn (its aspect known)
  std::optional<CameraView> view_request;
  // measured by the App, shown to the user (what peers' users ask for: the rates and latency)
  double render_fps = 0;
  FrameRateMeter display_rate;    // what the menu bar shows (the menu bar counts the frames)
  double queue_to_screen_ms = 0;  // the last drained tracker frame: queue → on screen
  // where the 3D scene goes (pixels, top-left origin), set by the layout
  int scene_x = 0, scene_y = 0, scene_w = 1, scene_h = 1;
};

struct PanelContext {
  ExamSession& session;
  SourceControl& source;
  HumanoidView& humanoid;
  const Translator& tr;
  const UiFonts& fonts;
  PanelState& state;
  // the App's services the panels drive
  StreamControl& stream;  // the OpenIGTLink server (fed by the App after each drain)
  SubjectDesk& desk;      // the store (opened on first use) and the subject
  double now_s;           // session time, for the plots
};

// Positions and sizes every panel for a framebuffer of w×h and sets the scene rect: a left column
// (Device, Exam, Recording), a right one (Live angles, then Calibration / Subject / History when
// open, else Teaching and Markers) and the plots under the scene, which no panel covers.
void layoutPanels(PanelState* state, int width, int height, bool force);

// One panel's ImGui window at the layout's rect, with a language-independent ID; nothing when
// the user closed it (*open false). Ends the window when it goes out of scope.
class PanelWindow {
 public:
  PanelWindow(PanelContext& ctx, const char* english_title, const char* id, int which, bool* open);
  ~PanelWindow();
  PanelWindow(const PanelWindow&) = delete;
  PanelWindow& operator=(const PanelWindow&) = delete;
  explicit operator bool() const { return visible_; }

 private:
  bool begun_ = false, visible_ = false;
  PanelState* state_ = nullptr;
  int which_ = 0;
};

void drawMenuBar(PanelContext& ctx, Translator* tr);
void drawDevicePanel(PanelContext& ctx);
void drawExamPanel(PanelContext& ctx);
void drawAnglesPanel(PanelContext& ctx);
void drawPlotsPanel(PanelContext& ctx);
void drawMarkersPanel(PanelContext& ctx);
void drawRecordingPanel(PanelContext& ctx);
void drawTeachingPanel(PanelContext& ctx);
void drawCalibrationPanel(PanelContext& ctx);
void drawSubjectPanel(PanelContext& ctx);
void drawHistoryPanel(PanelContext& ctx);
// The live part of the Calibration panel; true when it changed the settings.
bool drawLiveCalibration(PanelContext& ctx, ExamSettings* settings);
// While the built-in emulator's examiner calibrates: follow its timetable (every frame, whether
// or not the Calibration panel is shown), and apply the calibration once its exam begins.
void followExaminer(PanelContext& ctx);

// The text audit (issue 19 items 6 and 9): while recording, every text the panels draw through
// ui:: (and every labelled widget noted with auditLastItem) is kept with its item rect and the
// rect it must fit, the window's visible content or the table cell's clip rect. Tests read it
// after a frame; off, it costs one branch per text.
struct DrawnText {
  std::string window;  // the ImGui window's name
  std::string text;
  ImVec2 min, max;            // the item's rect
  ImVec2 clip_min, clip_max;  // where it must fit
  float widest_word = 0;      // its widest unbreakable run: wider than the room is cut mid-word
};
struct TextAudit {
  bool recording = false;
  // also every text ImGui renders in the panels and the menu bar (buttons, headers, folded
  // sections opened for it): loggedText()
  bool log_all = false;
  std::string logged;
  int frame = -1;  // ImGui's frame count of `texts`; a new frame starts them afresh
  std::vector<DrawnText> texts;
};
TextAudit& textAudit();
// Every text ImGui rendered in the panels since the last call while log_all was on.
std::string loggedText();
void auditLastItem(const char* text);  // the last item, as drawn, against the current clip rect
// Where a chart or view drawn next records its texts: `scratch`, emptied, while the audit
// records or logs, else nowhere (nullptr).
std::vector<plot::DrawnLabel>* labelLog(std::vector<plot::DrawnLabel>* scratch);
// The texts a chart or view drew straight to its draw list, into the audit: each against the
// rect it must fit (but for those anchored in 3D), and into the log.
void auditDrawnLabels(const std::vector<plot::DrawnLabel>& labels);
// Whether a drawn text fits where it must (within half a pixel).
bool fits(const DrawnText& t);
// After a frame: panel windows that overlap each other, leave the display, cover the 3D view's
// rect, or hold more than they show (content that needs scrolling); one line each.
std::vector<std::string> layoutProblems(const PanelState& state, int width, int height);

// The panels' text helpers: ImGui's, recorded for the audit.
namespace ui {
void Text(const char* fmt, ...) IM_FMTARGS(1);
void TextUnformatted(const char* text, const char* text_end = nullptr);
void TextColored(const ImVec4& colour, const char* fmt, ...) IM_FMTARGS(2);
void TextDisabled(const char* fmt, ...) IM_FMTARGS(1);
void TextWrapped(const char* fmt, ...) IM_FMTARGS(1);
// The width of the text's widest run a line may not break inside (a word; CJK breaks anywhere).
float widestWordWidth(const char* text);
// ImGui's header row, each header recorded against its column (ImGui ellipsises one too wide).
void TableHeadersRow();
}  // namespace ui

// Formatting shared by the panels.
std::string formatDeg(double value, int decimals = 1);  // "+12.3°", "—" for NaN
std::string presetTitle(const JointPreset& preset, const Translator& tr);  // "right elbow", "右肘"
// "carrying angle 31°: the carriers are probably misaligned with the anatomy; a calibration
// removes it" (translated) while the uncalibrated run's undriven angle swings
// (core/exam/plausibility.h); "" otherwise. The Live angles panel and presentation mode show it.
std::string misalignmentLine(const ExamSession& session, const Translator& tr);
inline const ImVec4 kMisalignmentColour(1.0f, 0.55f, 0.3f, 1.0f);
void helpMarker(const char* text);
const char* stateText(
    const Translator& tr,
    AcquisitionState state);  // "tracking", "跟踪中"                      // "(?)" with a tooltip

}  // namespace romscope::app
