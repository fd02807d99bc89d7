// Dear ImGui on the demo's context: the ImGui context, the platform's input
// half (Platform::ui_*: GLFW's backend in a window) and ImGui's OpenGL 3
// renderer. That renderer loads GL through its own loader (dlopen libGL.so.1
// and its glXGetProcAddressARB), which serves the GLX window; OSMesa has no
// UI input, so headless runs never start one and draw exactly as before.
// The split follows the frame: begin/end build the widgets into draw data
// in the update phase (no GL), draw() renders them after the scene.
#pragma once
#include <string>

namespace tribbles {

class Platform;

class ImguiLayer {
public:
    ImguiLayer() = default;
    ImguiLayer(const ImguiLayer&) = delete;
    ImguiLayer& operator=(const ImguiLayer&) = delete;
    ~ImguiLayer() { shutdown(); }

    // False when the platform has no UI input (headless: *error stays empty)
    // or ImGui's OpenGL 3 renderer cannot start (one line in *error).
    bool init(Platform* platform, std::string* error);
    bool ready() const { return platform_ != nullptr; }
    void begin_frame(); // this frame's input; widgets follow (no GL)
    void end_frame();   // the widgets become draw data (no GL)
    void draw();        // the draw data, over whatever is in the framebuffer
    // True while a widget takes the keyboard (typing a value): keys are not the demo's.
    bool wants_keyboard() const;
    // True while a widget is held (a slider dragged): changes are still coming.
    static bool any_item_active();
    void shutdown();    // before the context goes (the App's member order does it)

private:
    Platform* platform_ = nullptr;
    bool framed_ = false; // end_frame() made draw data since the last draw()
};

} // namespace tribbles
