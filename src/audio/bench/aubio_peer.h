// aubio (Debian's aubio-tools), the beat tracker the benchmarks compare
// against: `aubio beat FILE` on the same audio file (WAV, or OGG through
// aubio's libav reader), its beat times in seconds.
#pragma once
#include <string>
#include <vector>

namespace tribbles::audio {

bool have_aubio(); // `aubio` on PATH
std::vector<double> aubio_beats(const std::string& path);

} // namespace tribbles::audio
