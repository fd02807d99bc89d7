// libFuzzer target: the command line and --set parsing. The input is split
// at NUL bytes into argv; every parse must end in success or one clear line,
// never a crash, a hang or undefined behaviour.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "demo/options.h"
#include "demo/tunables.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::vector<std::string> args = {"tribbles"};
    std::string current;
    for (std::size_t i = 0; i < size && args.size() < 64; ++i) {
        if (data[i] == 0) {
            args.push_back(current);
            current.clear();
        } else {
            current.push_back(char(data[i]));
        }
    }
    args.push_back(current);
    std::vector<const char*> argv;
    for (const std::string& a : args) argv.push_back(a.c_str());

    tribbles::Options options;
    std::string error;
    const bool ok = tribbles::parse_options(int(argv.size()), argv.data(), &options, &error);
    if (!ok && (error.empty() || error.find('\n') != std::string::npos)) __builtin_trap(); // one line, always
    if (ok) {
        tribbles::Settings settings;
        for (const std::string& a : options.assignments) {
            std::string e;
            if (!settings.set_assignment(a, &e) && (e.empty() || e.find('\n') != std::string::npos)) __builtin_trap();
        }
        settings.apply_quality(options.quality);
    }
    return 0;
}
