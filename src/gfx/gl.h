// The one GL header of the project: include this, never <GL/glew.h> or
// <GL/gl.h> directly.
//
// Why: GLEW loads everything above OpenGL 1.1 through pointers, but the 1.1
// functions (glClear, glDrawArrays, glViewport, ...) bind at link time, to
// whichever of libGL or libOSMesa comes first. Bound to libGL they do nothing
// under an OSMesa context; bound to libOSMesa they do nothing under a GLX
// context on a non-Mesa driver. So every 1.1 function is renamed here to a
// pointer that gl_loader fills from the current context's GetProcAddress.
// tests/cli checks that the executable imports no gl* symbol at all.
#pragma once
#include <GL/glew.h>

#include <string>

#define TRIBBLES_GL11_FUNCTIONS(X)                                                        \
    X(glBindTexture) X(glBlendFunc) X(glClear) X(glClearColor) X(glClearDepth)             \
    X(glClearStencil) X(glColorMask) X(glCopyTexImage2D) X(glCopyTexSubImage2D)           \
    X(glCullFace) X(glDeleteTextures) X(glDepthFunc) X(glDepthMask) X(glDepthRange)       \
    X(glDisable) X(glDrawArrays) X(glDrawBuffer) X(glDrawElements) X(glEnable)            \
    X(glFinish) X(glFlush) X(glFrontFace) X(glGenTextures) X(glGetBooleanv)               \
    X(glGetError) X(glGetFloatv) X(glGetIntegerv) X(glGetString) X(glGetTexImage)         \
    X(glGetTexLevelParameteriv) X(glGetTexParameteriv) X(glHint) X(glIsEnabled)           \
    X(glIsTexture) X(glLineWidth) X(glPixelStorei) X(glPointSize) X(glPolygonMode)        \
    X(glPolygonOffset) X(glReadBuffer) X(glReadPixels) X(glScissor) X(glStencilFunc)      \
    X(glStencilMask) X(glStencilOp) X(glTexImage2D) X(glTexParameterf)                    \
    X(glTexParameterfv) X(glTexParameteri) X(glTexParameteriv) X(glTexSubImage2D)         \
    X(glViewport)

// Declared before the renames below, so decltype sees the real prototypes.
#define TRIBBLES_GL11_DECLARE(name) extern decltype(&::name) tribbles_##name;
TRIBBLES_GL11_FUNCTIONS(TRIBBLES_GL11_DECLARE)
#undef TRIBBLES_GL11_DECLARE

#define glBindTexture tribbles_glBindTexture
#define glBlendFunc tribbles_glBlendFunc
#define glClear tribbles_glClear
#define glClearColor tribbles_glClearColor
#define glClearDepth tribbles_glClearDepth
#define glClearStencil tribbles_glClearStencil
#define glColorMask tribbles_glColorMask
#define glCopyTexImage2D tribbles_glCopyTexImage2D
#define glCopyTexSubImage2D tribbles_glCopyTexSubImage2D
#define glCullFace tribbles_glCullFace
#define glDeleteTextures tribbles_glDeleteTextures
#define glDepthFunc tribbles_glDepthFunc
#define glDepthMask tribbles_glDepthMask
#define glDepthRange tribbles_glDepthRange
#define glDisable tribbles_glDisable
#define glDrawArrays tribbles_glDrawArrays
#define glDrawBuffer tribbles_glDrawBuffer
#define glDrawElements tribbles_glDrawElements
#define glEnable tribbles_glEnable
#define glFinish tribbles_glFinish
#define glFlush tribbles_glFlush
#define glFrontFace tribbles_glFrontFace
#define glGenTextures tribbles_glGenTextures
#define glGetBooleanv tribbles_glGetBooleanv
#define glGetError tribbles_glGetError
#define glGetFloatv tribbles_glGetFloatv
#define glGetIntegerv tribbles_glGetIntegerv
#define glGetString tribbles_glGetString
#define glGetTexImage tribbles_glGetTexImage
#define glGetTexLevelParameteriv tribbles_glGetTexLevelParameteriv
#define glGetTexParameteriv tribbles_glGetTexParameteriv
#define glHint tribbles_glHint
#define glIsEnabled tribbles_glIsEnabled
#define glIsTexture tribbles_glIsTexture
#define glLineWidth tribbles_glLineWidth
#define glPixelStorei tribbles_glPixelStorei
#define glPointSize tribbles_glPointSize
#define glPolygonMode tribbles_glPolygonMode
#define glPolygonOffset tribbles_glPolygonOffset
#define glReadBuffer tribbles_glReadBuffer
#define glReadPixels tribbles_glReadPixels
#define glScissor tribbles_glScissor
#define glStencilFunc tribbles_glStencilFunc
#define glStencilMask tribbles_glStencilMask
#define glStencilOp tribbles_glStencilOp
#define glTexImage2D tribbles_glTexImage2D
#define glTexParameterf tribbles_glTexParameterf
#define glTexParameterfv tribbles_glTexParameterfv
#define glTexParameteri tribbles_glTexParameteri
#define glTexParameteriv tribbles_glTexParameteriv
#define glTexSubImage2D tribbles_glTexSubImage2D
#define glViewport tribbles_glViewport

namespace tribbles::gl {

using ProcAddress = void (*)();
using ProcLoader = ProcAddress (*)(const char* name);

// Makes `loader` the source of every GL entry point (GLEW's included), loads
// them for the current context and checks for OpenGL 3.3 core. Returns false
// with one line in *error when the context is unusable.
bool load_functions(ProcLoader loader, std::string* error);

// The framebuffer frames are drawn into: 0 (the default framebuffer) in a
// window and under OSMesa, an FBO under EGL without a surface. Passes bind
// this when they go back to the screen, never 0.
void set_screen_framebuffer(GLuint framebuffer);
GLuint screen_framebuffer();

// Lowest version the renderer's shaders and calls need.
constexpr int kRequiredMajor = 3, kRequiredMinor = 3;

} // namespace tribbles::gl
