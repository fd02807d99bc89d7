#include "audio/bench/aubio_peer.h"

#include <cstdio>
#include <cstdlib>

namespace tribbles::audio {

bool have_aubio() { return std::system("command -v aubio >/dev/null 2>&1") == 0; }

std::vector<double> aubio_beats(const std::string& path) {
    std::vector<double> beats;
    const std::string cmd = "aubio beat '" + path + "' 2>/dev/null";
    if (std::FILE* p = ::popen(cmd.c_str(), "r")) {
        double t;
        while (std::fscanf(p, "%lf", &t) == 1) beats.push_back(t);
        ::pclose(p);
    }
    return beats;
}

} // namespace tribbles::audio
