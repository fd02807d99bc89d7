// The demo's own keys: quit, fullscreen, help, tweak panel, overlay, mouse
// capture, screenshot and video recording (the camera reads its keys itself: camera/camera_rig.h), and the
// key help table the overlay shows, listing every key of both.
#pragma once
#include <ctime>
#include <string>

#include "core/input.h"
#include "render/frame_view.h"

namespace tribbles {

struct AppActions {
    bool quit = false;              // Esc (or the window's close button)
    bool toggle_fullscreen = false; // F
    bool toggle_help = false;       // H or F1
    bool toggle_panel = false;      // F2: the tweak panel
    bool toggle_overlay = false;    // O
    bool toggle_mouse = false;      // Tab
    bool screenshot = false;        // F12
    bool toggle_recording = false;  // F9
};

AppActions app_actions_from_input(const InputFrame& input);

// Every key, as the help panel lists it.
extern const HelpLine kKeyHelp[];
extern const int kKeyHelpCount;

// "DIR/tribbles-YYYYMMDD-HHMMSS.png" (or `extension`) for the local time
// `now`; "-2", "-3", ... before the extension when that file exists, so a
// screenshot or a recording never overwrites one.
std::string unused_screenshot_path(const std::string& dir, std::time_t now, const std::string& extension = ".png");

} // namespace tribbles
