#include "render/renderer.h"

#include <GL/osmesa.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <stdexcept>

#include "mesh_cache.h"
#include "osmesa_library.h"
#include "overlay_draw.h"

namespace render {
namespace {

constexpr int kMaxSize = 4096;  // pixels; OSMesa's own limit is higher, but larger frames are a mistake here

enum class Pass { kColour, kIds, kDepth };

void check_camera(const CameraSpec& c) {
  const auto bad = [&c](const std::string& what) {
    return std::invalid_argument("camera '" + c.name + "': " + what);
  };
  if (!c.pose.matrix().allFinite()) throw bad("pose is not finite");
  if (!(c.near_m > 0.0) || !(c.far_m > c.near_m) || !std::isfinite(c.far_m)) throw bad("need 0 < near_m < far_m");
  if (c.projection == Projection::kPerspective && !(c.hfov_deg > 0.0 && c.hfov_deg < 170.0)) {
    throw bad("hfov_deg must be in (0, 170)");
  }
  if (c.projection == Projection::kOrthographic && !(c.ortho_half_width_m > 0.0 && c.ortho_half_height_m > 0.0)) {
    throw bad("orthographic half extents must be positive");
  }
}

// GL's clip-space projection for a w x h image; see CameraSpec for the intrinsics.
Eigen::Matrix4d projection(const CameraSpec& c, int w, int h) {
  const double n = c.near_m, f = c.far_m;
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  if (c.projection == Projection::kPerspective) {
    const double fx = (w / 2.0) / std::tan(c.hfov_deg * std::numbers::pi / 360.0);
    p(0, 0) = 2.0 * fx / w;
    p(1, 1) = 2.0 * fx / h;
    p(2, 2) = -(f + n) / (f - n);
    p(2, 3) = -2.0 * f * n / (f - n);
    p(3, 2) = -1.0;
  } else {
    // Square pixels, both extents visible.
    const double metres_per_px = std::max(c.ortho_half_width_m / (w / 2.0), c.ortho_half_height_m / (h / 2.0));
    p(0, 0) = 1.0 / (metres_per_px * w / 2.0);
    p(1, 1) = 1.0 / (metres_per_px * h / 2.0);
    p(2, 2) = -2.0 / (f - n);
    p(2, 3) = -(f + n) / (f - n);
    p(3, 3) = 1.0;
  }
  return p;
}

// World to GL eye coordinates (x right, y up, looking down -z).
Eigen::Matrix4d view(const CameraSpec& c) {
  Eigen::Isometry3d gl_eye = c.pose;
  gl_eye.linear() = c.pose.linear() * Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
  return gl_eye.inverse().matrix();
}

}  // namespace

struct Renderer::Impl {
  int width = 0;
  int height = 0;
  OSMesaContext context = nullptr;
  std::vector<std::uint8_t> buffer;  // OSMesa draws here: RGBA, bottom row first
  std::vector<float> depth;          // scratch for depth readback, bottom row first
  MeshCache meshes;

  // Here rather than in ~Renderer, so a constructor that throws after
  // creating the context still frees it.
  ~Impl() {
    if (context != nullptr) OSMesaDestroyContext(context);
  }

  void make_current() {
    if (!OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, width, height)) {
      throw std::runtime_error("OSMesa: cannot make the " + std::to_string(width) + "x" + std::to_string(height) +
                               " context current");
    }
  }

