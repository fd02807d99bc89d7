// What the platform reports each frame: keys held, keys pressed since the
// last poll, mouse movement. Feature code (camera, app) reads this and never
// sees GLFW, so tests can drive it without a window.
#pragma once
#include <array>
#include <vector>

namespace tribbles {

enum class Key {
    W, A, S, D, Q, E, Shift, Escape, F, M, H, F1, F2, F12, Tab, N, Space, O, F9, Count
};

struct InputFrame {
    std::array<bool, int(Key::Count)> held{};  // down right now
    std::vector<Key> pressed;                  // went down since the last poll, in order
    double mouse_dx = 0, mouse_dy = 0;         // pixels moved while the mouse is captured
    bool close_requested = false;              // window close button

    bool is_held(Key k) const { return held[int(k)]; }
    bool was_pressed(Key k) const {
        for (Key p : pressed)
            if (p == k) return true;
        return false;
    }
    void begin_frame() { // keep held keys, forget events
        pressed.clear();
        mouse_dx = mouse_dy = 0;
    }
};

} // namespace tribbles
