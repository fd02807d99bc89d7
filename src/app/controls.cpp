#include "app/controls.h"

#include <sys/stat.h>

#include <cstdio>

namespace tribbles {

AppActions app_actions_from_input(const InputFrame& in) {
    AppActions a;
    a.quit = in.close_requested || in.was_pressed(Key::Escape);
    a.toggle_fullscreen = in.was_pressed(Key::F);
    a.toggle_help = in.was_pressed(Key::H) || in.was_pressed(Key::F1);
    a.toggle_overlay = in.was_pressed(Key::O);
    a.toggle_panel = in.was_pressed(Key::F2);
    a.toggle_mouse = in.was_pressed(Key::Tab);
    a.screenshot = in.was_pressed(Key::F12);
    a.toggle_recording = in.was_pressed(Key::F9);
    return a;
}

const HelpLine kKeyHelp[] = {
    {"W A S D", "move forward, left, back, right (free)"},
    {"Q / E", "move up / down (free)"},
    {"mouse", "look around (free)"},
    {"Shift", "move 4x faster"},
    {"M", "camera mode: free, flight, follow"},
    {"N", "follow the next tribble (follow)"},
    {"F", "fullscreen on / off"},
    {"Tab", "release / capture the mouse (or click)"},
    {"H or F1", "this help"},
    {"F2", "tweak panel: tunables live, frame graph (mouse works it)"},
    {"O", "overlay on / off"},
    {"F12", "screenshot (file name on stderr)"},
    {"F9", "start / stop recording a video with the music"},
    {"Esc", "quit"},
};
const int kKeyHelpCount = int(sizeof kKeyHelp / sizeof kKeyHelp[0]);

std::string unused_screenshot_path(const std::string& dir, std::time_t now, const std::string& extension) {
    std::tm local{};
    localtime_r(&now, &local);
    char stamp[32];
    std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &local);
    const std::string base = (dir.empty() ? std::string(".") : dir) + "/tribbles-" + stamp;
    std::string path = base + extension;
    struct stat st;
    for (int n = 2; ::stat(path.c_str(), &st) == 0 && n < 10000; ++n) path = base + "-" + std::to_string(n) + extension;
    return path;
}

} // namespace tribbles
