// Writes one damaged OGG file of every kind the demo must survive into a
// folder, made from the default track: empty, random bytes, truncated,
// corrupted, absurd header values, a CVE-style comment header (valid page
// checksums, so only the Vorbis header checks can catch the last two).
// Usage: make_bad_music TRACK.ogg OUT_DIR
#include <sys/stat.h>

#include <cstdio>
#include <string>

#include "core/rng.h"
#include "ogg_craft.h"

using namespace tribbles::testing;

int main(int argc, char** argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: make_bad_music TRACK.ogg OUT_DIR\n");
        return 2;
    }
    const Bytes track = read_bytes(argv[1]);
    const std::string dir = argv[2];
    ::mkdir(dir.c_str(), 0755);
    ::mkdir((dir + "/a_directory.ogg").c_str(), 0755);
    if (track.size() < 100000) {
        std::fprintf(stderr, "cannot read %s\n", argv[1]);
        return 1;
    }
    bool ok = write_bytes(dir + "/empty.ogg", {});
    tribbles::Rng rng(99);
    Bytes noise(40000);
    for (auto& b : noise) b = std::uint8_t(rng.below(256));
    ok &= write_bytes(dir + "/random.ogg", noise);
    ok &= write_bytes(dir + "/truncated.ogg", Bytes(track.begin(), track.begin() + std::ptrdiff_t(track.size() / 2)));
    Bytes corrupted = track;
    corrupted[corrupted.size() / 3] ^= 0x5A;
    ok &= write_bytes(dir + "/corrupted.ogg", corrupted);
    OggParts absurd = split(track);
    absurd.ident[11] = 0; // zero channels
    ok &= write_bytes(dir + "/absurd_header.ogg", assemble(absurd, 40));
    OggParts crafted = split(track);
    put32(crafted.comment, 7, 0xFFFFFFFFu); // vendor length -1: CVE-2023-45675
    ok &= write_bytes(dir + "/crafted_comment.ogg", assemble(crafted, 40));
    if (!ok) {
        std::fprintf(stderr, "cannot write into %s\n", dir.c_str());
        return 1;
    }
    return 0;
}
