#include "sim/render/gl_context.h"

#include <dlfcn.h>
#include <malloc.h>

#include <cstdlib>
#include <mutex>
#include <utility>

#include <EGL/egl.h>
#include <EGL/eglext.h>

namespace posebench::sim::render {
namespace {

// RTLD_NODELETE: unloading Mesa (and the LLVM it carries) while other contexts or atexit
// handlers still refer to it crashes; keeping the code mapped is the documented safe choice.
class DlLibrary {
 public:
  DlLibrary() = default;
  explicit DlLibrary(void* handle) : handle_(handle) {}
  DlLibrary(const DlLibrary&) = delete;
  DlLibrary& operator=(const DlLibrary&) = delete;
  DlLibrary(DlLibrary&& o) noexcept : handle_(std::exchange(o.handle_, nullptr)) {}
  DlLibrary& operator=(DlLibrary&& o) noexcept {
    std::swap(handle_, o.handle_);
    return *this;
  }
  ~DlLibrary() {
    if (handle_) dlclose(handle_);
  }
  static DlLibrary Open(const char* name, std::string* error) {
    void* h = dlopen(name, RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
    if (!h && error) {
      const char* e = dlerror();
      *error = std::string("dlopen(") + name + ") failed: " + (e ? e : "unknown error");
    }
    return DlLibrary(h);
  }
  explicit operator bool() const { return handle_ != nullptr; }
  void* Symbol(const char* name) const { return dlsym(handle_, name); }

 private:
  void* handle_ = nullptr;
};

template <typename F>
bool LoadSymbol(const DlLibrary& lib, const char* name, F* f, std::string* error) {
  *f = reinterpret_cast<F>(lib.Symbol(name));
  if (*f == nullptr) {
    if (error) *error = std::string("symbol ") + name + " not found";
    return false;
  }
  return true;
}

// The GL context current on this thread, whichever backend made it; lets MakeCurrent skip the
// backend call when nothing changed (several renderers may share a thread).
thread_local const GlContext* t_current = nullptr;

// ---------------------------------------------------------------------------------------------
// EGL

struct EglFunctions {
  PFNEGLGETPROCADDRESSPROC GetProcAddress = nullptr;
  PFNEGLGETPLATFORMDISPLAYPROC GetPlatformDisplay = nullptr;
  PFNEGLGETPLATFORMDISPLAYEXTPROC GetPlatformDisplayEXT = nullptr;
  PFNEGLINITIALIZEPROC Initialize = nullptr;
  PFNEGLTERMINATEPROC Terminate = nullptr;
  PFNEGLQUERYSTRINGPROC QueryString = nullptr;
  PFNEGLBINDAPIPROC BindAPI = nullptr;
  PFNEGLCHOOSECONFIGPROC ChooseConfig = nullptr;
  PFNEGLCREATECONTEXTPROC CreateContext = nullptr;
  PFNEGLDESTROYCONTEXTPROC DestroyContext = nullptr;
  PFNEGLMAKECURRENTPROC MakeCurrent = nullptr;
  PFNEGLGETERRORPROC GetError = nullptr;
};

// The surfaceless display is one per process: eglGetPlatformDisplay returns the same handle to
// every caller, so eglTerminate must wait for the last context (reference count).
struct EglDisplayShare {
  std::mutex mutex;
  int users = 0;
};
EglDisplayShare& DisplayShare() {
  static EglDisplayShare share;
  return share;
}

thread_local const EglFunctions* g_egl_for_loader = nullptr;
void* EglLoader(const char* name) {
  return reinterpret_cast<void*>(g_egl_for_loader->GetProcAddress(name));
}

std::string EglErrorText(const EglFunctions& egl, const char* what) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), " (EGL error 0x%04X)", egl.GetError ? egl.GetError() : 0);
  return std::string(what) + buf;
}

class EglContext final : public GlContext {
 public:
  ~EglContext() override {
    if (context_ != EGL_NO_CONTEXT) {
      if (t_current == this) {
        egl_.MakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        t_current = nullptr;
      }
      egl_.DestroyContext(display_, context_);
    }
    if (display_registered_) {
      std::lock_guard<std::mutex> lock(DisplayShare().mutex);
      if (--DisplayShare().users == 0) egl_.Terminate(display_);
    }
  }

