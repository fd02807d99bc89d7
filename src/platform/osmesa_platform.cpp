// Headless rendering: an OSMesa (llvmpipe) OpenGL core context drawing into
// a buffer in memory. No display, no GPU, no audio device needed.
// libOSMesa is opened at run time, not linked: it brings LLVM (about 150 MB
// with its dependencies), which a machine rendering on its GPU through
// --headless=egl need not have.
#include "gfx/gl.h"

// glew.h undefines GLAPI at its end; osmesa.h needs it (docs/design.md).
#ifndef GLAPI
#define GLAPI extern
#endif
#include <GL/osmesa.h>

#include <dlfcn.h>

#include <cstring>

#include "platform/headless_platform.h"
#include "platform/make_platform.h"

namespace tribbles {
namespace {

// The four OSMesa functions the platform calls, from libOSMesa opened once.
struct OsMesaApi {
    decltype(&OSMesaCreateContextAttribs) create_context_attribs = nullptr;
    decltype(&OSMesaMakeCurrent) make_current = nullptr;
    decltype(&OSMesaGetProcAddress) get_proc_address = nullptr;
    decltype(&OSMesaDestroyContext) destroy_context = nullptr;
};
OsMesaApi g_osmesa;

bool open_osmesa(std::string* error) {
    if (g_osmesa.get_proc_address) return true;
    void* lib = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_LOCAL);
    if (!lib) lib = dlopen("libOSMesa.so", RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        *error = "OSMesa is not installed (" + std::string(dlerror()) + "); Debian's package is libosmesa6";
        return false;
    }
    OsMesaApi api;
    api.create_context_attribs =
        reinterpret_cast<decltype(api.create_context_attribs)>(dlsym(lib, "OSMesaCreateContextAttribs"));
    api.make_current = reinterpret_cast<decltype(api.make_current)>(dlsym(lib, "OSMesaMakeCurrent"));
    api.destroy_context = reinterpret_cast<decltype(api.destroy_context)>(dlsym(lib, "OSMesaDestroyContext"));
    api.get_proc_address = reinterpret_cast<decltype(api.get_proc_address)>(dlsym(lib, "OSMesaGetProcAddress"));
    if (!api.create_context_attribs || !api.make_current || !api.destroy_context || !api.get_proc_address) {
        *error = "libOSMesa lacks OSMesaCreateContextAttribs (Mesa older than 11.2?)";
        return false;
    }
    g_osmesa = api;
    return true;
}

gl::ProcAddress osmesa_loader(const char* name) { return g_osmesa.get_proc_address(name); }

class OsMesaPlatform final : public HeadlessPlatform {
public:
    ~OsMesaPlatform() override {
        if (context_) g_osmesa.destroy_context(context_);
    }

    bool init(const PlatformDesc& desc, std::string* error) {
        if (!open_osmesa(error)) return false;
        width_ = desc.width;
        height_ = desc.height;
        pixels_.assign(std::size_t(width_) * height_ * 4, 0);
        // Ask for the newest core profile first; 3.3 is what the renderer needs.
        const int versions[][2] = {{4, 5}, {gl::kRequiredMajor, gl::kRequiredMinor}};
        for (const auto& v : versions) {
            const int attribs[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 8,
                                   OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, v[0],
                                   OSMESA_CONTEXT_MINOR_VERSION, v[1], 0};
            context_ = g_osmesa.create_context_attribs(attribs, nullptr);
            if (context_) break;
        }
        if (!context_) {
            *error = "OSMesa cannot create an OpenGL 3.3 core context";
            return false;
        }
        if (!g_osmesa.make_current(context_, pixels_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
            *error = "OSMesa cannot make a " + std::to_string(width_) + "x" + std::to_string(height_) +
                     " buffer current (too large?)";
            return false;
        }
        return gl::load_functions(osmesa_loader, error);
    }

    const char* name() const override { return "osmesa"; }

    bool read_pixels(Image* out) override {
        glFinish();
        *out = Image(width_, height_);
        std::memcpy(out->rgba.data(), pixels_.data(), pixels_.size());
        flip_rows(*out); // OSMesa's rows run bottom-up, like GL's
        make_opaque(*out);
        return true;
    }

private:
    OSMesaContext context_ = nullptr;
    std::vector<unsigned char> pixels_;
};

} // namespace

std::unique_ptr<Platform> create_osmesa_platform(const PlatformDesc& desc, std::string* error) {
    return make_platform<OsMesaPlatform>(desc, error);
}

} // namespace tribbles
