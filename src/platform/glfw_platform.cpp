// A GLFW window with an OpenGL 3.3+ core context (GLX), vsync, resizable,
// fullscreen on the window's own monitor and back to the exact old geometry.
// The mouse is captured for looking around; losing focus releases it (and
// regaining focus gives it back), a click into the window captures it again.
// Dear ImGui's GLFW backend gets this window's events only while the tweak
// panel is open (forwarded from the callbacks here, not installed by ImGui),
// so a closed panel costs nothing.
#define GLFW_INCLUDE_NONE // GL comes from gfx/gl.h
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <imgui.h>

#include <cstdio>

#include "gfx/gl.h"
#include "platform/make_platform.h"
#include "platform/platform.h"

namespace tribbles {
namespace {

std::string g_glfw_error; // last message from GLFW's error callback

void on_glfw_error(int code, const char* description) { g_glfw_error = description ? description : "unknown error"; }

gl::ProcAddress glfw_loader(const char* name) { return glfwGetProcAddress(name); }

bool map_key(int glfw_key, Key* out) {
    switch (glfw_key) {
    case GLFW_KEY_W: *out = Key::W; return true;
    case GLFW_KEY_A: *out = Key::A; return true;
    case GLFW_KEY_S: *out = Key::S; return true;
    case GLFW_KEY_D: *out = Key::D; return true;
    case GLFW_KEY_Q: *out = Key::Q; return true;
    case GLFW_KEY_E: *out = Key::E; return true;
    case GLFW_KEY_LEFT_SHIFT:
    case GLFW_KEY_RIGHT_SHIFT: *out = Key::Shift; return true;
    case GLFW_KEY_ESCAPE: *out = Key::Escape; return true;
    case GLFW_KEY_F: *out = Key::F; return true;
    case GLFW_KEY_M: *out = Key::M; return true;
    case GLFW_KEY_H: *out = Key::H; return true;
    case GLFW_KEY_F1: *out = Key::F1; return true;
    case GLFW_KEY_F2: *out = Key::F2; return true;
    case GLFW_KEY_F12: *out = Key::F12; return true;
    case GLFW_KEY_F9: *out = Key::F9; return true;
    case GLFW_KEY_TAB: *out = Key::Tab; return true;
    case GLFW_KEY_N: *out = Key::N; return true;
    case GLFW_KEY_SPACE: *out = Key::Space; return true;
    case GLFW_KEY_O: *out = Key::O; return true;
    default: return false;
    }
}

class GlfwPlatform final : public Platform {
public:
    ~GlfwPlatform() override {
        ui_shutdown();
        if (window_) glfwDestroyWindow(window_);
        glfwTerminate();
    }

