// libFuzzer target: an OGG file from outside, through the header guard,
// the decoder and the beat analysis, exactly as `--beats` and the demo read
// it, then once more through stb_vorbis (the decoder of builds without
// FFmpeg). Debian's stb_vorbis is unpatched for CVE-2023-45675..45682, so
// this runs the guard and the decoders together: whatever the guard lets
// through must decode without a crash, a hang or undefined behaviour.
#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "audio/ogg/ogg_guard.h"
#include "audio/track_analysis.h"
#include "audio/vorbis_reader.h"

namespace {

// Almost every mutation breaks a page checksum, which the guard refuses at
// once; rewriting the checksums lets mutations reach the Vorbis header checks
// and the decoder behind them (the guard's CRC check has its own unit tests).
void fix_page_checksums(std::vector<std::uint8_t>& b) {
    std::size_t at = 0;
    while (at + 27 <= b.size() && std::memcmp(&b[at], "OggS", 4) == 0) {
        const std::size_t segments = b[at + 26];
        if (at + 27 + segments > b.size()) return;
        std::size_t length = 27 + segments;
        for (std::size_t i = 0; i < segments; ++i) length += b[at + 27 + i];
        if (at + length > b.size()) return;
        std::memset(&b[at + 22], 0, 4);
        const std::uint32_t crc = tribbles::audio::ogg_crc(0, &b[at], length);
        for (int i = 0; i < 4; ++i) b[at + 22 + std::size_t(i)] = std::uint8_t(crc >> (8 * i));
        at += length;
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const int fd = memfd_create("fuzz_ogg", 0);
    if (fd < 0) return 0;
    std::vector<std::uint8_t> bytes(data, data + size);
    fix_page_checksums(bytes);
    if (ftruncate(fd, 0) != 0 || pwrite(fd, bytes.data(), size, 0) != ssize_t(size)) return 0;
    const std::string path = "/proc/self/fd/" + std::to_string(fd);
    tribbles::audio::BeatTrack track;
    tribbles::audio::AnalysisReport report;
    std::string error;
    if (!tribbles::audio::analyze_file(path, &track, &report, &error) &&
        (error.empty() || error.find('\n') != std::string::npos))
        __builtin_trap(); // a refusal is one clear line
    tribbles::audio::VorbisReader reader;
    if (reader.open(path, &error, tribbles::audio::VorbisDecoderKind::stb_vorbis)) {
        float** block = nullptr;
        while (reader.read_planar(&block) > 0) {
        }
    }
    return 0;
}
