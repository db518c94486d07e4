// Head-less OpenGL contexts: EGL surfaceless (Mesa) and OSMesa, both loaded with dlopen so a
// binary starts when either library is missing. Internal to the renderer.
#pragma once

#include <memory>
#include <string>

#include "sim/render/gl_api.h"

namespace posebench::sim::render {

/// One OpenGL >= 3.3 core context with no default framebuffer worth drawing to: the renderer
/// draws into its own framebuffer objects.
class GlContext {
 public:
  virtual ~GlContext() = default;
  /// Makes the context current on the calling thread (cheap when it already is). False when
  /// it cannot be, e.g. while it is current on another thread.
  virtual bool MakeCurrent() = 0;
  /// Detaches the context from the calling thread if it is current there, so that another
  /// thread can take it.
  virtual void Release() = 0;
  virtual const char* BackendName() const = 0;
  const GlApi& gl() const { return gl_; }

 protected:
  GlApi gl_;
};

/// EGL_PLATFORM_SURFACELESS_MESA display, desktop GL 3.3 core, no surface. nullptr + error.
std::unique_ptr<GlContext> CreateEglContext(std::string* error);
/// OSMesa core 3.3 context made current on a tiny dummy buffer. nullptr + error.
std::unique_ptr<GlContext> CreateOsMesaContext(std::string* error);

/// Once per process, before Mesa is loaded: malloc tuning and LP_NUM_THREADS (see renderer.h).
void PrepareProcessForMesa();

}  // namespace posebench::sim::render