    bool init(const PlatformDesc& desc, std::string* error) {
        glfwSetErrorCallback(on_glfw_error);
        if (!glfwInit()) {
            *error = "cannot open a window: " + g_glfw_error + " (use --headless to render without a display)";
            return false;
        }
        glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, gl::kRequiredMajor);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, gl::kRequiredMinor);
        glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
        glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
        glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, desc.debug_context ? GLFW_TRUE : GLFW_FALSE);
        glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
        glfwWindowHint(GLFW_DEPTH_BITS, 24);
        window_ = glfwCreateWindow(desc.width, desc.height, desc.title, nullptr, nullptr);
        if (!window_) {
            *error = "cannot create an OpenGL " + std::to_string(gl::kRequiredMajor) + "." +
                     std::to_string(gl::kRequiredMinor) + " core window: " + g_glfw_error;
            return false;
        }
        glfwSetWindowUserPointer(window_, this);
        glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int scancode, int action, int mods) {
            auto* self = static_cast<GlfwPlatform*>(glfwGetWindowUserPointer(w));
            self->on_key(key, action);
            if (self->ui_active_) ImGui_ImplGlfw_KeyCallback(w, key, scancode, action, mods);
        });
        glfwSetCharCallback(window_, [](GLFWwindow* w, unsigned int c) {
            if (static_cast<GlfwPlatform*>(glfwGetWindowUserPointer(w))->ui_active_) ImGui_ImplGlfw_CharCallback(w, c);
        });
        glfwSetScrollCallback(window_, [](GLFWwindow* w, double dx, double dy) {
            if (static_cast<GlfwPlatform*>(glfwGetWindowUserPointer(w))->ui_active_)
                ImGui_ImplGlfw_ScrollCallback(w, dx, dy);
        });
        glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double x, double y) {
            static_cast<GlfwPlatform*>(glfwGetWindowUserPointer(w))->on_cursor(x, y);
        });
        // GLFW reports the real pointer position when it enters the window,
        // even while the cursor is disabled (virtual): not a movement.
        glfwSetCursorEnterCallback(window_, [](GLFWwindow* w, int entered) {
            auto* self = static_cast<GlfwPlatform*>(glfwGetWindowUserPointer(w));
            self->have_cursor_ = false;
            if (self->ui_ready_) ImGui_ImplGlfw_CursorEnterCallback(w, entered); // where the pointer is
        });
        glfwSetWindowFocusCallback(window_, [](GLFWwindow* w, int focused) {
            auto* self = static_cast<GlfwPlatform*>(glfwGetWindowUserPointer(w));
            self->on_focus(focused == GLFW_TRUE);
            if (self->ui_ready_) ImGui_ImplGlfw_WindowFocusCallback(w, focused);
        });
        glfwSetMouseButtonCallback(window_, [](GLFWwindow* w, int button, int action, int mods) {
            auto* self = static_cast<GlfwPlatform*>(glfwGetWindowUserPointer(w));
            if (self->ui_active_) ImGui_ImplGlfw_MouseButtonCallback(w, button, action, mods); // the panel's click
            else if (button == GLFW_MOUSE_BUTTON_LEFT && action == GLFW_PRESS && !self->mouse_captured())
                self->set_mouse_captured(true);
        });
        glfwMakeContextCurrent(window_);
        if (!gl::load_functions(glfw_loader, error)) return false;
        glfwSwapInterval(desc.vsync ? 1 : 0);
        if (desc.fullscreen) set_fullscreen(true);
        set_mouse_captured(true);
        return true;
    }

    const char* name() const override { return "window"; }
    bool headless() const override { return false; }

    void poll(InputFrame* input) override {
        input_ = input;
        input->begin_frame();
        glfwPollEvents();
        input->close_requested = glfwWindowShouldClose(window_);
        input_ = nullptr;
    }

    int width() const override { return framebuffer_size().first; }
    int height() const override { return framebuffer_size().second; }

    bool read_pixels(Image* out) override {
        const auto [w, h] = framebuffer_size();
        if (w <= 0 || h <= 0) return false;
        *out = Image(w, h);
        glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
        glReadBuffer(GL_BACK);
        glPixelStorei(GL_PACK_ALIGNMENT, 1);
        glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, out->rgba.data());
        flip_rows(*out);
        make_opaque(*out);
        return true;
    }

    void present() override { glfwSwapBuffers(window_); }
    double seconds() const override { return glfwGetTime(); }
    void wait_events(double timeout) override { glfwWaitEventsTimeout(timeout); }

    void set_fullscreen(bool on) override {
        if (on == fullscreen()) return;
        if (on) {
            glfwGetWindowPos(window_, &saved_x_, &saved_y_);
            glfwGetWindowSize(window_, &saved_w_, &saved_h_);
            GLFWmonitor* monitor = monitor_under_window();
            if (!monitor) return;
            const GLFWvidmode* mode = glfwGetVideoMode(monitor);
            glfwSetWindowMonitor(window_, monitor, 0, 0, mode->width, mode->height, mode->refreshRate);
        } else {
            glfwSetWindowMonitor(window_, nullptr, saved_x_, saved_y_, saved_w_, saved_h_, 0);
        }
    }
    bool fullscreen() const override { return glfwGetWindowMonitor(window_) != nullptr; }

    void set_mouse_captured(bool on) override {
        if (ui_active_ && on) { // the panel keeps the pointer; capture when it closes
            captured_before_ui_ = true;
            return;
        }
        captured_ = on;
        released_by_focus_ = false;
        glfwSetInputMode(window_, GLFW_CURSOR, on ? GLFW_CURSOR_DISABLED : GLFW_CURSOR_NORMAL);
        if (on && glfwRawMouseMotionSupported()) glfwSetInputMode(window_, GLFW_RAW_MOUSE_MOTION, GLFW_TRUE);
        // Movement counts from where the cursor is now (GLFW's virtual cursor
        // while disabled): the very next motion event is already a movement.
        glfwGetCursorPos(window_, &cursor_x_, &cursor_y_);
        have_cursor_ = true;
    }
    bool mouse_captured() const override { return captured_; }

    // install_callbacks = false: the callbacks above forward to ImGui.
    bool ui_init() override {
        if (!ui_ready_) ui_ready_ = ImGui_ImplGlfw_InitForOpenGL(window_, false);
        return ui_ready_;
    }
    void ui_new_frame() override {
        if (ui_ready_) ImGui_ImplGlfw_NewFrame();
    }
    void ui_shutdown() override {
        if (ui_ready_) ImGui_ImplGlfw_Shutdown();
        ui_ready_ = ui_active_ = false;
    }
    void set_ui_active(bool on) override {
        if (!ui_ready_ || on == ui_active_) return;
        if (on) {
            captured_before_ui_ = captured_;
            set_mouse_captured(false);
            // Keys that went up while the panel was closed never reached ImGui.
            ImGuiIO& io = ImGui::GetIO();
            for (bool& down : io.KeysDown) down = false;
            io.ClearInputCharacters();
            ui_active_ = true;
        } else {
            ui_active_ = false;
            set_mouse_captured(captured_before_ui_);
        }
    }

    // Switching to another window frees the mouse; coming back returns it,
    // unless it was released on purpose (Tab) before.
    void on_focus(bool focused) {
        if (!focused && captured_) {
            set_mouse_captured(false);
            released_by_focus_ = true;
        } else if (focused && released_by_focus_) {
            set_mouse_captured(true);
        }
    }

