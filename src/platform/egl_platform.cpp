// Headless rendering through EGL, with no window and no surface: the EGL
// device platform (EGL_EXT_platform_device) where the driver offers it, a GPU
// before Mesa's software device, else Mesa's surfaceless platform. An OpenGL
// 3.3+ core context is made current with EGL_NO_SURFACE and draws into an FBO
// (gl::screen_framebuffer), read back with glReadPixels. On these machines
// that is llvmpipe again, within 3/255 of the OSMesa frame (PSNR > 70 dB; an
// FBO's edges break ties a little differently); on an NVIDIA card it is the
// GPU. TRIBBLES_EGL_DISPLAY=device|surfaceless tries only that one.
#include "gfx/gl.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdlib>
#include <cstring>
#include <vector>

#include "gfx/gl_handles.h"
#include "platform/headless_platform.h"
#include "platform/make_platform.h"

namespace tribbles {
namespace {

// GLEW asks for GLX functions too (glewInit ends in glxewInit). There are
// none under EGL, but glvnd's eglGetProcAddress hands out a GL dispatch stub
// for any gl* name, and GLEW would call glXGetCurrentDisplay through one.
gl::ProcAddress egl_loader(const char* name) {
    return std::strncmp(name, "glX", 3) == 0 ? nullptr : eglGetProcAddress(name);
}

// Whole-word search in an EGL extension string.
bool has_extension(const char* list, const char* name) {
    if (!list) return false;
    const std::size_t n = std::strlen(name);
    for (const char* p = std::strstr(list, name); p; p = std::strstr(p + 1, name))
        if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
    return false;
}

std::string egl_error_text() {
    const EGLint e = eglGetError();
    switch (e) {
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    default: {
        char hex[16];
        std::snprintf(hex, sizeof hex, "0x%04x", unsigned(e));
        return hex;
    }
    }
}

// An EGL display still to be initialised, and what to call it in messages.
struct DisplayCandidate {
    EGLDisplay display = EGL_NO_DISPLAY;
    std::string what;
};

// The device platform's displays, GPUs first, then Mesa's software device.
void add_device_displays(PFNEGLGETPLATFORMDISPLAYEXTPROC get_display, std::vector<DisplayCandidate>* out,
                         std::string* why_none) {
    auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    auto query_string =
        reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(eglGetProcAddress("eglQueryDeviceStringEXT"));
    EGLDeviceEXT devices[16];
    EGLint count = 0;
    if (!query_devices || !query_string || !query_devices(16, devices, &count) || count == 0) {
        *why_none += "device platform: no devices; ";
        return;
    }
    std::vector<DisplayCandidate> software;
    for (EGLint i = 0; i < count; ++i) {
        const char* ext = query_string(devices[i], EGL_EXTENSIONS);
        const bool is_software = has_extension(ext, "EGL_MESA_device_software");
        const char* file = has_extension(ext, "EGL_EXT_device_drm") ? query_string(devices[i], EGL_DRM_DEVICE_FILE_EXT)
                                                                    : nullptr;
        DisplayCandidate c;
        c.display = get_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
        c.what = "device " + std::to_string(i) + " (" + (is_software ? "software" : file ? file : "GPU") + ")";
        if (c.display == EGL_NO_DISPLAY) *why_none += c.what + ": no display (" + egl_error_text() + "); ";
        else (is_software ? software : *out).push_back(c);
    }
    out->insert(out->end(), software.begin(), software.end());
}

// Every display worth trying, in order; *why_none says what was missing.
std::vector<DisplayCandidate> candidate_displays(std::string* why_none) {
    std::vector<DisplayCandidate> out;
    const char* only = std::getenv("TRIBBLES_EGL_DISPLAY");
    const std::string want = only ? only : "";
    if (!want.empty() && want != "device" && want != "surfaceless") {
        *why_none = "TRIBBLES_EGL_DISPLAY='" + want + "' is not device or surfaceless; ";
        return out;
    }
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    auto get_display =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!has_extension(client, "EGL_EXT_platform_base") || !get_display) {
        *why_none = "no EGL driver offers displays without a window (no EGL_EXT_platform_base: is libegl-mesa0 "
                    "or a GPU driver installed?); ";
        return out;
    }
    if (want.empty() || want == "device") {
        if (has_extension(client, "EGL_EXT_platform_device")) add_device_displays(get_display, &out, why_none);
        else *why_none += "no device platform (EGL_EXT_platform_device); ";
    }
    if (want.empty() || want == "surfaceless") {
        DisplayCandidate c;
        c.what = "Mesa surfaceless";
        if (has_extension(client, "EGL_MESA_platform_surfaceless"))
            c.display = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
        if (c.display != EGL_NO_DISPLAY) out.push_back(c);
        else *why_none += "no surfaceless platform (EGL_MESA_platform_surfaceless); ";
    }
    return out;
}

class EglPlatform final : public HeadlessPlatform {
public:
    ~EglPlatform() override {
        if (context_ != EGL_NO_CONTEXT) {
            if (fbo_) glDeleteFramebuffers(1, &fbo_);
            if (renderbuffers_[0]) glDeleteRenderbuffers(2, renderbuffers_);
            gl::set_screen_framebuffer(0);
            eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
            eglDestroyContext(display_, context_);
        }
        if (display_ != EGL_NO_DISPLAY) eglTerminate(display_);
        eglReleaseThread();
    }

