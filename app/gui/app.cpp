#include "app/gui/app.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <stdexcept>

#include "render/gl/gl.h"
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include "app/gui/humanoid_view.h"
#include "app/gui/window.h"
#include "render/gl/fxaa_pass.h"
#include "render/gl/gl_context.h"
#include "render/gl/gl_error.h"
#include "render/gl/humanoid_scene.h"
#include "render/gl/offscreen.h"
#include "render/gl/orbit_camera.h"

namespace romscope::app {
namespace {

double msSince(std::int64_t t0) {
  return static_cast<double>(steadyNowNs() - t0) * 1e-6;
}

}  // namespace

App::App(AppOptions options) : options_(std::move(options)) {
  width_ = options_.width;
  height_ = options_.height;
  tr_.setLanguage(options_.language);
  openWindow();

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // the layout is computed; nothing to persist between runs
  content_scale_ = options_.content_scale > 0 ? options_.content_scale
                   : options_.offscreen       ? 1.0f
                                              : window_->contentScale();
  presenting_ = options_.present;
  applyUiTheme(presenting_ ? UiTheme::Presentation : UiTheme::Technician, content_scale_);
  loadUiFonts(&fonts_, content_scale_);
  ImGui_ImplGlfw_InitForOpenGL(window_->handle(), true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  imgui_ready_ = true;

  const std::string asset = findHumanoidAsset();
  try {
    humanoid_ = std::make_unique<HumanoidView>(asset);
  } catch (const std::exception& e) {  // a damaged asset: the generator makes the same figure
    std::fprintf(stderr, "romscope: %s; using the built-in humanoid generator instead\n", e.what());
    humanoid_ = std::make_unique<HumanoidView>("");
  }
  humanoid_->present = presenting_;
  if (presenting_ && !options_.offscreen) window_->setFullScreen(true);

  ExamSettings settings = session_.settings();
  settings.joint = options_.joint;
  settings.side = options_.side;
  settings.calibration = options_.calibration;
  settings.calibration_path = options_.calibration_path;
  settings.anatomical_zero = options_.anatomical_zero;
  if (!options_.carriers.empty()) {
    settings.carriers = options_.carriers;
    settings.proximal = options_.proximal;
    settings.distal = options_.distal;
    std::snprintf(panels_.exam.carriers_path.data(), panels_.exam.carriers_path.size(), "%s",
                  options_.carriers_path.c_str());
  }
  std::snprintf(panels_.calibration.calibration_path.data(),
                panels_.calibration.calibration_path.size(), "%s",
                options_.calibration_path.c_str());
  panels_.show_calibration = options_.calibration != nullptr;
  desk_ = SubjectDesk(options_.db);
  if (!options_.subject.empty()) {
    std::snprintf(panels_.subject.subject_id.data(), panels_.subject.subject_id.size(), "%s",
                  options_.subject.c_str());
    panels_.show_subject = true;
    desk_.find(options_.subject);
  }
  if (options_.examiner_calibrates) {  // the emulator's examiner calibrates, the panels follow
    ExamConfig session_plan;
    session_plan.joint = options_.joint;
    session_plan.side = options_.side;
    session_plan.calibration_session = true;
    panels_.calibration.follow_schedule = ExamSimulator(session_plan).schedule();
    panels_.calibration.follow_examiner = true;
    panels_.show_calibration = true;
    settings.calibration.reset();
    settings.pointer = PointerDefinition{ExamConfig::defaultPointer(), std::nullopt, std::nullopt};
  }
  session_.apply(settings);
  if (options_.scripted) {
    // the emulated subject of the seed, as `romscope sim`, measure and record serve it
    ExamConfig exam =
        emulatedExam(session_.settings().joint, session_.settings().side, options_.seed);
    exam.calibration_session = options_.examiner_calibrates;
    if (session_.calibrated()) {  // the subject wears the calibrated carriers
      exam.proximal = session_.settings().carriers[0];
      exam.distal = session_.settings().carriers[1];
    } else if (!options_.carriers.empty()) {  // or those given on the command line
      const auto& c = session_.settings().carriers;
      exam.proximal = c[static_cast<std::size_t>(session_.settings().proximal)];
      exam.distal = c[static_cast<std::size_t>(session_.settings().distal)];
    }
    scripted_.emplace(exam);
  } else {
    SourceRequest r;
    r.kind = SourceKind::Emulator;
    r.carriers = session_.settings().carriers;
    r.proximal = session_.settings().proximal;
    r.distal = session_.settings().distal;
    r.joint = settings.joint;
    r.side = settings.side;
    r.calibration_session = options_.examiner_calibrates;
    r.seed = options_.seed;  // the emulated subject of this seed (core/sim/emulated_subject.h)
    if (!options_.replay_path.empty()) {  // --replay: the recording, through the same session
      r.kind = SourceKind::Recording;
      r.address = options_.replay_path;
    }
    source_.open(r);
  }
  last_frame_ns_ = steadyNowNs();
}

// The antialiasing needs the renderer's name, which needs a context: the window opens hidden,
// and where the choice is MSAA for a visible window it opens again with a multisampled default
// framebuffer (GLFW fixes the samples when it creates the window).
void App::openWindow() {
  const bool visible = !options_.offscreen;
  const auto windowSamples = [&](const render::AntiAliasingChoice& c) {
    return visible && c.mode == render::AntiAliasing::Msaa ? c.samples : 0;
  };
  const render::AntiAliasingChoice guess = render::chooseAntiAliasing("", options_.anti_aliasing);
  const bool automatic =
      options_.anti_aliasing.mode == render::AntiAliasingRequest::Mode::Automatic;
  const int first_samples = automatic ? 0 : windowSamples(guess);
  window_ = std::make_unique<Window>(width_, height_, "romscope", false, first_samples);
  anti_aliasing_ = render::chooseAntiAliasing(render::glRendererString(), options_.anti_aliasing);
  if (windowSamples(anti_aliasing_) != first_samples) {
    window_.reset();  // the old one terminates GLFW: it goes before the new one opens
    window_ =
        std::make_unique<Window>(width_, height_, "romscope", false, windowSamples(anti_aliasing_));
  }
  if (visible) window_->show();
  window_->setVsync(options_.vsync && visible);
  if (options_.offscreen) {
    const int samples =
        anti_aliasing_.mode == render::AntiAliasing::Msaa ? anti_aliasing_.samples : 1;
    target_ = std::make_unique<render::OffscreenTarget>(width_, height_, samples);
  }
  if (anti_aliasing_.mode == render::AntiAliasing::Fxaa) {
    fxaa_ = std::make_unique<render::FxaaPass>(width_, height_);
    fxaa_marked_ = render::hasStencil(target_ ? target_->framebuffer() : 0);
  }
}

int App::msaaSamples() const {
  if (target_) return target_->samples();
  GLint samples = 0;  // the default framebuffer's
  render::OffscreenTarget::bindDefault();
  glGetIntegerv(GL_SAMPLES, &samples);
  return std::max(1, static_cast<int>(samples));
}

App::~App() {
  source_.close();
  humanoid_.reset();  // its GL objects go before the context
  fxaa_.reset();
  target_.reset();
  if (imgui_ready_) {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }
}

void App::setPresenting(bool on) {
  if (on == presenting_) return;
  presenting_ = on;
  humanoid_->present = on;
  applyUiTheme(on ? UiTheme::Presentation : UiTheme::Technician, content_scale_);
  panels_.relayout = true;  // the panels come back where the layout puts them
  if (!options_.offscreen) window_->setFullScreen(on);
}

void App::setContentScale(float scale) {
  if (!(scale > 0) || scale == content_scale_) return;
  content_scale_ = scale;
  ImGui::GetIO().Fonts->Clear();
  // reset in place: assigning a fresh UiFonts copies its empty ImVectors through
  // memcpy(dst, nullptr, 0), which UBSan rejects; loadUiFonts rebuilds the ranges itself
  fonts_.text = fonts_.large = fonts_.present_value = fonts_.present_label = nullptr;
  fonts_.present_label_steps = {};
  fonts_.cjk = false;
  fonts_.message.clear();
  loadUiFonts(&fonts_, scale);
  ImGui_ImplOpenGL3_DestroyFontsTexture();
  ImGui_ImplOpenGL3_CreateFontsTexture();
  font_texture_tuned_ = false;
  applyUiTheme(presenting_ ? UiTheme::Presentation : UiTheme::Technician, scale);
  panels_.relayout = true;
}

void App::applyPendingEdits() {
  if (!panels_.device.pending_source) return;
  SourceRequest r = *panels_.device.pending_source;
  panels_.device.pending_source.reset();
  if (scripted_) return;  // the scripted subject is not a device
  r.carriers = session_.settings().carriers;
  r.proximal = session_.settings().proximal;
  r.distal = session_.settings().distal;
  r.joint = session_.settings().joint;
  r.side = session_.settings().side;
  r.seed = options_.seed;
  source_.open(r);
  session_.apply(session_.settings());  // a new source: a new neutral and a new exam
  session_.resetClock();
  panels_.exam.auto_exam_started = false;
}

void App::handleCamera() {
  ImGuiIO& io = ImGui::GetIO();
  if (io.WantCaptureMouse) return;
  const ImVec2 m = io.MousePos;
  const bool inside = m.x >= static_cast<float>(panels_.scene_x) &&
                      m.x < static_cast<float>(panels_.scene_x + panels_.scene_w) &&
                      m.y >= static_cast<float>(panels_.scene_y) &&
                      m.y < static_cast<float>(panels_.scene_y + panels_.scene_h);
  if (!inside) return;
  if (ImGui::IsMouseDragging(ImGuiMouseButton_Left))
    humanoid_->camera().orbit(io.MouseDelta.x, io.MouseDelta.y);
  if (io.MouseWheel != 0) humanoid_->camera().zoom(io.MouseWheel);
  if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) humanoid_->frameJoint();
}

void App::buildUi() {
  PanelContext ctx{session_, source_, *humanoid_,      tr_, fonts_, panels_,
                   stream_,  desk_,   session_.timeS()};
  followExaminer(ctx);  // the examiner's calibration goes on whichever layout is shown
  bool present = presenting_;
  if (presenting_) {  // the body, the angles and one plot; none of the technician's panels
    const PresentationLayout l = presentationLayout(width_, height_, content_scale_);
    panels_.scene_x = l.scene_x;
    panels_.scene_y = l.scene_y;
    panels_.scene_w = l.scene_w;
    panels_.scene_h = l.scene_h;
    scene_behind_band_ = l.scene_behind_band;
    presentation_metrics_ = drawPresentation(ctx, l);
    drawViewBar(ctx, ImVec2(static_cast<float>(l.scene_x), static_cast<float>(l.scene_y)),
                static_cast<float>(l.scene_w), &present);
    handleCamera();
    if (present != presenting_) setPresenting(present);
    return;
  }
  scene_behind_band_ = 0;
  drawMenuBar(ctx, &tr_);
  drawDevicePanel(ctx);
  drawExamPanel(ctx);
  drawRecordingPanel(ctx);
  drawCalibrationPanel(ctx);
  drawAnglesPanel(ctx);
  drawMarkersPanel(ctx);
  drawPlotsPanel(ctx);
  drawTeachingPanel(ctx);
  drawSubjectPanel(ctx);
  drawHistoryPanel(ctx);
  drawViewBar(ctx, ImVec2(static_cast<float>(panels_.scene_x), static_cast<float>(panels_.scene_y)),
              static_cast<float>(panels_.scene_w), &present);
  panels_.relayout = false;
  handleCamera();
  if (present != presenting_) setPresenting(present);
}

// "automatic": the neutral captured and the exam started as soon as frames arrive
void App::startExamAutomatically() {
  if (!panels_.exam.auto_exam || !session_.hasFrame()) return;
  if (session_.neutralState() == NeutralState::None) session_.captureNeutral();
  if (session_.neutralState() == NeutralState::Ready && !session_.examRunning() &&
      !panels_.exam.auto_exam_started) {
    session_.startExam();
    panels_.exam.auto_exam_started = true;
  }
}

// Once: glyphs are drawn at their rasterised size on whole pixels, so nearest sampling shows the
// same text; on a software renderer it halves the cost of every UI fragment.
void App::tuneFontTexture() {
  if (font_texture_tuned_) return;
  const auto texture =
      static_cast<GLuint>(reinterpret_cast<std::uintptr_t>(ImGui::GetIO().Fonts->TexID));
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glBindTexture(GL_TEXTURE_2D, 0);
  font_texture_tuned_ = true;
}

// Drains the queue (or feeds the scripted subject) and solves; returns when the oldest frame
// drained was queued (0: none).
std::int64_t App::drainAndSolve(double dt, FrameTiming* t) {
  const std::int64_t t_drain = steadyNowNs();
  applyPendingEdits();
  std::int64_t oldest_queued = 0;
  if (scripted_) {
    virtual_time_s_ += 1.0 / options_.scripted_rate_hz;
    t->frames_drained = scripted_->feedUntil(virtual_time_s_, &session_);
    if (t->frames_drained > 0) oldest_queued = t_drain;  // made in-process as the drain began
    source_.showExternal("built-in emulator's subject, in-process on a virtual clock",
                         session_.frames(), options_.scripted_rate_hz);
  } else {
    t->frames_drained = source_.drain(&session_, dt);
    oldest_queued = source_.lastDrainOldestQueuedNs();
  }
  t->late_frames = 0;
  if (oldest_queued > 0 && previous_drain_ns_ > 0 && oldest_queued < previous_drain_ns_)
    t->late_frames = 1;  // it was already queued when the previous frame drained: it waited a frame
  previous_drain_ns_ = t_drain;
  startExamAutomatically();
  humanoid_->advance(scripted_ ? 1.0 / options_.scripted_rate_hz : dt);
  humanoid_->update(session_, panels_);
  stream_.publish(session_);  // OpenIGTLink: never waits for a client
  t->drain_solve_ms = msSince(t_drain);
  return oldest_queued;
}

// The UI (CPU only): the backends' new frame, the layout and every panel into ImGui's draw data.
void App::buildFrameUi(double dt, FrameTiming* t) {
  int fb_w = width_, fb_h = height_;
  if (!target_) window_->framebufferSize(&fb_w, &fb_h);
  const bool resized = fb_w != layout_w_ || fb_h != layout_h_;
  layout_w_ = fb_w;
  layout_h_ = fb_h;
  width_ = fb_w;
  height_ = fb_h;
  const std::int64_t t_backend = steadyNowNs();
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();  // asks the X server for the window and cursor: platform time
  tuneFontTexture();
  if (!target_ && options_.content_scale <= 0) setContentScale(window_->contentScale());
  if (target_) {  // a hidden window: the offscreen target is the display
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(static_cast<float>(width_), static_cast<float>(height_));
    io.DisplayFramebufferScale = ImVec2(1, 1);
    io.DeltaTime =
        static_cast<float>(scripted_ ? 1.0 / options_.scripted_rate_hz : std::max(dt, 1e-4));
  }
  t->platform_ms += msSince(t_backend);
  const std::int64_t t_ui = steadyNowNs();
  ImGui::NewFrame();
  if (ImGui::IsKeyPressed(GLFW_KEY_F11, false)) setPresenting(!presenting_);
  layoutPanels(&panels_, width_, height_, resized);
  buildUi();
  ImGui::Render();
  t->ui_build_ms = msSince(t_ui);
}

// GL: one clear, the scene and its antialiasing, then ImGui over it, then the swap.
void App::drawFrameGl(FrameTiming* t) {
  const std::int64_t t_gl = steadyNowNs();
  if (target_) {
    target_->bind();
  } else {
    render::OffscreenTarget::bindDefault();
    glViewport(0, 0, width_, height_);
  }
  // one clear of the whole framebuffer in the view's colour: the scene does not clear its
  // viewport again (scissored, that is a full-screen quad on llvmpipe)
  glDisable(GL_SCISSOR_TEST);
  const glm::vec4 background = humanoid_->background();
  glClearColor(background.r, background.g, background.b, background.a);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  if (fxaa_) fxaa_->resize(width_, height_);
  humanoid_->mark_drawn = fxaa_ && fxaa_marked_;
  // the rows behind the angle band (presentation mode) are part of the drawn view
  const int view_y = panels_.scene_y - scene_behind_band_;
  const int view_h = panels_.scene_h + scene_behind_band_;
  humanoid_->draw(panels_.scene_x, view_y, panels_.scene_w, view_h, height_, scene_behind_band_,
                  true);
  if (target_ && split_gl_timing_) {  // a sync point: only for the bench's breakdown pass
    glFinish();
    t->scene_ms = msSince(t_gl);
  }
  if (fxaa_) {  // only where the figure and its overlays are: the rest is background and grid
    const std::array<int, 4> r = humanoid_->contentRect();
    // marked: only what the scene drew (its stencil), not the background around the figure
    fxaa_->apply(target_ ? target_->framebuffer() : 0, r[0], r[1], r[2], r[3],
                 fxaa_marked_ ? render::kDrawnStencil : -1);
  }
  // Offscreen, the scene's samples are resolved before the panels: ImGui antialiases its own
  // edges, and drawing it into the multisampled target tripled its cost on llvmpipe.
  if (target_) target_->resolve();
  if (target_ && split_gl_timing_) {
    glFinish();
    t->aa_ms = msSince(t_gl) - t->scene_ms;
  }
  glViewport(0, 0, width_, height_);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  if (target_) {
    glFinish();
  } else {
    window_->swap();
  }
  t->gl_ms = msSince(t_gl);
}

FrameTiming App::frame() {
  FrameTiming t;
  const std::int64_t start = steadyNowNs();
  const double dt = std::clamp(static_cast<double>(start - last_frame_ns_) * 1e-9, 0.0, 0.25);
  last_frame_ns_ = start;
  const std::int64_t t_platform = steadyNowNs();
  glfwPollEvents();
  t.platform_ms = msSince(t_platform);
  const std::int64_t oldest_queued = drainAndSolve(dt, &t);
  buildFrameUi(dt, &t);
  drawFrameGl(&t);
  const std::int64_t end = steadyNowNs();
  t.total_ms = static_cast<double>(end - start) * 1e-6;
  if (oldest_queued > 0) {
    t.queue_to_screen_ms = static_cast<double>(end - oldest_queued) * 1e-6;
    panels_.queue_to_screen_ms += 0.1 * (t.queue_to_screen_ms - panels_.queue_to_screen_ms);
  }
  if (dt > 0) panels_.render_fps += 0.05 * (1.0 / dt - panels_.render_fps);
  ++frame_index_;
  return t;
}

int App::run(const std::function<bool()>& stop_requested) {
  while (!window_->shouldClose() && !(stop_requested && stop_requested())) {
    if (window_->iconified()) {
      // nothing to show: sleep, but keep draining so recording and the exam go on
      glfwWaitEventsTimeout(0.05);
      source_.drain(&session_, 0.05);
      stream_.publish(session_);
      last_frame_ns_ = steadyNowNs();
      continue;
    }
    frame();
  }
  source_.close();
  return 0;
}

std::vector<std::uint8_t> App::readPixels() const {
  if (target_) target_->bindForReading();
  return render::readPixelsRgba(width_, height_);
}

void App::writeScreenshot(const std::string& png_path) const {
  render::writePng(png_path, width_, height_, readPixels());
}

std::string App::glErrors() const {
  return render::glErrors();
}

}  // namespace romscope::app
