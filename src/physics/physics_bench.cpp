#include "physics/physics_bench.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <variant>

#include "physics/physics_world.h"

namespace tribbles {
namespace {

using Clock = std::chrono::steady_clock;

PhysicsDesc crowd_desc(std::uint64_t seed, int tribbles, bool sleeping) {
    PhysicsDesc d;
    d.seed = seed;
    d.tribbles = tribbles;
    d.sleeping = sleeping;
    d.scripted = default_scripted_path(d.room);
    return d;
}

struct CostRun {
    double median = 0, p95 = 0, awake = 0;
};

CostRun summarize_steps(std::vector<double>& ms, double awake_sum, int steps) {
    std::sort(ms.begin(), ms.end());
    CostRun r;
    r.median = ms[ms.size() / 2];
    r.p95 = ms[std::min(ms.size() - 1, std::size_t(std::ceil(0.95 * double(ms.size()))) - 1)];
    r.awake = steps ? awake_sum / steps : 0;
    return r;
}

// The same crowd with sleeping on and off, stepped in lockstep: one step of
// each in turn, so both see the same machine load and the ratio holds even
// when other work comes and goes.
void time_steps(std::uint64_t seed, int tribbles, const PhysicsBenchOptions& o, CostRun* sleeping, CostRun* awake) {
    PhysicsWorld worlds[2];
    std::string error;
    for (int k = 0; k < 2; ++k) worlds[k].init(crowd_desc(seed, tribbles, k == 0), &error);
    const double hz = 1.0 / worlds[0].step_seconds();
    const int warmup = int(std::lround(o.warmup_s * hz)), measured = std::max(1, int(std::lround(o.measure_s * hz)));
    for (int i = 0; i < warmup; ++i) worlds[0].step(), worlds[1].step();
    double awake_before[2] = {worlds[0].stats().awake_sum, worlds[1].stats().awake_sum};
    std::vector<double> ms[2];
    for (auto& m : ms) m.resize(std::size_t(measured));
    for (int i = 0; i < measured; ++i) {
        for (int k = 0; k < 2; ++k) {
            const auto t0 = Clock::now();
            worlds[k].step();
            ms[k][std::size_t(i)] = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
        }
    }
    *sleeping = summarize_steps(ms[0], worlds[0].stats().awake_sum - awake_before[0], measured);
    *awake = summarize_steps(ms[1], worlds[1].stats().awake_sum - awake_before[1], measured);
}

// The accuracy scene: a floor of tribbles, each thrown once at 0.2 s with its
// seeded jump, left to bounce, collide and settle; no sleeping, so resting
// jitter is visible. The energy curve is sampled every 50 ms (a whole number
// of steps at 60, 120, 240 and 1000 Hz).
struct AccuracyRun {
    TimeStepRow row;
    std::vector<double> energy;
    double injected = 0;
};

AccuracyRun accuracy_run(double hz, bool projection, const PhysicsBenchOptions& o) {
    PhysicsDesc d;
    d.projection = projection;
    d.seed = o.seed;
    d.tribbles = o.error_tribbles;
    d.hz = hz;
    d.sleeping = false;
    d.jumps.first_max = 0.2f;
    d.jumps.interval_min = d.jumps.interval_max = 1e9f; // one jump each
    PhysicsWorld world;
    std::string error;
    world.init(d, &error);
    const int per_sample = int(std::lround(hz * 0.05));
    const int settle = int(std::lround(o.settle_s * hz)), total = settle + int(std::lround(o.jitter_s * hz));
    AccuracyRun run;
    run.row.hz = hz;
    run.row.projection = projection;
    double rest_sum = 0, speed2_sum = 0;
    std::uint64_t rest_steps = 0, speed_samples = 0;
    const auto t0 = Clock::now();
    for (int i = 1; i <= total; ++i) {
        world.step();
        if (i % per_sample == 0) run.energy.push_back(world.total_energy());
        if (i > settle) {
            rest_sum += world.deepest_contact();
            ++rest_steps;
            for (int k = 0; k < world.tribble_count(); ++k) {
                const BodyState b = world.body(k);
                speed2_sum += b.velocity.x * b.velocity.x + b.velocity.y * b.velocity.y + b.velocity.z * b.velocity.z;
                ++speed_samples;
            }
        }
    }
    const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    const PhysicsStats& s = world.stats();
    run.row.max_penetration_mm = s.max_penetration * 1000;
    run.row.rest_penetration_mm = rest_steps ? rest_sum / double(rest_steps) * 1000 : 0;
    run.row.jitter_mm_s = speed_samples ? std::sqrt(speed2_sum / double(speed_samples)) * 1000 : 0;
    run.row.ms_per_sim_second = seconds * 1000 / (total / hz);
    run.row.nan_count = int(s.nan_count);
    run.row.escaped = int(s.escaped);
    run.injected = world.injected_energy();
    return run;
}

void compare_energy(const AccuracyRun& ref, AccuracyRun* run) {
    const std::size_t n = std::min(ref.energy.size(), run->energy.size());
    const double scale = ref.injected > 0 ? ref.injected : 1.0;
    double worst = 0, sum = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double diff = run->energy[i] - ref.energy[i];
        worst = std::max(worst, std::fabs(diff));
        sum += diff;
    }
    run->row.energy_error = worst / scale;
    run->row.energy_drift = n ? sum / double(n) / scale : 0;
}

} // namespace

