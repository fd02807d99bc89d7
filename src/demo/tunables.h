// Registers every tunable of the demo in one Settings registry.
#pragma once
#include "core/settings.h"

namespace tribbles {

void register_tunables(Settings& settings);

} // namespace tribbles
