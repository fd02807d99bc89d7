#include "physics/physics_stats.h"

namespace tribbles {

void PhysicsStats::write(JsonWriter& j) const {
    j.value("steps", (unsigned long long)steps);
    j.value("step_ms_median", step_ms.quantile(0.5));
    j.value("step_ms_p95", step_ms.quantile(0.95));
    j.value("step_ms_max", step_ms.max());
    j.value("nan_count", (unsigned long long)nan_count);
    j.value("escaped", (unsigned long long)escaped);
    j.value("max_penetration", max_penetration);
    j.value("max_speed", max_speed);
    j.value("jumps", (unsigned long long)jumps);
    j.value("awake_fraction", steps ? awake_sum / double(steps) : 0.0);
    j.value("ccd_body_steps", (unsigned long long)ccd_bodies);
    j.value("projections", (unsigned long long)projections);
}

} // namespace tribbles
