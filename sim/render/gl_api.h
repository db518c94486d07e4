// The OpenGL entry points the renderer uses, loaded at run time through the backend's
// GetProcAddress (eglGetProcAddress or OSMesaGetProcAddress).
//
// Why a table: posebench must start on machines without libGL/libOpenGL, and libOSMesa exports
// gl* symbols of its own, so linking any GL library would bind the wrong implementation. Only
// GL/glcorearb.h types are used; no prototypes are declared.
#pragma once

#include <string>

#include <GL/glcorearb.h>

namespace posebench::sim::render {

// X-macro: (function-pointer type, name without the "gl" prefix). All are required except the
// ones in POSEBENCH_GL_OPTIONAL_FUNCTIONS.
#define POSEBENCH_GL_FUNCTIONS(X)                                   \
  X(PFNGLGETSTRINGPROC, GetString)                                  \
  X(PFNGLGETSTRINGIPROC, GetStringi)                                \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                              \
  X(PFNGLGETERRORPROC, GetError)                                    \
  X(PFNGLENABLEPROC, Enable)                                        \
  X(PFNGLDISABLEPROC, Disable)                                      \
  X(PFNGLVIEWPORTPROC, Viewport)                                    \
  X(PFNGLSCISSORPROC, Scissor)                                      \
  X(PFNGLCLEARPROC, Clear)                                          \
  X(PFNGLCLEARBUFFERFVPROC, ClearBufferfv)                          \
  X(PFNGLCLEARBUFFERUIVPROC, ClearBufferuiv)                        \
  X(PFNGLDEPTHFUNCPROC, DepthFunc)                                  \
  X(PFNGLDEPTHMASKPROC, DepthMask)                                  \
  X(PFNGLCULLFACEPROC, CullFace)                                    \
  X(PFNGLFRONTFACEPROC, FrontFace)                                  \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                              \
  X(PFNGLREADBUFFERPROC, ReadBuffer)                                \
  X(PFNGLREADPIXELSPROC, ReadPixels)                                \
  X(PFNGLDRAWBUFFERPROC, DrawBuffer)                                \
  X(PFNGLDRAWBUFFERSPROC, DrawBuffers)                              \
  X(PFNGLFINISHPROC, Finish)                                        \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                      \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)                \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                      \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)      \
  X(PFNGLFRAMEBUFFERTEXTURE2DPROC, FramebufferTexture2D)            \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)        \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                    \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)              \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                    \
  X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)              \
  X(PFNGLGENTEXTURESPROC, GenTextures)                              \
  X(PFNGLDELETETEXTURESPROC, DeleteTextures)                        \
  X(PFNGLBINDTEXTUREPROC, BindTexture)                              \
  X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                          \
  X(PFNGLTEXIMAGE2DPROC, TexImage2D)                                \
  X(PFNGLTEXPARAMETERIPROC, TexParameteri)                          \
  X(PFNGLTEXPARAMETERFVPROC, TexParameterfv)                        \
  X(PFNGLGENERATEMIPMAPPROC, GenerateMipmap)                        \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                                \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                          \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                                \
  X(PFNGLBUFFERDATAPROC, BufferData)                                \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                      \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)                \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                      \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)              \
  X(PFNGLVERTEXATTRIBIPOINTERPROC, VertexAttribIPointer)            \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)      \
  X(PFNGLDRAWELEMENTSPROC, DrawElements)                            \
  X(PFNGLCREATESHADERPROC, CreateShader)                            \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                            \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                          \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                              \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                    \
  X(PFNGLDELETESHADERPROC, DeleteShader)                            \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                          \
  X(PFNGLATTACHSHADERPROC, AttachShader)                            \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                              \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                            \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                  \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                          \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                                \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)                \
  X(PFNGLUNIFORM1IPROC, Uniform1i)                                  \
  X(PFNGLUNIFORM1UIPROC, Uniform1ui)                                \
  X(PFNGLUNIFORM1FPROC, Uniform1f)                                  \
  X(PFNGLUNIFORM3FVPROC, Uniform3fv)                                \
  X(PFNGLUNIFORM4FVPROC, Uniform4fv)                                \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)                    \
  X(PFNGLBINDATTRIBLOCATIONPROC, BindAttribLocation)                \
  X(PFNGLBINDFRAGDATALOCATIONPROC, BindFragDataLocation)

#define POSEBENCH_GL_OPTIONAL_FUNCTIONS(X) X(PFNGLCLIPCONTROLPROC, ClipControl)

struct GlApi {
#define POSEBENCH_GL_DECLARE(type, name) type name = nullptr;
  POSEBENCH_GL_FUNCTIONS(POSEBENCH_GL_DECLARE)
  POSEBENCH_GL_OPTIONAL_FUNCTIONS(POSEBENCH_GL_DECLARE)
#undef POSEBENCH_GL_DECLARE

  using ProcLoader = void* (*)(const char* name);
  /// Fills every entry through the loader; false (and the first missing name) when a required
  /// function is missing. Optional ones stay null.
  bool Load(ProcLoader loader, std::string* error);
};

}  // namespace posebench::sim::render
