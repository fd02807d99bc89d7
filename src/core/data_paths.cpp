#include "core/data_paths.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace tribbles {

bool is_directory(const std::string& path) {
    struct stat st;
    return ::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

bool is_regular_file(const std::string& path) {
    struct stat st;
    return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

static std::string executable_dir(const char* argv0) {
    char buf[PATH_MAX];
    ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
    std::string exe = n > 0 ? std::string(buf, std::size_t(n)) : std::string(argv0 ? argv0 : "");
    const std::size_t slash = exe.rfind('/');
    return slash == std::string::npos ? "." : exe.substr(0, slash);
}

bool find_data_paths(const char* argv0, DataPaths* out, std::string* error) {
    std::vector<std::string> candidates;
    if (const char* env = std::getenv("TRIBBLES_DATA_DIR")) {
        // An explicit choice is not second-guessed: if it is wrong, say so.
        if (!is_directory(std::string(env) + "/shaders")) {
            *error = std::string("TRIBBLES_DATA_DIR=") + env + " has no shaders/ directory";
            return false;
        }
        out->root = env;
        return true;
    }
    const std::string exe = executable_dir(argv0);
    candidates = {exe, exe + "/../share/tribbles", TRIBBLES_SOURCE_DATA_DIR};
    for (const std::string& c : candidates) {
        if (is_directory(c + "/shaders")) {
            out->root = c;
            return true;
        }
    }
    *error = "cannot find the shaders directory (looked in";
    for (const std::string& c : candidates) *error += " " + c + "/shaders";
    *error += "; set TRIBBLES_DATA_DIR)";
    return false;
}

bool can_create_file(const std::string& path, std::string* error) {
    if (is_directory(path)) {
        *error = path + " is a directory";
        return false;
    }
    const bool existed = ::access(path.c_str(), F_OK) == 0;
    FILE* f = std::fopen(path.c_str(), "ab");
    if (!f) {
        *error = "cannot write " + path + ": " + std::strerror(errno);
        return false;
    }
    std::fclose(f);
    if (!existed) ::unlink(path.c_str());
    return true;
}

} // namespace tribbles
