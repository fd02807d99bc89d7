// The overlay's tribble count is the --tribbles one, not the world's bodies:
// the scripted special tribble is a body but not one of the --tribbles (the
// overlay once said "tribbles: 25" for the default 24).
#include <gtest/gtest.h>

#include <string>

#include "app/overlay_figures.h"
#include "render/overlay_layout.h"

using namespace tribbles;

namespace {

// The overlay of a world with `tribbles` and these settings, after one frame.
OverlayView overlay_of(int tribbles, const char* assignment, int* bodies) {
    Settings s;
    std::string error;
    if (assignment) {
        EXPECT_TRUE(s.set_assignment(assignment, &error)) << error;
    }
    DemoWorldDesc desc;
    desc.tribbles = tribbles;
    DemoWorld world(desc);
    EXPECT_TRUE(world.init(s.values(), &error)) << error;
    FrameView view;
    world.update(1.0 / 60, InputFrame{}, 320, 180, &view);
    *bodies = int(view.bodies.size());
    OverlayView o;
    fill_overlay_world(world, &o);
    return o;
}

std::string status_of(const OverlayView& o) {
    char text[256];
    format_status(o, text, sizeof text);
    return text;
}

} // namespace

TEST(OverlayFigures, CountsTheTribblesNotTheSpecialOne) {
    int bodies = 0;
    const OverlayView o = overlay_of(24, nullptr, &bodies);
    EXPECT_EQ(bodies, 25) << "the default world should hold 24 tribbles and the special one";
    EXPECT_EQ(o.tribbles, 24);
    EXPECT_NE(status_of(o).find("tribbles: 24\n"), std::string::npos) << status_of(o);
    EXPECT_STREQ(o.camera_mode, "free");
    EXPECT_EQ(o.follow_target, -1);
}

TEST(OverlayFigures, CountsWhatTribblesAsksWithOrWithoutTheSpecialOne) {
    int bodies = 0;
    EXPECT_EQ(overlay_of(0, nullptr, &bodies).tribbles, 0);
    EXPECT_EQ(bodies, 1);
    EXPECT_EQ(overlay_of(7, "physics.scripted=0", &bodies).tribbles, 7);
    EXPECT_EQ(bodies, 7);
}
