#include "render/gl/antialiasing.h"

#include <algorithm>
#include <array>
#include <cctype>

namespace romscope::render {
namespace {

std::string lower(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

}  // namespace

bool isSoftwareRenderer(std::string_view gl_renderer) {
  static constexpr std::array<std::string_view, 7> kSoftware = {
      "llvmpipe",         "softpipe",
      "swrast",           "software rasterizer",
      "gdi generic",      "basic render driver",
      "software renderer"};
  const std::string name = lower(gl_renderer);
  return std::any_of(kSoftware.begin(), kSoftware.end(),
                     [&](std::string_view s) { return name.find(s) != std::string::npos; });
}

AntiAliasingChoice chooseAntiAliasing(std::string_view gl_renderer,
                                      const AntiAliasingRequest& request) {
  using Mode = AntiAliasingRequest::Mode;
  switch (request.mode) {
    case Mode::None:
      return {AntiAliasing::None, 1, false};
    case Mode::Fxaa:
      return {AntiAliasing::Fxaa, 1, false};
    case Mode::Msaa:
      if (request.msaa_samples <= 1) return {AntiAliasing::None, 1, false};
      return {AntiAliasing::Msaa, request.msaa_samples, false};
    case Mode::Automatic:
      break;
  }
  if (isSoftwareRenderer(gl_renderer)) return {AntiAliasing::Fxaa, 1, true};
  return {AntiAliasing::Msaa, kDefaultMsaaSamples, true};
}

std::string_view antiAliasingName(AntiAliasing mode) {
  switch (mode) {
    case AntiAliasing::None:
      return "none";
    case AntiAliasing::Fxaa:
      return "fxaa";
    case AntiAliasing::Msaa:
      return "msaa";
  }
  return "none";
}

std::string describe(const AntiAliasingChoice& choice) {
  std::string text(antiAliasingName(choice.mode));
  if (choice.mode == AntiAliasing::Msaa) text += " " + std::to_string(choice.samples) + "x";
  if (choice.automatic) text += " (automatic)";
  return text;
}

std::optional<AntiAliasingRequest> parseAntiAliasing(std::string_view text) {
  using Mode = AntiAliasingRequest::Mode;
  const std::string t = lower(text);
  if (t == "auto") return AntiAliasingRequest{Mode::Automatic, kDefaultMsaaSamples};
  if (t == "none" || t == "off") return AntiAliasingRequest{Mode::None, 1};
  if (t == "fxaa") return AntiAliasingRequest{Mode::Fxaa, 1};
  if (t == "msaa") return AntiAliasingRequest{Mode::Msaa, kDefaultMsaaSamples};
  for (int samples : {2, 4, 8})
    if (t == "msaa" + std::to_string(samples)) return AntiAliasingRequest{Mode::Msaa, samples};
  return std::nullopt;
}

AntiAliasingRequest msaaRequest(int samples) {
  using Mode = AntiAliasingRequest::Mode;
  if (samples <= 1) return {Mode::None, 1};
  return {Mode::Msaa, samples};
}

}  // namespace romscope::render
