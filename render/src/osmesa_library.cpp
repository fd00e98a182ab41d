#include "osmesa_library.h"

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <stdexcept>
#include <string>

namespace render {
namespace {

// The soname Debian's libosmesa6 installs (CMake passes the one it found).
#ifndef NODSIM_OSMESA_SONAME
#define NODSIM_OSMESA_SONAME "libOSMesa.so.8"
#endif

struct Library {
  void* handle = nullptr;
  std::string error;  // why it could not be opened; empty once open
};

Library& library() {
  static Library lib;
  static std::once_flag once;
  std::call_once(once, [] {
    // RTLD_LOCAL: its GL symbols must not be found in place of the
    // forwarders below by later lookups (they would call themselves).
    lib.handle = dlopen(NODSIM_OSMESA_SONAME, RTLD_NOW | RTLD_LOCAL);
    if (lib.handle == nullptr) {
      const char* why = dlerror();
      lib.error = std::string("cannot open ") + NODSIM_OSMESA_SONAME + " for off-screen rendering (" + (why ? why : "unknown") +
                  "); install libosmesa6 (scripts/setup)";
    }
  });
  return lib;
}

// A function of the opened library. load_osmesa() runs before any picture
// (the Renderer's constructor), so the library is open and complete here;
// anything else is a programming error, reported and fatal rather than a
// jump through a null pointer.
void* symbol(const char* name) {
  Library& lib = library();
  void* f = lib.handle != nullptr ? dlsym(lib.handle, name) : nullptr;
  if (f == nullptr) {
    std::fprintf(stderr, "nodsim: %s called without libOSMesa (%s)\n", name, lib.error.empty() ? "missing function" : lib.error.c_str());
    std::abort();
  }
  return f;
}

}  // namespace

void load_osmesa() {
  Library& lib = library();
  if (lib.handle == nullptr) throw std::runtime_error(lib.error);
  for (const char* name : {"OSMesaCreateContextAttribs", "OSMesaMakeCurrent", "OSMesaDestroyContext", "glReadPixels"}) {
    if (dlsym(lib.handle, name) == nullptr) throw std::runtime_error(std::string(NODSIM_OSMESA_SONAME) + " has no " + name);
  }
}

}  // namespace render

// Each function render/ calls, with the header's prototype, resolved on its
// first call. Add a line here when render/ calls a new one (the link fails
// until then: nothing else defines it).
#define NODSIM_FORWARD(ret, name, params, args)                                               \
  extern "C" ret name params {                                                                \
    static const auto f = reinterpret_cast<ret(*) params>(render::symbol(#name)); \
    return f args;                                                                            \
  }

NODSIM_FORWARD(OSMesaContext, OSMesaCreateContextAttribs, (const int* attribList, OSMesaContext sharelist), (attribList, sharelist))
NODSIM_FORWARD(void, OSMesaDestroyContext, (OSMesaContext ctx), (ctx))
NODSIM_FORWARD(GLboolean, OSMesaMakeCurrent, (OSMesaContext ctx, void* buffer, GLenum type, GLsizei width, GLsizei height),
               (ctx, buffer, type, width, height))
NODSIM_FORWARD(void, glBegin, (GLenum mode), (mode))
NODSIM_FORWARD(void, glBlendFunc, (GLenum sfactor, GLenum dfactor), (sfactor, dfactor))
NODSIM_FORWARD(void, glClear, (GLbitfield mask), (mask))
NODSIM_FORWARD(void, glClearColor, (GLclampf red, GLclampf green, GLclampf blue, GLclampf alpha), (red, green, blue, alpha))
NODSIM_FORWARD(void, glColor4d, (GLdouble red, GLdouble green, GLdouble blue, GLdouble alpha), (red, green, blue, alpha))
NODSIM_FORWARD(void, glColor4f, (GLfloat red, GLfloat green, GLfloat blue, GLfloat alpha), (red, green, blue, alpha))
NODSIM_FORWARD(void, glColor4ub, (GLubyte red, GLubyte green, GLubyte blue, GLubyte alpha), (red, green, blue, alpha))
NODSIM_FORWARD(void, glColorMask, (GLboolean red, GLboolean green, GLboolean blue, GLboolean alpha), (red, green, blue, alpha))
NODSIM_FORWARD(void, glColorMaterial, (GLenum face, GLenum mode), (face, mode))
NODSIM_FORWARD(void, glColorPointer, (GLint size, GLenum type, GLsizei stride, const GLvoid* ptr), (size, type, stride, ptr))
NODSIM_FORWARD(void, glDepthFunc, (GLenum func), (func))
NODSIM_FORWARD(void, glDepthMask, (GLboolean flag), (flag))
NODSIM_FORWARD(void, glDepthRange, (GLclampd near_val, GLclampd far_val), (near_val, far_val))
NODSIM_FORWARD(void, glDisable, (GLenum cap), (cap))
NODSIM_FORWARD(void, glDisableClientState, (GLenum cap), (cap))
NODSIM_FORWARD(void, glDrawArrays, (GLenum mode, GLint first, GLsizei count), (mode, first, count))
NODSIM_FORWARD(void, glEnable, (GLenum cap), (cap))
NODSIM_FORWARD(void, glEnableClientState, (GLenum cap), (cap))
NODSIM_FORWARD(void, glEnd, (void), ())
NODSIM_FORWARD(void, glFinish, (void), ())
NODSIM_FORWARD(const GLubyte*, glGetString, (GLenum name), (name))
NODSIM_FORWARD(void, glLightModelfv, (GLenum pname, const GLfloat* params), (pname, params))
NODSIM_FORWARD(void, glLightModeli, (GLenum pname, GLint param), (pname, param))
NODSIM_FORWARD(void, glLightfv, (GLenum light, GLenum pname, const GLfloat* params), (light, pname, params))
NODSIM_FORWARD(void, glLineWidth, (GLfloat width), (width))
NODSIM_FORWARD(void, glLoadMatrixd, (const GLdouble* m), (m))
NODSIM_FORWARD(void, glMatrixMode, (GLenum mode), (mode))
NODSIM_FORWARD(void, glMultMatrixd, (const GLdouble* m), (m))
NODSIM_FORWARD(void, glNormalPointer, (GLenum type, GLsizei stride, const GLvoid* ptr), (type, stride, ptr))
NODSIM_FORWARD(void, glPixelStorei, (GLenum pname, GLint param), (pname, param))
NODSIM_FORWARD(void, glPointSize, (GLfloat size), (size))
NODSIM_FORWARD(void, glPopMatrix, (void), ())
NODSIM_FORWARD(void, glPushMatrix, (void), ())
NODSIM_FORWARD(void, glReadPixels, (GLint x, GLint y, GLsizei width, GLsizei height, GLenum format, GLenum type, GLvoid* pixels),
               (x, y, width, height, format, type, pixels))
NODSIM_FORWARD(void, glVertex3d, (GLdouble x, GLdouble y, GLdouble z), (x, y, z))
NODSIM_FORWARD(void, glVertexPointer, (GLint size, GLenum type, GLsizei stride, const GLvoid* ptr), (size, type, stride, ptr))
NODSIM_FORWARD(void, glViewport, (GLint x, GLint y, GLsizei width, GLsizei height), (x, y, width, height))
