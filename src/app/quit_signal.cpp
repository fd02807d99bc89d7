#include "app/quit_signal.h"

#include <csignal>

namespace tribbles {
namespace {
volatile std::sig_atomic_t g_quit = 0;
extern "C" void on_quit_signal(int) { g_quit = 1; }
} // namespace

void install_quit_signal_handlers() {
    struct sigaction sa = {};
    sa.sa_handler = on_quit_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    // Past a file-size limit (ulimit -f) a write fails with EFBIG, which the
    // outputs report as one line; the default action would kill the demo and
    // leave half a file.
    std::signal(SIGXFSZ, SIG_IGN);
}

bool quit_signal_received() { return g_quit != 0; }

} // namespace tribbles