  bool Init(std::string* error) {
    lib_ = DlLibrary::Open("libEGL.so.1", error);
    if (!lib_) return false;
    if (!LoadSymbol(lib_, "eglGetProcAddress", &egl_.GetProcAddress, error)) return false;
    // glvnd's libEGL exports the 1.5 entry points; the EXT one is the fallback for 1.4.
    egl_.GetPlatformDisplay =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYPROC>(lib_.Symbol("eglGetPlatformDisplay"));
    egl_.GetPlatformDisplayEXT = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        egl_.GetProcAddress("eglGetPlatformDisplayEXT"));
    if (!LoadSymbol(lib_, "eglInitialize", &egl_.Initialize, error) ||
        !LoadSymbol(lib_, "eglTerminate", &egl_.Terminate, error) ||
        !LoadSymbol(lib_, "eglQueryString", &egl_.QueryString, error) ||
        !LoadSymbol(lib_, "eglBindAPI", &egl_.BindAPI, error) ||
        !LoadSymbol(lib_, "eglChooseConfig", &egl_.ChooseConfig, error) ||
        !LoadSymbol(lib_, "eglCreateContext", &egl_.CreateContext, error) ||
        !LoadSymbol(lib_, "eglDestroyContext", &egl_.DestroyContext, error) ||
        !LoadSymbol(lib_, "eglMakeCurrent", &egl_.MakeCurrent, error) ||
        !LoadSymbol(lib_, "eglGetError", &egl_.GetError, error)) {
      return false;
    }
    if (egl_.GetPlatformDisplay) {
      display_ = egl_.GetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY,
                                         nullptr);
    } else if (egl_.GetPlatformDisplayEXT) {
      display_ = egl_.GetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY,
                                            nullptr);
    } else {
      if (error) *error = "neither eglGetPlatformDisplay nor eglGetPlatformDisplayEXT exists";
      return false;
    }
    if (display_ == EGL_NO_DISPLAY) {
      if (error) *error = EglErrorText(egl_, "no EGL_PLATFORM_SURFACELESS_MESA display");
      return false;
    }
    {
      std::lock_guard<std::mutex> lock(DisplayShare().mutex);
      EGLint major = 0, minor = 0;
      if (!egl_.Initialize(display_, &major, &minor)) {
        if (error) *error = EglErrorText(egl_, "eglInitialize failed");
        return false;
      }
      ++DisplayShare().users;
      display_registered_ = true;
    }
    const char* ext = egl_.QueryString(display_, EGL_EXTENSIONS);
    const std::string extensions = ext ? ext : "";
    if (extensions.find("EGL_KHR_surfaceless_context") == std::string::npos) {
      if (error) *error = "EGL_KHR_surfaceless_context is not supported";
      return false;
    }
    if (!egl_.BindAPI(EGL_OPENGL_API)) {
      if (error) *error = EglErrorText(egl_, "eglBindAPI(EGL_OPENGL_API) failed");
      return false;
    }
    EGLConfig config = EGL_NO_CONFIG_KHR;
    if (extensions.find("EGL_KHR_no_config_context") == std::string::npos &&
        extensions.find("EGL_MESA_configless_context") == std::string::npos) {
      const EGLint config_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
      EGLint n = 0;
      if (!egl_.ChooseConfig(display_, config_attribs, &config, 1, &n) || n < 1) {
        if (error) *error = EglErrorText(egl_, "eglChooseConfig found no OpenGL config");
        return false;
      }
    }
    const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3,
                                      EGL_CONTEXT_MINOR_VERSION, 3,
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                      EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                      EGL_NONE};
    context_ = egl_.CreateContext(display_, config, EGL_NO_CONTEXT, context_attribs);
    if (context_ == EGL_NO_CONTEXT) {
      if (error) *error = EglErrorText(egl_, "eglCreateContext (OpenGL 3.3 core) failed");
      return false;
    }
    if (!MakeCurrent()) {
      if (error) *error = EglErrorText(egl_, "eglMakeCurrent without a surface failed");
      return false;
    }
    g_egl_for_loader = &egl_;
    const bool ok = gl_.Load(&EglLoader, error);
    g_egl_for_loader = nullptr;
    return ok;
  }

  bool MakeCurrent() override {
    if (t_current == this) return true;
    if (!egl_.MakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) return false;
    t_current = this;
    return true;
  }
  void Release() override {
    if (t_current != this) return;
    egl_.MakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    t_current = nullptr;
  }
  const char* BackendName() const override { return "egl"; }

 private:
  DlLibrary lib_;
  EglFunctions egl_;
  EGLDisplay display_ = EGL_NO_DISPLAY;
  bool display_registered_ = false;
  EGLContext context_ = EGL_NO_CONTEXT;
};

// ---------------------------------------------------------------------------------------------
// OSMesa. Its header pulls in GL/gl.h, which clashes with glcorearb.h, so the few constants and
// types are restated here (values from Mesa's GL/osmesa.h).

