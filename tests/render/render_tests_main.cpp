// render_tests' main: GoogleTest's, plus --update-goldens, which makes
// matches_golden() rewrite tests/golden/*.png. Only the update-goldens target
// passes it, so no environment of a test run can rewrite a golden.
#include <cstring>

#include <gtest/gtest.h>

#include "render_harness.h"

int main(int argc, char** argv) {
    ::testing::InitGoogleTest(&argc, argv);
    for (int i = 1; i < argc; ++i)
        if (std::strcmp(argv[i], "--update-goldens") == 0) tribbles::test::set_update_goldens(true);
    return RUN_ALL_TESTS();
}