  void begin(const CameraSpec& camera, Pass pass) {
    check_camera(camera);
    make_current();
    glViewport(0, 0, width, height);
    // Exact colours matter for the ID pass and byte-identical output: no
    // dithering, no blending, no smoothing anywhere unless asked.
    glDisable(GL_DITHER);
    glDisable(GL_BLEND);
    glDisable(GL_CULL_FACE);  // some meshes are open or wound inconsistently
    glDisable(GL_LIGHTING);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDepthRange(0.0, 1.0);
    const GLboolean write_colour = pass == Pass::kDepth ? GL_FALSE : GL_TRUE;
    glColorMask(write_colour, write_colour, write_colour, write_colour);
    if (pass == Pass::kColour) {
      glClearColor(0.13f, 0.14f, 0.17f, 1.0f);
    } else {
      glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    }
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(projection(camera, width, height).data());
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixd(view(camera).data());
    if (pass == Pass::kColour) {
      // A key light from above and a weaker fill from the other side, fixed
      // in the world (set under the view matrix), so that walls facing
      // either way keep their colour and neighbouring faces differ.
      const GLfloat key[4] = {0.35f, 0.55f, 1.0f, 0.0f};
      const GLfloat fill[4] = {-0.6f, -0.4f, 0.5f, 0.0f};
      const GLfloat key_diffuse[4] = {0.62f, 0.62f, 0.62f, 1.0f};
      const GLfloat fill_diffuse[4] = {0.28f, 0.28f, 0.28f, 1.0f};
      const GLfloat ambient[4] = {0.3f, 0.3f, 0.3f, 1.0f};
      const GLfloat black[4] = {0.0f, 0.0f, 0.0f, 1.0f};
      glLightfv(GL_LIGHT0, GL_POSITION, key);
      glLightfv(GL_LIGHT0, GL_DIFFUSE, key_diffuse);
      glLightfv(GL_LIGHT0, GL_SPECULAR, black);
      glLightfv(GL_LIGHT1, GL_POSITION, fill);
      glLightfv(GL_LIGHT1, GL_DIFFUSE, fill_diffuse);
      glLightfv(GL_LIGHT1, GL_SPECULAR, black);
      glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
      glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
      glEnable(GL_LIGHT0);
      glEnable(GL_LIGHT1);
      glEnable(GL_COLOR_MATERIAL);
      glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
      glEnable(GL_LIGHTING);
    }
  }

  void draw_scene(const sim::World& world, const CameraSpec& camera, Pass pass) {
    const std::string robot = world.has_robot() ? world.robot_body_name() : std::string();
    std::map<std::string, std::uint32_t> ids;
    if (pass == Pass::kIds) {
      std::uint32_t next = 1;
      for (const auto& name : world.body_names()) ids[name] = next++;
    }
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    for (const auto& v : world.visuals()) {
      if (!camera.show_robot && !robot.empty() && v.body == robot) continue;
      const Soup& soup = meshes.get(*v.geometry);
      if (soup.vertices == 0) continue;
      if (pass == Pass::kIds) {
        const std::uint32_t id = ids.at(v.body);
        glColor4ub(static_cast<GLubyte>(id & 0xff), static_cast<GLubyte>((id >> 8) & 0xff),
                   static_cast<GLubyte>((id >> 16) & 0xff), 255);
      } else {
        glColor4d(v.rgba[0], v.rgba[1], v.rgba[2], v.rgba[3]);
      }
      glPushMatrix();
      glMultMatrixd(v.pose.matrix().data());
      glVertexPointer(3, GL_FLOAT, 0, soup.positions.data());
      glNormalPointer(GL_FLOAT, 0, soup.normals.data());
      glDrawArrays(GL_TRIANGLES, 0, soup.vertices);
      glPopMatrix();
    }
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);
  }

  // Row `y` of the image (top first) in OSMesa's buffer (bottom first).
  std::size_t gl_row(int y) const { return static_cast<std::size_t>(height - 1 - y); }

  Image read_colour() {
    glFinish();
    Image img;
    img.width = width;
    img.height = height;
    img.rgba.resize(buffer.size());
    const std::size_t row_bytes = 4 * static_cast<std::size_t>(width);
    for (int y = 0; y < height; ++y) {
      std::copy_n(buffer.begin() + static_cast<std::ptrdiff_t>(gl_row(y) * row_bytes), row_bytes,
                  img.rgba.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(y) * row_bytes));
    }
    return img;
  }
};

void load_renderer_library() { load_osmesa(); }

