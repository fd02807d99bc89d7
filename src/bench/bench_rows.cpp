#include "bench/bench_rows.h"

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

namespace {

// The opaque and fur passes' savings on a software rasterizer (issue 15,
// the "frame" block): each switched off at `high`, and its knob swept.
void append_frame_cost_rows(std::vector<BenchRowSpec>* rows) {
    using T = Tunables;
    // The shell meshes' rows draw shells (the march needs no mesh).
    rows->push_back({"high, finest shell mesh", RowGroup::Saving, Quality::High,
                     [](T& t) {
                         t.fur.march = 0;
                         t.fur.mesh_error_px = 0;
                     },
                     "every shell at the near tessellation, however small the tribble"});
    for (float px : {1.0f, 2.0f, 4.0f})
        rows->push_back({"shell mesh " + std::to_string(px).substr(0, 3) + " px", RowGroup::Sweep, Quality::High,
                         [px](T& t) {
                             t.fur.march = 0;
                             t.fur.mesh_error_px = px;
                         },
                         "high with this shell silhouette error (fur.mesh_error_px)"});
    // Low draws its whole scene at render.scale 0.6 (docs/auto.md): what
    // that buys against its scene whole with the fur alone at half size (its
    // way before), and what its march's light once per pixel buys.
    rows->push_back({"low, scene at full size", RowGroup::Saving, Quality::Low,
                     [](T& t) {
                         t.auto_quality.scale = 1;
                         t.fur.scale = 0.5f;
                     },
                     "low's scene at the view's size, its shells alone at half (render.scale 1, fur.scale 0.5)"});
    rows->push_back({"low, march lit per sample", RowGroup::Saving, Quality::Low,
                     [](T& t) { t.fur.march_pixel_light = false; },
                     "low's march lighting every sample (fur.march_pixel_light 0)"});
    for (float scale : {0.5f, 0.71f})
        rows->push_back({"high, fur at " + std::to_string(scale).substr(0, 4) + " scale", RowGroup::Sweep,
                         Quality::High, [scale](T& t) { t.fur.scale = scale; },
                         "high's shells at this share of the frame's resolution (fur.scale)"});
}

} // namespace

