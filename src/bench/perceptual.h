// A perceptual score from a maintained tool instead of one written here:
// Debian's `butteraugli` command (Google's Butteraugli; the package of the
// same name), run on saved PNG pairs. It prints one number per pair, the
// image's worst local difference in its own units: below 1 is "good, no
// visible difference", above 2 a visible one (its documentation). The
// benchmark runs it on a subset of the frames of the preset rows.
#pragma once
#include <string>

namespace tribbles {

// The command, when it is on the PATH.
bool butteraugli_available();

// The score of one pair (equal sizes); false with one line in *error when the
// tool fails or prints no number.
bool butteraugli_score(const std::string& reference_png, const std::string& image_png, double* score,
                       std::string* error);

} // namespace tribbles