    bool init(const PlatformDesc& desc, std::string* error) {
        width_ = desc.width;
        height_ = desc.height;
        std::string reasons;
        for (const DisplayCandidate& c : candidate_displays(&reasons)) {
            std::string why;
            if (open(c, desc.debug_context, &why)) break;
            reasons += c.what + ": " + why + "; ";
        }
        if (context_ == EGL_NO_CONTEXT) {
            reasons.resize(reasons.size() > 2 ? reasons.size() - 2 : 0); // the last "; "
            *error = "EGL cannot start: " + reasons;
            return false;
        }
        return gl::load_functions(egl_loader, error) && make_framebuffer(error);
    }

    const char* name() const override { return "egl"; }
    std::string describe() const override { return description_; }

    bool read_pixels(Image* out) override {
        *out = Image(width_, height_);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
        glReadBuffer(GL_COLOR_ATTACHMENT0);
        glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
        glPixelStorei(GL_PACK_ALIGNMENT, 4); // RGBA8 rows are whole words
        glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, out->rgba.data());
        flip_rows(*out); // GL's rows run bottom-up
        make_opaque(*out);
        return true;
    }

private:
    // Initialises one display and makes an OpenGL core context current on it
    // (the newest of 4.5 and 3.3 it gives); false with the reason in *why.
    bool open(const DisplayCandidate& c, bool debug, std::string* why) {
        EGLint major = 0, minor = 0;
        if (!eglInitialize(c.display, &major, &minor)) return *why = "eglInitialize: " + egl_error_text(), false;
        const char* ext = eglQueryString(c.display, EGL_EXTENSIONS);
        const bool ok = has_extension(ext, "EGL_KHR_create_context") && has_extension(ext, "EGL_KHR_surfaceless_context");
        if (!ok) *why = "no EGL_KHR_create_context / EGL_KHR_surfaceless_context";
        else if (!eglBindAPI(EGL_OPENGL_API)) *why = "no desktop OpenGL (eglBindAPI: " + egl_error_text() + ")";
        else if (create_context(c.display, has_extension(ext, "EGL_KHR_no_config_context"), debug, why)) {
            display_ = c.display;
            const char* vendor = eglQueryString(c.display, EGL_VENDOR);
            description_ = "EGL " + std::to_string(major) + "." + std::to_string(minor) + " (" +
                           (vendor ? vendor : "unknown vendor") + "), " + c.what;
            return true;
        }
        eglTerminate(c.display);
        return false;
    }

    bool create_context(EGLDisplay display, bool no_config_ok, bool debug, std::string* why) {
        // Any OpenGL config will do: nothing is drawn to an EGL surface.
        const EGLint config_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, 0, EGL_NONE};
        EGLConfig config = EGL_NO_CONFIG_KHR;
        EGLint configs = 0;
        if ((!eglChooseConfig(display, config_attribs, &config, 1, &configs) || configs == 0) && !no_config_ok)
            return *why = "no OpenGL config", false;
        const int versions[][2] = {{4, 5}, {gl::kRequiredMajor, gl::kRequiredMinor}};
        for (const auto& v : versions) {
            const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION_KHR, v[0], EGL_CONTEXT_MINOR_VERSION_KHR, v[1],
                                      EGL_CONTEXT_OPENGL_PROFILE_MASK_KHR, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT_KHR,
                                      EGL_CONTEXT_FLAGS_KHR, debug ? EGL_CONTEXT_OPENGL_DEBUG_BIT_KHR : 0, EGL_NONE};
            context_ = eglCreateContext(display, config, EGL_NO_CONTEXT, attribs);
            if (context_ != EGL_NO_CONTEXT) break;
        }
        if (context_ == EGL_NO_CONTEXT) return *why = "no OpenGL 3.3 core context (" + egl_error_text() + ")", false;
        if (eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) return true;
        *why = "eglMakeCurrent without a surface: " + egl_error_text();
        eglDestroyContext(display, context_);
        context_ = EGL_NO_CONTEXT;
        return false;
    }

    // The frame's target: RGBA8 colour and 24-bit depth with 8 of stencil, as
    // OSMesa's buffer, so both render the same pixels.
    bool make_framebuffer(std::string* error) {
        GLint max_size = 0;
        glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
        if (width_ > max_size || height_ > max_size) {
            *error = "EGL cannot make a " + std::to_string(width_) + "x" + std::to_string(height_) +
                     " framebuffer (at most " + std::to_string(max_size) + " a side)";
            return false;
        }
        glGenRenderbuffers(2, renderbuffers_);
        const GLenum formats[2] = {GL_RGBA8, GL_DEPTH24_STENCIL8};
        for (int i = 0; i < 2; ++i) {
            glBindRenderbuffer(GL_RENDERBUFFER, renderbuffers_[i]);
            glRenderbufferStorage(GL_RENDERBUFFER, formats[i], width_, height_);
        }
        glBindRenderbuffer(GL_RENDERBUFFER, 0);
        glGenFramebuffers(1, &fbo_);
        glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
        gl::label_object(GL_FRAMEBUFFER, fbo_, "EGL screen");
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, renderbuffers_[0]);
        glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, renderbuffers_[1]);
        const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
        if (status != GL_FRAMEBUFFER_COMPLETE) {
            char text[96];
            std::snprintf(text, sizeof text, "the EGL screen framebuffer is incomplete (status 0x%04x)", unsigned(status));
            *error = text;
            return false;
        }
        gl::set_screen_framebuffer(fbo_);
        return true;
    }

    EGLDisplay display_ = EGL_NO_DISPLAY;
    EGLContext context_ = EGL_NO_CONTEXT;
    GLuint fbo_ = 0, renderbuffers_[2] = {0, 0};
    std::string description_;
};

} // namespace

std::unique_ptr<Platform> create_egl_platform(const PlatformDesc& desc, std::string* error) {
    return make_platform<EglPlatform>(desc, error);
}

} // namespace tribbles
