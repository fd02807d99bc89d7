#include "render/scaled_scene.h"

namespace tribbles {

bool draw_scene_scaled(Renderer& renderer, ScaledTarget& target, FrameView& view, float scale,
                       RenderCounters* counters) {
    const int width = view.width, height = view.height;
    int w = width, h = height;
    scaled_size(width, height, scale, &w, &h);
    if (w == width && h == height) {
        renderer.draw(view, counters);
        return false;
    }
    const bool overlay = view.overlay.visible;
    target.begin(w, h);
    view.width = w;
    view.height = h;
    view.overlay.visible = false;
    renderer.draw(view, counters);
    view.width = width;
    view.height = height;
    view.overlay.visible = overlay;
    target.resolve(width, height);
    return true;
}

} // namespace tribbles
