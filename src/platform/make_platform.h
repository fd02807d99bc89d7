// What every backend's create_*_platform does: build the backend, open its
// context, and hand it out only when that worked.
#pragma once
#include <memory>
#include <string>

#include "platform/platform.h"

namespace tribbles {

// P has `bool init(const PlatformDesc&, std::string* error)`; nullptr (with
// init's line in *error) when init fails.
template <class P>
std::unique_ptr<Platform> make_platform(const PlatformDesc& desc, std::string* error) {
    auto platform = std::make_unique<P>();
    if (!platform->init(desc, error)) return nullptr;
    return platform;
}

} // namespace tribbles
