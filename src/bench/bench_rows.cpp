#include "bench/bench_rows.h"

#include "app/tunables.h"

namespace tribbles {

const char* row_group_name(RowGroup g) {
    switch (g) {
    case RowGroup::Reference: return "reference";
    case RowGroup::Preset: return "preset";
    case RowGroup::Baseline: return "baseline";
    case RowGroup::Sweep: return "sweep";
    case RowGroup::Saving: return "saving";
    }
    return "?";
}

std::vector<BenchRowSpec> bench_row_specs() {
    using Q = Quality;
    std::vector<BenchRowSpec> rows = {
        // The most accurate image the renderer makes: every shell on every
        // tribble, in both passes, the largest map with the widest filter.
        {"reference", RowGroup::Reference, Q::Reference, {}, "128 shells, no LOD or culling, 4096 map, 7x7 PCF"},
        {"low", RowGroup::Preset, Q::Low, {}, "--quality low"},
        {"medium", RowGroup::Preset, Q::Medium, {}, "--quality medium"},
        {"high", RowGroup::Preset, Q::High, {}, "--quality high (the default)"},
        // How the 2007 original drew, at the high preset's image settings.
        {"naive", RowGroup::Baseline, Q::High,
         {{"fur.instanced", 0}, {"fur.lod", 0}, {"cull.enabled", 0}, {"fur.shadow_shells", 32}, {"shadow.cache", 0},
          {"render.cores_first", 0}},
         "high's image, one draw per shell, all tribbles at full shells, 32 shadow shells, room first"},
    };
    for (int shells : {4, 8, 16, 128})
        rows.push_back({"shells " + std::to_string(shells), RowGroup::Sweep, Q::High,
                        {{"fur.shells", shells}, {"fur.lod", 0}}, "high, no LOD, this many shells"});
    for (int size : {512, 1024, 4096})
        rows.push_back({"shadow " + std::to_string(size), RowGroup::Sweep, Q::High, {{"shadow.size", size}},
                        "high with this shadow map size"});
    for (int shells : {1, 3, 8})
        rows.push_back({"shadow shells " + std::to_string(shells), RowGroup::Sweep, Q::High,
                        {{"fur.shadow_shells", shells}}, "high, this many fur shells in the shadow pass"});
    for (int pcf : {1, 5, 7})
        rows.push_back({"pcf " + std::to_string(pcf), RowGroup::Sweep, Q::High, {{"shadow.pcf", pcf}},
                        "high with this PCF filter width"});
    const std::vector<BenchRowSpec> savings = {
        {"high, no LOD", RowGroup::Saving, Q::High, {{"fur.lod", 0}}, "every tribble at 64 shells"},
        {"high, 32 shells", RowGroup::Saving, Q::High, {{"fur.shells", 32}}, "near tribbles at half high's shells"},
        {"high as before", RowGroup::Saving, Q::High,
         {{"fur.shells", 32}, {"fur.lod_min_shells", 3}, {"fur.lod_shells_per_pixel", 1}},
         "high before the fur-region yardstick: 32 shells, LOD 1 per pixel down to 3"},
        {"high, no culling", RowGroup::Saving, Q::High, {{"cull.enabled", 0}}, "tribbles outside the view drawn too"},
        {"high, 32 shadow shells", RowGroup::Saving, Q::High, {{"fur.shadow_shells", 32}},
         "the shadow pass at the full shell count"},
        {"high, room first", RowGroup::Saving, Q::High, {{"render.cores_first", 0}},
         "walls shaded before the cores hide them"},
        {"high, no shadows", RowGroup::Saving, Q::High, {{"shadow.enabled", 0}}, "what shadows cost and give"},
        {"high, no fur", RowGroup::Saving, Q::High, {{"fur.enabled", 0}}, "bare cores: what the fur costs and gives"},
    };
    rows.insert(rows.end(), savings.begin(), savings.end());
    return rows;
}

bool row_settings(const BenchRowSpec& row, const std::vector<std::string>& assignments, Settings* out,
                  std::string* error) {
    register_tunables(*out);
    for (const std::string& a : assignments)
        if (!out->set_assignment(a, error)) return false;
    out->apply_quality(row.quality);
    for (const auto& [name, value] : row.set) out->override_value(name, value);
    return true;
}

} // namespace tribbles
