#pragma once
// Internal to harness/render/*.cc: the OpenGL entry points the renderer uses, fetched once
// through OSMesaGetProcAddress. Calling them through this table rather than through the
// symbols libOSMesa also exports keeps the renderer working when some other library in the
// process (GLX, GLVND) brings its own gl* symbols. Never include this from a public header.

#include <GL/gl.h>     // prototypes of GL 1.1, used only for their types
#include <GL/glext.h>  // PFN...PROC types of the rest

namespace tts::render::internal {

#define TTS_RENDER_GL_FUNCTIONS(X)                                                   \
  X(glGetString, decltype(&::glGetString))                                           \
  X(glGetError, decltype(&::glGetError))                                             \
  X(glGetIntegerv, decltype(&::glGetIntegerv))                                       \
  X(glEnable, decltype(&::glEnable))                                                 \
  X(glDisable, decltype(&::glDisable))                                               \
  X(glViewport, decltype(&::glViewport))                                             \
  X(glCullFace, decltype(&::glCullFace))                                             \
  X(glFrontFace, decltype(&::glFrontFace))                                           \
  X(glDepthFunc, decltype(&::glDepthFunc))                                           \
  X(glPixelStorei, decltype(&::glPixelStorei))                                       \
  X(glReadBuffer, decltype(&::glReadBuffer))                                         \
  X(glReadPixels, decltype(&::glReadPixels))                                         \
  X(glDrawBuffers, PFNGLDRAWBUFFERSPROC)                                             \
  X(glClearBufferfv, PFNGLCLEARBUFFERFVPROC)                                         \
  X(glClearBufferuiv, PFNGLCLEARBUFFERUIVPROC)                                       \
  X(glClearColor, decltype(&::glClearColor))                                         \
  X(glClear, decltype(&::glClear))                                                   \
  X(glFinish, decltype(&::glFinish))                                                 \
  X(glGenFramebuffers, PFNGLGENFRAMEBUFFERSPROC)                                     \
  X(glDeleteFramebuffers, PFNGLDELETEFRAMEBUFFERSPROC)                               \
  X(glBindFramebuffer, PFNGLBINDFRAMEBUFFERPROC)                                     \
  X(glFramebufferRenderbuffer, PFNGLFRAMEBUFFERRENDERBUFFERPROC)                     \
  X(glCheckFramebufferStatus, PFNGLCHECKFRAMEBUFFERSTATUSPROC)                       \
  X(glGenRenderbuffers, PFNGLGENRENDERBUFFERSPROC)                                   \
  X(glDeleteRenderbuffers, PFNGLDELETERENDERBUFFERSPROC)                             \
  X(glBindRenderbuffer, PFNGLBINDRENDERBUFFERPROC)                                   \
  X(glRenderbufferStorage, PFNGLRENDERBUFFERSTORAGEPROC)                             \
  X(glCreateShader, PFNGLCREATESHADERPROC)                                           \
  X(glShaderSource, PFNGLSHADERSOURCEPROC)                                           \
  X(glCompileShader, PFNGLCOMPILESHADERPROC)                                         \
  X(glGetShaderiv, PFNGLGETSHADERIVPROC)                                             \
  X(glGetShaderInfoLog, PFNGLGETSHADERINFOLOGPROC)                                   \
  X(glDeleteShader, PFNGLDELETESHADERPROC)                                           \
  X(glCreateProgram, PFNGLCREATEPROGRAMPROC)                                         \
  X(glAttachShader, PFNGLATTACHSHADERPROC)                                           \
  X(glLinkProgram, PFNGLLINKPROGRAMPROC)                                             \
  X(glGetProgramiv, PFNGLGETPROGRAMIVPROC)                                           \
  X(glGetProgramInfoLog, PFNGLGETPROGRAMINFOLOGPROC)                                 \
  X(glDeleteProgram, PFNGLDELETEPROGRAMPROC)                                         \
  X(glUseProgram, PFNGLUSEPROGRAMPROC)                                               \
  X(glGetUniformLocation, PFNGLGETUNIFORMLOCATIONPROC)                               \
  X(glUniformMatrix4fv, PFNGLUNIFORMMATRIX4FVPROC)                                   \
  X(glUniform3fv, PFNGLUNIFORM3FVPROC)                                               \
  X(glUniform1fv, PFNGLUNIFORM1FVPROC)                                               \
  X(glUniform1f, PFNGLUNIFORM1FPROC)                                                 \
  X(glGenVertexArrays, PFNGLGENVERTEXARRAYSPROC)                                     \
  X(glDeleteVertexArrays, PFNGLDELETEVERTEXARRAYSPROC)                               \
  X(glBindVertexArray, PFNGLBINDVERTEXARRAYPROC)                                     \
  X(glGenBuffers, PFNGLGENBUFFERSPROC)                                               \
  X(glDeleteBuffers, PFNGLDELETEBUFFERSPROC)                                         \
  X(glBindBuffer, PFNGLBINDBUFFERPROC)                                               \
  X(glBufferData, PFNGLBUFFERDATAPROC)                                               \
  X(glVertexAttribPointer, PFNGLVERTEXATTRIBPOINTERPROC)                             \
  X(glVertexAttribIPointer, PFNGLVERTEXATTRIBIPOINTERPROC)                           \
  X(glVertexAttribDivisor, PFNGLVERTEXATTRIBDIVISORPROC)                             \
  X(glDrawElementsInstancedBaseInstance, PFNGLDRAWELEMENTSINSTANCEDBASEINSTANCEPROC) \
  X(glEnableVertexAttribArray, PFNGLENABLEVERTEXATTRIBARRAYPROC)

struct GlApi {
#define TTS_RENDER_GL_MEMBER(name, type) type name = nullptr;
  TTS_RENDER_GL_FUNCTIONS(TTS_RENDER_GL_MEMBER)
#undef TTS_RENDER_GL_MEMBER
};

// The table, loaded on first use; throws std::runtime_error naming a missing function.
// The pointers are Mesa's dispatch stubs: valid for every context, but each call acts on
// the context current on the calling thread.
const GlApi& Gl();

}  // namespace tts::render::internal
