// Where the program finds shaders/ and assets/. Searched in order:
//   1. $TRIBBLES_DATA_DIR (a folder holding shaders/ and assets/)
//   2. the executable's folder, if it holds shaders/
//   3. <executable>/../share/tribbles (the installed layout)
//   4. the source tree the binary was built from
#pragma once
#include <string>

namespace tribbles {

struct DataPaths {
    std::string root;     // folder holding shaders/ and assets/
    std::string shaders() const { return root + "/shaders"; }
    std::string assets() const { return root + "/assets"; }
};

// argv0 helps when /proc/self/exe is not available. On failure returns false
// with one line in *error that lists where it looked.
bool find_data_paths(const char* argv0, DataPaths* out, std::string* error);

bool is_directory(const std::string& path);
bool is_regular_file(const std::string& path);
// True if a file can be created at `path` (tried without leaving one behind
// unless it already existed).
bool can_create_file(const std::string& path, std::string* error);

} // namespace tribbles
