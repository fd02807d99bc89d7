// The one interface between the demo and its OpenGL context: a GLFW window,
// an OSMesa buffer in memory, or EGL without a window (a GPU where there is
// one). All load GL through gfx/gl.h, so the renderer above is the same code.
#pragma once
#include <memory>
#include <string>

#include "core/image.h"
#include "core/input.h"

namespace tribbles {

// Offscreen contexts: OSMesa (llvmpipe, what the goldens use) or EGL.
enum class HeadlessApi { OsMesa, Egl };
const char* headless_api_name(HeadlessApi api); // "osmesa" / "egl"

struct PlatformDesc {
    int width = 1280, height = 720;  // framebuffer size in pixels
    bool fullscreen = false;
    bool vsync = true;
    bool debug_context = false;      // KHR_debug output (debug builds)
    const char* title = "Tribbles";
    HeadlessApi headless_api = HeadlessApi::OsMesa; // create_headless_platform
};

class Platform {
public:
    virtual ~Platform() = default;

    virtual const char* name() const = 0;      // "window", "osmesa" or "egl"
    // More about the context where there is more to say (EGL: version, vendor, device).
    virtual std::string describe() const { return ""; }
    virtual bool headless() const = 0;
    // Gathers input since the last call into *input (held keys are kept).
    virtual void poll(InputFrame* input) = 0;
    // Size to render at; 0x0 while a window is minimised (skip the frame).
    virtual int width() const = 0;
    virtual int height() const = 0;
    // Reads the frame just drawn (call before present), top row first.
    virtual bool read_pixels(Image* out) = 0;
    virtual void present() = 0;
    // Monotonic seconds since start (real time, also when headless).
    virtual double seconds() const = 0;
    // Blocks until an event or the timeout (used while minimised).
    virtual void wait_events(double timeout_seconds) = 0;

    virtual void set_fullscreen(bool on) = 0;
    virtual bool fullscreen() const = 0;
    virtual void set_mouse_captured(bool on) = 0;
    virtual bool mouse_captured() const = 0;

    // Dear ImGui's platform half (pointer, buttons, wheel, keys, text, cursor
    // shapes) for the tweak panel: only a window has one. ui_init needs a
    // current ImGui context; the default (headless) has no UI input.
    virtual bool ui_init() { return false; }
    virtual void ui_new_frame() {}
    virtual void ui_shutdown() {}
    // While the UI is active the pointer is free and visible, input reaches
    // ImGui as well as the demo, and a click or regained focus does not
    // capture the mouse; switching it off restores the capture from before.
    virtual void set_ui_active(bool on) {}
};

// Each returns nullptr with one line in *error when no context can be had.
std::unique_ptr<Platform> create_window_platform(const PlatformDesc& desc, std::string* error);
std::unique_ptr<Platform> create_osmesa_platform(const PlatformDesc& desc, std::string* error);
std::unique_ptr<Platform> create_egl_platform(const PlatformDesc& desc, std::string* error);
// The one desc.headless_api names.
std::unique_ptr<Platform> create_headless_platform(const PlatformDesc& desc, std::string* error);

} // namespace tribbles
