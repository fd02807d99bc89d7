// The adapter between the tweak panel and the tunables registry
// (demo/tunables.h): rows from Settings::entries(), changes through
// Settings::pin_value() and apply_quality().
#include "ui/tunable_view.h"

#include <cmath>
#include <cstring>

namespace tribbles {
namespace {

// First match wins; "" matches everything. shadow.size, the biases and the
// cache are re-read every frame (render/shadow_pass.h), pcf and enabled are
// compiled into the receivers' shaders; the fur pass, culling and the pass
// order take their settings when the renderer is built.
struct EffectRule {
    const char* prefix;
    TunableEffect effect;
};
constexpr EffectRule kEffectRules[] = {
    {"shadow.size", TunableEffect::Live},
    {"shadow.slope_bias", TunableEffect::Live},
    {"shadow.constant_bias", TunableEffect::Live},
    {"shadow.normal_bias", TunableEffect::Live},
    {"shadow.cache", TunableEffect::Live},
    {"render.scale", TunableEffect::Live}, // the app reads it every frame (so does auto)
    {"auto.fps", TunableEffect::Live},
    {"shadow.", TunableEffect::Renderer},
    {"fur.", TunableEffect::Renderer},
    {"cull.", TunableEffect::Renderer},
    {"render.", TunableEffect::Renderer},
    {"overlay.enabled", TunableEffect::Renderer}, // the app re-reads it with the renderer
    {"light.", TunableEffect::World},
    {"camera.", TunableEffect::World},
    {"", TunableEffect::Restart}, // physics world, music, gl.debug, overlay.headless, bench, auto's ladder
};

} // namespace

const char* tunable_effect_note(TunableEffect e) {
    switch (e) {
    case TunableEffect::Live: return "applies on the next frame";
    case TunableEffect::Renderer: return "applies when you let go: the renderer is rebuilt (shaders recompile)";
    case TunableEffect::World: return "applies at once (light path / camera)";
    case TunableEffect::Restart: return "read at start-up only: use --set NAME=VALUE and restart";
    }
    return "";
}

TunableEffect tunable_effect(const std::string& name) {
    for (const EffectRule& r : kEffectRules)
        if (name.compare(0, std::strlen(r.prefix), r.prefix) == 0) return r.effect;
    return TunableEffect::Restart;
}

TunableView::TunableView(Settings* settings) : settings_(settings) {
    for (const Settings::Entry& e : settings_->entries()) {
        const std::string name = e.desc.name;
        rows_.push_back({name, name.substr(0, name.find('.')), e.desc.kind, e.desc.min, e.desc.max, settings_->value(e), 0,
                         e.desc.help, tunable_effect(name)});
    }
    refresh();
}

void TunableView::refresh() {
    const std::vector<Settings::Entry>& entries = settings_->entries();
    const int q = int(settings_->quality());
    for (std::size_t i = 0; i < rows_.size() && i < entries.size(); ++i) {
        rows_[i].value = settings_->value(entries[i]);
        rows_[i].preset = entries[i].desc.by_quality[q];
    }
}

TunableEffect TunableView::set(int i, double value) {
    TunableRow& row = rows_[std::size_t(i)];
    const double before = row.value;
    settings_->pin_value(row.name, value); // it holds while auto steps the preset
    refresh();
    if (row.value == before) return TunableEffect::Live;
    if (row.effect == TunableEffect::Renderer) pending_.renderer = true;
    if (row.effect == TunableEffect::World) pending_.world = true;
    return row.effect;
}

Quality TunableView::quality() const { return settings_->quality(); }

void TunableView::set_quality(Quality q) {
    settings_->apply_quality(q);
    for (const Settings::Entry& e : settings_->entries())
        settings_->override_value(e, e.desc.by_quality[int(q)]); // --set ones too
    refresh();
    pending_ = {true, true};
}

TunableView::Pending TunableView::take_pending() {
    const Pending p = pending_;
    pending_ = {};
    return p;
}

} // namespace tribbles