private:
    std::pair<int, int> framebuffer_size() const {
        if (glfwGetWindowAttrib(window_, GLFW_ICONIFIED)) return {0, 0};
        int w = 0, h = 0;
        glfwGetFramebufferSize(window_, &w, &h);
        return {w, h};
    }

    // The monitor holding the window's centre, else the primary one.
    GLFWmonitor* monitor_under_window() const {
        int count = 0;
        GLFWmonitor** monitors = glfwGetMonitors(&count);
        const int cx = saved_x_ + saved_w_ / 2, cy = saved_y_ + saved_h_ / 2;
        for (int i = 0; i < count; ++i) {
            int mx = 0, my = 0;
            glfwGetMonitorPos(monitors[i], &mx, &my);
            const GLFWvidmode* mode = glfwGetVideoMode(monitors[i]);
            if (mode && cx >= mx && cx < mx + mode->width && cy >= my && cy < my + mode->height) return monitors[i];
        }
        return glfwGetPrimaryMonitor();
    }

    void on_key(int glfw_key, int action) {
        Key key;
        if (!input_ || !map_key(glfw_key, &key) || action == GLFW_REPEAT) return;
        input_->held[int(key)] = action == GLFW_PRESS;
        if (action == GLFW_PRESS) input_->pressed.push_back(key);
    }

    void on_cursor(double x, double y) {
        if (input_ && have_cursor_ && captured_) {
            input_->mouse_dx += x - cursor_x_;
            input_->mouse_dy += y - cursor_y_;
        }
        cursor_x_ = x;
        cursor_y_ = y;
        have_cursor_ = true;
    }

    GLFWwindow* window_ = nullptr;
    InputFrame* input_ = nullptr; // valid only inside poll()
    bool captured_ = false, have_cursor_ = false, released_by_focus_ = false;
    bool ui_ready_ = false, ui_active_ = false; // ImGui's GLFW half initialised / the panel open
    bool captured_before_ui_ = false;           // the capture to restore when the panel closes
    double cursor_x_ = 0, cursor_y_ = 0;
    int saved_x_ = 0, saved_y_ = 0, saved_w_ = 0, saved_h_ = 0;
};

} // namespace

std::unique_ptr<Platform> create_window_platform(const PlatformDesc& desc, std::string* error) {
    return make_platform<GlfwPlatform>(desc, error);
}

} // namespace tribbles
