// Which antialiasing the view gets (render/gl/antialiasing.h): FXAA on a software rasteriser,
// MSAA 4× on a GPU, and what --aa / --msaa force.
#include "render/gl/antialiasing.h"

#include <doctest/doctest.h>

namespace romscope::render {
namespace {

using Mode = AntiAliasingRequest::Mode;

TEST_CASE("software rasterisers are told apart from GPUs by GL_RENDERER") {
  for (const char* software :
       {"llvmpipe (LLVM 15.0.6, 256 bits)", "softpipe", "Software Rasterizer", "Mesa X11 swrast",
        "zink (llvmpipe (LLVM 15.0.6, 256 bits))", "GDI Generic", "Microsoft Basic Render Driver",
        "Apple Software Renderer", "LLVMPIPE (LLVM 12, 128 bits)"})
    CHECK_MESSAGE(isSoftwareRenderer(software), software);
  for (const char* gpu :
       {"NVIDIA H100 80GB HBM3/PCIe/SSE2", "AMD Radeon RX 7900 XTX (radeonsi, navi31, LLVM 15.0.6)",
        "Mesa Intel(R) UHD Graphics 620 (KBL GT2)", "Apple M2", "virgl (NVIDIA GeForce RTX 3060)",
        ""})
    CHECK_MESSAGE(!isSoftwareRenderer(gpu), gpu);
}

TEST_CASE("automatic: FXAA on llvmpipe, MSAA 4x on a GPU") {
  const AntiAliasingChoice soft = chooseAntiAliasing("llvmpipe (LLVM 15.0.6, 256 bits)", {});
  CHECK(soft.mode == AntiAliasing::Fxaa);
  CHECK(soft.samples == 1);
  CHECK(soft.automatic);
  CHECK(describe(soft) == "fxaa (automatic)");
  const AntiAliasingChoice gpu = chooseAntiAliasing("NVIDIA H100 80GB HBM3/PCIe/SSE2", {});
  CHECK(gpu.mode == AntiAliasing::Msaa);
  CHECK(gpu.samples == 4);
  CHECK(describe(gpu) == "msaa 4x (automatic)");
}

TEST_CASE("a request forces its mode on either renderer") {
  for (const char* renderer : {"llvmpipe (LLVM 15.0.6, 256 bits)", "AMD Radeon Pro W6800"}) {
    CHECK(chooseAntiAliasing(renderer, {Mode::None, 1}).mode == AntiAliasing::None);
    CHECK(chooseAntiAliasing(renderer, {Mode::Fxaa, 1}).mode == AntiAliasing::Fxaa);
    const AntiAliasingChoice msaa = chooseAntiAliasing(renderer, msaaRequest(8));
    CHECK(msaa.mode == AntiAliasing::Msaa);
    CHECK(msaa.samples == 8);
    CHECK(!msaa.automatic);
    CHECK(chooseAntiAliasing(renderer, msaaRequest(1)).mode == AntiAliasing::None);
  }
}

TEST_CASE("--aa names parse; anything else is refused") {
  CHECK(parseAntiAliasing("auto")->mode == Mode::Automatic);
  CHECK(parseAntiAliasing("FXAA")->mode == Mode::Fxaa);
  CHECK(parseAntiAliasing("none")->mode == Mode::None);
  CHECK(parseAntiAliasing("msaa")->msaa_samples == 4);
  CHECK(parseAntiAliasing("msaa8")->msaa_samples == 8);
  CHECK(!parseAntiAliasing("msaa3"));
  CHECK(!parseAntiAliasing("smaa"));
  CHECK(!parseAntiAliasing(""));
}

}  // namespace
}  // namespace romscope::render
