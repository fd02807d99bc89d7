#include "bench/perceptual.h"

#include <cstdio>
#include <cstdlib>

namespace tribbles {
namespace {

// Single quotes for the shell; the benchmark's own paths never hold one.
std::string quoted(const std::string& s) { return "'" + s + "'"; }

} // namespace

bool butteraugli_available() { return std::system("command -v butteraugli >/dev/null 2>&1") == 0; }

bool butteraugli_score(const std::string& reference_png, const std::string& image_png, double* score,
                       std::string* error) {
    if (reference_png.find('\'') != std::string::npos || image_png.find('\'') != std::string::npos) {
        *error = "butteraugli: a path with a quote";
        return false;
    }
    const std::string command = "butteraugli " + quoted(reference_png) + " " + quoted(image_png) + " 2>&1";
    std::FILE* pipe = ::popen(command.c_str(), "r");
    if (!pipe) {
        *error = "cannot run butteraugli";
        return false;
    }
    char line[256] = {0};
    const bool got = std::fgets(line, sizeof line, pipe) != nullptr;
    const int status = ::pclose(pipe);
    char* end = nullptr;
    const double value = got ? std::strtod(line, &end) : 0;
    if (status != 0 || !got || end == line) {
        *error = "butteraugli failed on " + image_png + (got ? ": " + std::string(line) : std::string());
        if (!error->empty() && error->back() == '\n') error->pop_back();
        return false;
    }
    *score = value;
    return true;
}

} // namespace tribbles