Renderer::Renderer(int width, int height) : impl_(std::make_unique<Impl>()) {
  if (width < 1 || height < 1 || width > kMaxSize || height > kMaxSize) {
    throw std::invalid_argument("Renderer: width and height must be in [1, " + std::to_string(kMaxSize) + "], got " +
                                std::to_string(width) + "x" + std::to_string(height));
  }
  load_osmesa();  // before the buffers are allocated: a missing library is the error to report
  impl_->width = width;
  impl_->height = height;
  impl_->buffer.assign(4 * static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
  const int attributes[] = {OSMESA_FORMAT,  OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 0, OSMESA_ACCUM_BITS,
                            0,              OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0};
  impl_->context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (impl_->context == nullptr) {
    throw std::runtime_error("OSMesa: cannot create an RGBA context with a 24-bit depth buffer (is libosmesa6 installed?)");
  }
  impl_->make_current();
}

Renderer::~Renderer() = default;

int Renderer::width() const { return impl_->width; }

std::string Renderer::gl_renderer() {
  impl_->make_current();
  const GLubyte* name = glGetString(GL_RENDERER);
  return name == nullptr ? std::string("unknown") : std::string(reinterpret_cast<const char*>(name));
}
int Renderer::height() const { return impl_->height; }

Image Renderer::render(const sim::World& world, const CameraSpec& camera, const Overlays& overlays) {
  impl_->begin(camera, Pass::kColour);
  impl_->draw_scene(world, camera, Pass::kColour);
  draw_overlays(overlays);
  return impl_->read_colour();
}

IdImage Renderer::render_ids(const sim::World& world, const CameraSpec& camera) {
  impl_->begin(camera, Pass::kIds);
  impl_->draw_scene(world, camera, Pass::kIds);
  const Image raw = impl_->read_colour();
  IdImage out;
  out.width = raw.width;
  out.height = raw.height;
  out.bodies = world.body_names();
  out.ids.resize(static_cast<std::size_t>(raw.width) * static_cast<std::size_t>(raw.height));
  for (std::size_t i = 0; i < out.ids.size(); ++i) {
    const std::uint8_t* p = raw.rgba.data() + 4 * i;
    out.ids[i] = static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 | static_cast<std::uint32_t>(p[2]) << 16;
  }
  return out;
}

DepthImage Renderer::render_depth(const sim::World& world, const CameraSpec& camera) {
  impl_->begin(camera, Pass::kDepth);
  impl_->draw_scene(world, camera, Pass::kDepth);
  const int w = impl_->width, h = impl_->height;
  impl_->depth.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, impl_->depth.data());
  DepthImage out;
  out.width = w;
  out.height = h;
  out.depth_m.assign(impl_->depth.size(), std::numeric_limits<float>::quiet_NaN());
  const double n = camera.near_m, f = camera.far_m;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const double d = impl_->depth[impl_->gl_row(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)];
      if (!(d < 1.0)) continue;  // the cleared far plane: nothing drawn here
      // Window depth back to the distance along the optical axis.
      const double z = camera.projection == Projection::kPerspective ? 2.0 * f * n / (f + n - (2.0 * d - 1.0) * (f - n))
                                                                      : n + d * (f - n);
      out.depth_m[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)] = static_cast<float>(z);
    }
  }
  return out;
}

int Renderer::visible_pixels(const sim::World& world, const CameraSpec& camera, const std::string& body) {
  const IdImage ids = render_ids(world, camera);
  const int id = ids.id_of(body);
  if (id < 0) throw std::invalid_argument("no body named '" + body + "' in the world");
  return ids.count(id);
}

}  // namespace render

// LeakSanitizer (NODSIM_SANITIZE builds) reads this at start-up. OSMesa keeps
// a small record per context and buffer until the process exits; that memory
// is Mesa's, and without this every program that renders would fail there.
#if defined(__SANITIZE_ADDRESS__)
extern "C" const char* __lsan_default_suppressions();
extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }
#endif
