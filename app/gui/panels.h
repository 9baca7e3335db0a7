#pragma once
// The visualiser's panels. Each is a free function of one PanelContext; the state a panel keeps
// between frames (text fields, choices, plot and marker views) is its own struct (DevicePanelState,
// ExamPanelState, ...) in PanelState, owned by the App; the services (the OpenIGTLink server, the
// subject desk) are the App's and reach the panels through the context. Panels act on the session
// at once; a source change is queued in DevicePanelState and the App applies it before the frame
// is drawn.
#include <array>
#include <imgui.h>
#include <optional>
#include <string>
#include <vector>

#include "app/gui/fonts.h"
#include "app/gui/i18n.h"
#include "app/session/subject_desk.h"
#include "app/session/exam_session.h"
#include "app/session/source_control.h"
#include "app/session/stream_control.h"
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
  PlotsPanelState() { plot_view.span_s = 20; }
};

struct MarkersPanelState {
  plot::MarkerViewState marker_view;
  bool marker_view_fitted = false;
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
  // measured by the App, shown to the user (what peers' users ask for: the rates and latency)
  double render_fps = 0;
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

// Positions and sizes every panel for a framebuffer of w×h and sets the scene rect.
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

// Formatting shared by the panels.
std::string formatDeg(double value, int decimals = 1);  // "+12.3°", "—" for NaN
std::string presetTitle(const JointPreset& preset, const Translator& tr);  // "right elbow", "右肘"
void helpMarker(const char* text);
const char* stateText(
    const Translator& tr,
    AcquisitionState state);  // "tracking", "跟踪中"                      // "(?)" with a tooltip

}  // namespace romscope::app
