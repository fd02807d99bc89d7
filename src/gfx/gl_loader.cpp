// Fills the GL 1.1 pointers declared in gl.h and points GLEW at the current
// context's loader. libGLEW looks its functions up with glXGetProcAddressARB;
// defining that symbol in the executable makes the dynamic linker pick ours
// over libGL's, so under OSMesa GLEW loads OSMesa's functions (docs/design.md).
#include <string>

#include "gfx/gl.h"

#define TRIBBLES_GL11_DEFINE(name) decltype(tribbles_##name) tribbles_##name = nullptr;
TRIBBLES_GL11_FUNCTIONS(TRIBBLES_GL11_DEFINE)
#undef TRIBBLES_GL11_DEFINE

namespace {
tribbles::gl::ProcLoader g_loader = nullptr;
GLuint g_screen_framebuffer = 0;
}

extern "C" tribbles::gl::ProcAddress glXGetProcAddressARB(const GLubyte* name) {
    return g_loader ? g_loader(reinterpret_cast<const char*>(name)) : nullptr;
}
extern "C" tribbles::gl::ProcAddress glXGetProcAddress(const GLubyte* name) {
    return glXGetProcAddressARB(name);
}

namespace tribbles::gl {

void set_screen_framebuffer(GLuint framebuffer) { g_screen_framebuffer = framebuffer; }
GLuint screen_framebuffer() { return g_screen_framebuffer; }

bool load_functions(ProcLoader loader, std::string* error) {
    g_loader = loader;
    g_screen_framebuffer = 0; // a new context draws to its default framebuffer until told otherwise
    std::string missing;
#define TRIBBLES_GL11_LOAD(name)                                                      \
    tribbles_##name = reinterpret_cast<decltype(tribbles_##name)>(loader(#name));     \
    if (!tribbles_##name) missing += " " #name;
    TRIBBLES_GL11_FUNCTIONS(TRIBBLES_GL11_LOAD)
#undef TRIBBLES_GL11_LOAD
    if (!missing.empty()) {
        *error = "the OpenGL context lacks basic functions:" + missing;
        return false;
    }
    // glewInit() also initialises GLX extensions and reports their absence
    // under OSMesa (GLEW_ERROR_NO_GLX_DISPLAY, ..._GLX_VERSION_11_ONLY) after
    // it has loaded the core functions, so its result is not the test; the
    // context's own version is.
    glewExperimental = GL_TRUE;
    (void)glewInit();
    GLint major = 0, minor = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    glGetError(); // GL_MAJOR_VERSION is unknown to pre-3.0 contexts
    if (major * 10 + minor < kRequiredMajor * 10 + kRequiredMinor || !GLEW_VERSION_3_3) {
        const GLubyte* v = glGetString(GL_VERSION);
        *error = "OpenGL " + std::to_string(kRequiredMajor) + "." + std::to_string(kRequiredMinor) +
                 " core is required, the context offers " + (v ? reinterpret_cast<const char*>(v) : "none");
        return false;
    }
    return true;
}

} // namespace tribbles::gl
