#pragma once
// Which antialiasing the visualiser's 3D view gets. A software rasteriser (Mesa's llvmpipe,
// softpipe, the old swrast) shades every MSAA sample on the CPU, which tripled the frame there
// (docs/figures.md §8.2), so it gets FXAA, one full-screen pass over the resolved scene; a
// hardware GPU gets MSAA 4×. A request on the command line (--aa, --msaa N) overrides the choice.
#include <optional>
#include <string>
#include <string_view>

namespace romscope::render {

enum class AntiAliasing { None, Fxaa, Msaa };

inline constexpr int kDefaultMsaaSamples = 4;

struct AntiAliasingRequest {
  enum class Mode { Automatic, None, Fxaa, Msaa };
  Mode mode = Mode::Automatic;
  int msaa_samples = kDefaultMsaaSamples;  // with Mode::Msaa
};

struct AntiAliasingChoice {
  AntiAliasing mode = AntiAliasing::None;
  int samples = 1;         // MSAA samples asked for; 1 unless mode is Msaa
  bool automatic = false;  // chosen from the renderer, not forced
};

// GL_RENDERER names a CPU rasteriser (case-insensitive): llvmpipe, softpipe, swrast, "Software
// Rasterizer", Windows' "GDI Generic" and "Microsoft Basic Render Driver", Apple's software
// renderer. zink or virgl over llvmpipe name it too and count as software.
bool isSoftwareRenderer(std::string_view gl_renderer);

AntiAliasingChoice chooseAntiAliasing(std::string_view gl_renderer,
                                      const AntiAliasingRequest& request);

// "none", "fxaa", "msaa"
std::string_view antiAliasingName(AntiAliasing mode);
// "fxaa", "msaa 4x", "none"; with "(automatic)" when chosen from the renderer
std::string describe(const AntiAliasingChoice& choice);

// "auto", "fxaa", "msaa" (4×), "msaa2"/"msaa4"/"msaa8", "none"; nullopt for anything else.
std::optional<AntiAliasingRequest> parseAntiAliasing(std::string_view text);
// --msaa N: N samples of MSAA, 1 meaning none.
AntiAliasingRequest msaaRequest(int samples);

}  // namespace romscope::render
