#pragma once
#include <memory>
#include <string>

#include "render/camera.h"
#include "render/image.h"
#include "render/overlays.h"
#include "sim/world.h"

namespace render {

// Opens libOSMesa now: the first Renderer does otherwise (it is not loaded
// at start-up, render/src/osmesa_library.h). Thread-safe; a Renderer made
// meanwhile waits for it. Throws std::runtime_error as the constructor does
// when the library cannot be opened.
void load_renderer_library();

// Off-screen rendering of a World's visuals with OSMesa (Mesa's software
// rasterizer): needs no display and no GPU. Each Renderer owns its own GL
// context and makes it current on the calling thread for each call, so
// Renderers must not be shared between threads, but several may live in one.
// Same world state, camera and overlays => the same pixels, for any
// LP_NUM_THREADS. Triangles come from sim::tessellate(), the ray caster's,
// so depth agrees with the simulated sensors.
class Renderer {
 public:
  // Throws std::invalid_argument unless 1 <= width, height <= 4096, and
  // std::runtime_error when OSMesa cannot make the context.
  Renderer(int width, int height);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  int width() const;
  int height() const;
  // GL_RENDERER of the context, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)", for reports.
  std::string gl_renderer();

  // Lit colours of the visuals with the overlays on top.
  Image render(const sim::World& world, const CameraSpec& camera, const Overlays& overlays = {});
  // Each body in one flat colour: its id (IdImage::bodies maps it back).
  IdImage render_ids(const sim::World& world, const CameraSpec& camera);
  // Metric depth along the optical axis (m), NaN where nothing is drawn.
  DepthImage render_depth(const sim::World& world, const CameraSpec& camera);
  // Pixels of `body` the camera sees (occlusion included); throws
  // std::invalid_argument for an unknown body.
  int visible_pixels(const sim::World& world, const CameraSpec& camera, const std::string& body);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace render
