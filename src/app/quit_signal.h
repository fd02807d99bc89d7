// SIGINT and SIGTERM ask the frame loop to stop, so the run ends the normal
// way (stats written, exit 0) instead of dying mid-frame.
#pragma once

namespace tribbles {

void install_quit_signal_handlers();
bool quit_signal_received();

} // namespace tribbles
