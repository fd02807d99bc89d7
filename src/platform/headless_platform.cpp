// Picks the offscreen context --headless[=osmesa|egl] asks for.
#include "platform/platform.h"

namespace tribbles {

const char* headless_api_name(HeadlessApi api) { return api == HeadlessApi::Egl ? "egl" : "osmesa"; }

std::unique_ptr<Platform> create_headless_platform(const PlatformDesc& desc, std::string* error) {
    return desc.headless_api == HeadlessApi::Egl ? create_egl_platform(desc, error)
                                                 : create_osmesa_platform(desc, error);
}

} // namespace tribbles