std::vector<BenchRowSpec> bench_row_specs() {
    using Q = Quality;
    using T = Tunables;
    std::vector<BenchRowSpec> rows = {
        // The most accurate image the renderer makes: every shell on every
        // tribble, in both passes, the largest map with the widest filter.
        {"reference", RowGroup::Reference, Q::Reference, {}, "128 shells, no LOD or culling, 4096 map, 7x7 PCF"},
        {"low", RowGroup::Preset, Q::Low, {}, "--quality low"},
        {"medium", RowGroup::Preset, Q::Medium, {}, "--quality medium"},
        {"high", RowGroup::Preset, Q::High, {}, "--quality high (the default)"},
        // How the 2007 original drew, at the high preset's image settings.
        {"naive", RowGroup::Baseline, Q::High,
         [](T& t) {
             t.fur.march = 0;
             t.fur.instanced = false;
             t.fur.lod = false;
             t.render.cull = false;
             t.fur.shadow_shells = 32;
             t.fur.shadow_solid = 0;
             t.shadow.cache = false;
             t.render.cores_first = false;
         },
         "high's image, one draw per shell, all tribbles at full shells, 32 shadow shells, room first"},
    };
    for (int shells : {4, 8, 16, 128})
        rows.push_back({"shells " + std::to_string(shells), RowGroup::Sweep, Q::High,
                        [shells](T& t) {
                            t.fur.shells = shells;
                            t.fur.lod = false;
                        },
                        "high, no LOD, this many shells", shells == 128});
    for (int size : {512, 1024, 4096})
        rows.push_back({"shadow " + std::to_string(size), RowGroup::Sweep, Q::High,
                        [size](T& t) { t.shadow.size = size; }, "high with this shadow map size"});
    for (int shells : {1, 3, 8})
        rows.push_back({"shadow shells " + std::to_string(shells), RowGroup::Sweep, Q::High,
                        [shells](T& t) { t.fur.shadow_shells = shells; },
                        "high, this many fur shells in the shadow pass"});
    for (int pcf : {1, 5, 7})
        rows.push_back({"pcf " + std::to_string(pcf), RowGroup::Sweep, Q::High, [pcf](T& t) { t.shadow.pcf = pcf; },
                        "high with this PCF filter width"});
    // Fur look (issue 19): self-shadowing off, analytic (high itself) and
    // marched through the hairs (the reference marches 32 steps), and high
    // without any of the new fur shading, for its cost.
    for (int steps : {0, 4, 32})
        rows.push_back({"self-shadow " + (steps ? std::to_string(steps) + " steps" : std::string("off")),
                        RowGroup::Sweep, Q::High, [steps](T& t) { t.fur.self_shadow = steps; },
                        steps ? "high, self-shadow marched through the hair layout" : "high, fixed root occlusion",
                        steps > 0});
    rows.push_back({"high, old fur shading", RowGroup::Saving, Q::High,
                    [](T& t) {
                        t.fur.sky = false;
                        t.fur.hair_hue = 0;
                        t.fur.self_shadow = 0;
                        t.fur.rim = 0;
                    },
                    "no sky term, hair hue, self-shadow or rim: what the new fur shading costs and gives"});
    // Fins at silhouettes (Lengyel et al. 2001), meant to let fewer shells
    // look like more there: what they cost and give on high and low.
    for (Q q : {Q::High, Q::Low})
        rows.push_back({std::string(q == Q::High ? "high" : "low") + " + fins", RowGroup::Sweep, q,
                        [](T& t) { t.fur.fins = 1; }, "fins at the silhouettes (fur.fins=1)"});
    // The presets ray-march the coat through the same shells, lit once per
    // pixel (render/fur_march.h); these blend the shells one by one instead
    // (docs/fur.md, Ray march).
    for (Q q : {Q::High, Q::Low})
        rows.push_back({std::string(q == Q::High ? "high" : "low") + ", shells", RowGroup::Saving, q,
                        [](T& t) { t.fur.march = 0; }, "the coat as blended shells (fur.march=0): what the march saves"});
    rows.push_back({"high, march lit per sample", RowGroup::Saving, Q::High, [](T& t) { t.fur.march_pixel_light = false; },
                    "the march's hair lit at every sample (fur.march_pixel_light=0): what lighting it once per pixel saves"});
    rows.push_back({"high, march without skips", RowGroup::Saving, Q::High, [](T& t) { t.fur.march_skips = false; },
                    "the march computing the tremble off the beat and every clamp sphere (fur.march_skips=0): the same image"});
    rows.push_back({"high, march tremble by sin", RowGroup::Saving, Q::High,
                    [](T& t) { t.fur.march_fast_tremble = false; },
                    "the march's tremble with sin and cos (fur.march_fast_tremble=0): what the cheaper sines save on beats"});
    rows.push_back({"high, march hair lod per sample", RowGroup::Saving, Q::High,
                    [](T& t) { t.fur.march_screen_lod = false; },
                    "the march's hair mip level worked out per sample from the ray (fur.march_screen_lod=0): what the screen derivatives save"});
    const std::vector<BenchRowSpec> savings = {
        {"high, no LOD", RowGroup::Saving, Q::High, [](T& t) { t.fur.lod = false; }, "every tribble at 32 shells"},
        {"high as before", RowGroup::Saving, Q::High,
         [](T& t) {
             t.fur.lod_min_shells = 3;
             t.fur.lod_shells_per_pixel = 1;
         },
         "high before the fur-region yardstick: LOD 1 shell per pixel down to 3"},
        {"high, no culling", RowGroup::Saving, Q::High, [](T& t) { t.render.cull = false; },
         "tribbles outside the view drawn too"},
        {"high, 32 shadow shells", RowGroup::Saving, Q::High, [](T& t) { t.fur.shadow_shells = 32; },
         "the shadow pass at the full shell count"},
        {"high, whole shadow shells", RowGroup::Saving, Q::High, [](T& t) { t.fur.shadow_solid = 0; },
         "every fur shadow shell drawn whole with its hair test: no solid coat, no rims"},
        {"high, room first", RowGroup::Saving, Q::High, [](T& t) { t.render.cores_first = false; },
         "walls shaded before the cores hide them"},
        {"high, cores lit", RowGroup::Saving, Q::High, [](T& t) { t.render.core_coat = false; },
         "cores under the fur's solid shadow coat shaded with their lookup and direct light (no render.core_coat)"},
        {"high, floor lookup everywhere", RowGroup::Saving, Q::High, [](T& t) { t.render.floor_shadow_tiles = false; },
         "the floor's shadow lookup in every pixel, not only in the screen tiles a footprint reaches (no render.floor_shadow_tiles)"},
        {"high, floor footprints", RowGroup::Saving, Q::High, [](T& t) { t.render.floor_footprints = true; },
         "the floor's shadow lookup only inside the casters' footprints (a saving not taken)"},
        {"high, room shadow reach", RowGroup::Saving, Q::High, [](T& t) { t.render.room_shadow_reach = true; },
         "the room in half-metre patches, those no shadow reaches drawn without the lookup (a saving not taken)"},
        {"high, no shadows", RowGroup::Saving, Q::High, [](T& t) { t.shadow.enabled = false; },
         "what shadows cost and give"},
        {"high, no fur", RowGroup::Saving, Q::High, [](T& t) { t.fur.enabled = false; },
         "bare cores: what the fur costs and gives"},
        {"high, shells lit per fragment", RowGroup::Saving, Q::High,
         [](T& t) {
             t.fur.march = 0;
             t.fur.vertex_light = false;
         },
         "the shells' smooth light (Kajiya-Kay, sky, rim) at every fragment, as the reference lights them"},
        {"high, nearest hair mip", RowGroup::Saving, Q::High, [](T& t) { t.fur.hair_trilinear = false; },
         "the hair texture read from its nearest mip level (4 texels a fetch, not 8)"},
    };
    rows.insert(rows.end(), savings.begin(), savings.end());
    append_frame_cost_rows(&rows);
    // The shadow map's size rule pushed further (shadow.texels_per_pixel;
    // at the default of 5 a 256 px wide view and up keeps shadow.size, and
    // the kept walls never hit in the flight: both are measured apart).
    rows.push_back({"high, map 1.6 texels/px", RowGroup::Sweep, Q::High,
                    [](T& t) { t.shadow.texels_per_pixel = 1.6f; },
                    "the shadow map at 1.6 texels per pixel of the view's longer side (1024 at 640, 2048 at 1280)"});
    // Low's map is 512 (auto's below half scale too): what that saves and
    // costs against the 1024 it had.
    rows.push_back({"low, map 1024", RowGroup::Saving, Q::Low, [](T& t) { t.shadow.size = 1024; },
                    "low with the 1024 shadow map it had before 512"});
    rows.push_back({"low, whole shadow shells", RowGroup::Saving, Q::Low, [](T& t) { t.fur.shadow_solid = 0; },
                    "low's fur shadow shells drawn whole with their hair test: no solid coat, no rims"});
    // A candidate for high at 720p (docs/bench.md, after issue 15): at 1024
    // texels one tap blurs about as wide as the reference's 7 at 4096.
    rows.push_back({"high, map 1024 pcf 1", RowGroup::Sweep, Q::High,
                    [](T& t) {
                        t.shadow.size = 1024;
                        t.shadow.pcf = 1;
                    },
                    "high with a 1024 shadow map and one bilinear tap"});
    return rows;
}

bool row_tunables(const BenchRowSpec& row, const std::vector<std::string>& assignments, Tunables* out,
                  std::string* error, Tunables* preset) {
    Settings s;
    for (const std::string& a : assignments)
        if (!s.set_assignment(a, error)) return false;
    s.apply_quality(row.quality);
    if (preset) *preset = s.values();
    *out = s.values();
    if (row.change) row.change(*out);
    return true;
}

std::vector<std::pair<std::string, double>> tunable_differences(const Tunables& from, const Tunables& to) {
    std::vector<std::pair<std::string, double>> out;
    const Settings registry;
    for (const Settings::Entry& e : registry.entries())
        if (e.read(from) != e.read(to)) out.emplace_back(e.desc.name, e.read(to));
    return out;
}

} // namespace tribbles