PhysicsBenchResult run_physics_bench(const PhysicsBenchOptions& o, void (*progress)(const char*)) {
    PhysicsBenchResult result;
    result.precision = PhysicsWorld::precision();
    result.reference_hz = o.reference_hz;
    result.error_tribbles = o.error_tribbles;
    char line[200];
    for (int n : o.counts) {
        CostRun sleeping, awake;
        time_steps(o.seed, n, o, &sleeping, &awake);
        StepCostRow row;
        row.tribbles = n;
        row.ms_median = sleeping.median;
        row.ms_p95 = sleeping.p95;
        row.us_per_tribble = n ? sleeping.median * 1000 / n : 0;
        row.awake_fraction = sleeping.awake;
        row.ms_median_no_sleep = awake.median;
        result.cost.push_back(row);
        if (progress) {
            std::snprintf(line, sizeof line, "step cost: %d tribbles done", n);
            progress(line);
        }
    }
    const AccuracyRun reference = accuracy_run(o.reference_hz, true, o);
    for (std::size_t k = 0; k <= o.rates.size(); ++k) {
        const bool control = k == o.rates.size(); // the demo's rate without projection
        const double hz = control ? 120.0 : o.rates[k];
        AccuracyRun run = accuracy_run(hz, !control, o);
        compare_energy(reference, &run);
        result.accuracy.push_back(run.row);
        if (progress) {
            std::snprintf(line, sizeof line, "time step: %g Hz%s done", hz, control ? " without projection" : "");
            progress(line);
        }
    }
    result.accuracy.push_back(reference.row); // errors against itself: zero
    return result;
}

std::string format_physics_bench(const PhysicsBenchResult& r) {
    std::string out;
    char line[256];
    std::snprintf(line, sizeof line, "physics benchmark: Bullet %s precision\n\n", r.precision.c_str());
    out += line;
    out += "step cost (jumping crowd with the special tribble, 120 Hz)\n";
    out += "tribbles  ms/step median  ms/step p95  us/tribble  awake  ms/step no sleeping\n";
    for (const StepCostRow& c : r.cost) {
        std::snprintf(line, sizeof line, "%8d  %14.3f  %11.3f  %10.2f  %5.2f  %19.3f\n", c.tribbles, c.ms_median,
                      c.ms_p95, c.us_per_tribble, c.awake_fraction, c.ms_median_no_sleep);
        out += line;
    }
    std::snprintf(line, sizeof line,
                  "\nerror against time step (%d tribbles thrown once; reference %g Hz)\n", r.error_tribbles,
                  r.reference_hz);
    out += line;
    out += "    hz  max pen mm  rest pen mm  jitter mm/s  energy err %  energy drift %  ms/sim s  nan  escaped\n";
    for (const TimeStepRow& a : r.accuracy) {
        std::snprintf(line, sizeof line, "%5g%c  %10.2f  %11.3f  %11.3f  %12.2f  %14.2f  %8.1f  %3d  %7d\n", a.hz,
                      a.projection ? ' ' : '*',
                      a.max_penetration_mm, a.rest_penetration_mm, a.jitter_mm_s, a.energy_error * 100,
                      a.energy_drift * 100, a.ms_per_sim_second, a.nan_count, a.escaped);
        out += line;
    }
    out += "  (* without the post-step overlap projection)\n";
    return out;
}

namespace {

// A row's members in the order and under the names bench.json gives them.
template <class Row>
struct JsonField {
    const char* key;
    std::variant<int Row::*, double Row::*, bool Row::*> member;
};

const JsonField<StepCostRow> kStepCostFields[] = {
    {"tribbles", &StepCostRow::tribbles},
    {"ms_median", &StepCostRow::ms_median},
    {"ms_p95", &StepCostRow::ms_p95},
    {"us_per_tribble", &StepCostRow::us_per_tribble},
    {"awake_fraction", &StepCostRow::awake_fraction},
    {"ms_median_no_sleep", &StepCostRow::ms_median_no_sleep},
};

const JsonField<TimeStepRow> kTimeStepFields[] = {
    {"hz", &TimeStepRow::hz},
    {"projection", &TimeStepRow::projection},
    {"max_penetration_mm", &TimeStepRow::max_penetration_mm},
    {"rest_penetration_mm", &TimeStepRow::rest_penetration_mm},
    {"jitter_mm_s", &TimeStepRow::jitter_mm_s},
    {"energy_error", &TimeStepRow::energy_error},
    {"energy_drift", &TimeStepRow::energy_drift},
    {"ms_per_sim_second", &TimeStepRow::ms_per_sim_second},
    {"nan_count", &TimeStepRow::nan_count},
    {"escaped", &TimeStepRow::escaped},
};

// An array under `key` with one object per row.
template <class Row, std::size_t N>
void write_rows(JsonWriter& j, const char* key, const std::vector<Row>& rows, const JsonField<Row> (&fields)[N]) {
    j.begin_array(key);
    for (const Row& row : rows) {
        j.begin_object();
        for (const JsonField<Row>& f : fields) std::visit([&](auto m) { j.value(f.key, row.*m); }, f.member);
        j.end_object();
    }
    j.end_array();
}

} // namespace

void write_physics_bench(JsonWriter& j, const PhysicsBenchResult& r) {
    j.value("precision", r.precision);
    write_rows(j, "step_cost", r.cost, kStepCostFields);
    j.value("reference_hz", r.reference_hz);
    j.value("error_tribbles", r.error_tribbles);
    write_rows(j, "time_step", r.accuracy, kTimeStepFields);
}

} // namespace tribbles
