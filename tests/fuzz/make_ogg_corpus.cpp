// Writes the seed corpus of fuzz_ogg from the default track: its headers with
// the first few audio pages (small, so the fuzzer runs fast), and the same
// with each header damaged the ways the guard must catch.
//   make_ogg_corpus TRACK.ogg OUT_DIR
#include <cstdio>
#include <string>

#include "ogg_craft.h"

using namespace tribbles::testing;

int main(int argc, char** argv) {
    if (argc != 3) return 2;
    const Bytes track = read_bytes(argv[1]);
    const std::string dir = argv[2];
    const OggParts parts = split(track);
    bool ok = write_bytes(dir + "/headers_and_4_pages.ogg", assemble(parts, 4));
    ok &= write_bytes(dir + "/headers_only.ogg", assemble(parts, 0));
    OggParts comment = parts;
    if (comment.comment.size() > 11) comment.comment[7] = 0xff; // vendor length far past the packet
    ok &= write_bytes(dir + "/comment_vendor_length.ogg", assemble(comment, 2));
    OggParts ident = parts;
    if (ident.ident.size() > 28) ident.ident[28] = 0xff; // absurd block sizes
    ok &= write_bytes(dir + "/ident_block_sizes.ogg", assemble(ident, 2));
    return ok ? 0 : 1;
}