using OSMesaContextHandle = struct osmesa_context*;
using OSMesaCreateContextAttribsFn = OSMesaContextHandle (*)(const int*, OSMesaContextHandle);
using OSMesaDestroyContextFn = void (*)(OSMesaContextHandle);
using OSMesaMakeCurrentFn = GLboolean (*)(OSMesaContextHandle, void*, GLenum, GLsizei, GLsizei);
using OSMesaGetProcAddressFn = void* (*)(const char*);
constexpr int kOsMesaFormat = 0x22;
constexpr int kOsMesaDepthBits = 0x30;
constexpr int kOsMesaStencilBits = 0x31;
constexpr int kOsMesaAccumBits = 0x32;
constexpr int kOsMesaProfile = 0x33;
constexpr int kOsMesaCoreProfile = 0x34;
constexpr int kOsMesaContextMajorVersion = 0x36;
constexpr int kOsMesaContextMinorVersion = 0x37;

thread_local OSMesaGetProcAddressFn g_osmesa_loader = nullptr;
void* OsMesaLoader(const char* name) { return g_osmesa_loader(name); }

class OsMesaContext final : public GlContext {
 public:
  ~OsMesaContext() override {
    if (context_) {
      if (t_current == this) t_current = nullptr;
      destroy_(context_);
    }
  }

  bool Init(std::string* error) {
    std::string error8;
    lib_ = DlLibrary::Open("libOSMesa.so.8", &error8);
    if (!lib_) lib_ = DlLibrary::Open("libOSMesa.so.6", error);
    if (!lib_) {
      if (error) *error = error8 + "; " + *error;
      return false;
    }
    if (!LoadSymbol(lib_, "OSMesaCreateContextAttribs", &create_, error) ||
        !LoadSymbol(lib_, "OSMesaDestroyContext", &destroy_, error) ||
        !LoadSymbol(lib_, "OSMesaMakeCurrent", &make_current_, error) ||
        !LoadSymbol(lib_, "OSMesaGetProcAddress", &get_proc_, error)) {
      return false;
    }
    // No depth or stencil on the dummy buffer: all drawing goes to the renderer's FBOs.
    const int attribs[] = {kOsMesaFormat, GL_RGBA,
                           kOsMesaDepthBits, 0,
                           kOsMesaStencilBits, 0,
                           kOsMesaAccumBits, 0,
                           kOsMesaProfile, kOsMesaCoreProfile,
                           kOsMesaContextMajorVersion, 3,
                           kOsMesaContextMinorVersion, 3,
                           0};
    context_ = create_(attribs, nullptr);
    if (!context_) {
      if (error) *error = "OSMesaCreateContextAttribs (OpenGL 3.3 core) failed";
      return false;
    }
    if (!MakeCurrent()) {
      if (error) *error = "OSMesaMakeCurrent failed";
      return false;
    }
    g_osmesa_loader = get_proc_;
    return gl_.Load(&OsMesaLoader, error);
  }

  bool MakeCurrent() override {
    if (t_current == this) return true;
    if (!make_current_(context_, dummy_, GL_UNSIGNED_BYTE, kDummySize, kDummySize)) return false;
    t_current = this;
    return true;
  }
  void Release() override {
    if (t_current != this) return;
    make_current_(nullptr, nullptr, 0, 0, 0);
    t_current = nullptr;
  }
  const char* BackendName() const override { return "osmesa"; }

 private:
  static constexpr int kDummySize = 4;
  DlLibrary lib_;
  OSMesaCreateContextAttribsFn create_ = nullptr;
  OSMesaDestroyContextFn destroy_ = nullptr;
  OSMesaMakeCurrentFn make_current_ = nullptr;
  OSMesaGetProcAddressFn get_proc_ = nullptr;
  OSMesaContextHandle context_ = nullptr;
  unsigned char dummy_[kDummySize * kDummySize * 4] = {};
};

}  // namespace

void PrepareProcessForMesa() {
  static std::once_flag once;
  std::call_once(once, [] {
    // llvmpipe frees and re-allocates its multi-megabyte tile and readback buffers every frame;
    // with glibc's defaults each one is a fresh mmap plus page faults. Keeping them on the heap
    // measured 2.5-7x faster frames on the 2-core target.
    mallopt(M_MMAP_THRESHOLD, 64 << 20);
    mallopt(M_TRIM_THRESHOLD, 256 << 20);
    mallopt(M_TOP_PAD, 64 << 20);
    // Rasterising on the calling thread measured faster and steadier than llvmpipe's worker
    // threads here (the bench runs one renderer per core); a user's own setting wins.
    if (std::getenv("LP_NUM_THREADS") == nullptr) setenv("LP_NUM_THREADS", "0", 0);
  });
}

std::unique_ptr<GlContext> CreateEglContext(std::string* error) {
  PrepareProcessForMesa();
  auto context = std::make_unique<EglContext>();
  if (!context->Init(error)) return nullptr;
  return context;
}

std::unique_ptr<GlContext> CreateOsMesaContext(std::string* error) {
  PrepareProcessForMesa();
  auto context = std::make_unique<OsMesaContext>();
  if (!context->Init(error)) return nullptr;
  return context;
}

}  // namespace posebench::sim::render
