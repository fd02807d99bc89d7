// tribbles-music-gen: renders the demo's own track (src/audio/synth/
// default_track.cpp) and encodes it to Ogg Vorbis with libvorbisenc, with
// its true beat times beside it. Deterministic: the same build writes the
// same bytes. Usage: tribbles-music-gen OUT_PREFIX  (writes OUT_PREFIX.ogg
// and OUT_PREFIX.beats.txt)
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include <vorbis/vorbisenc.h>

#include "audio/synth/default_track.h"

using namespace tribbles;

namespace {

constexpr float kQuality = 0.4f; // ~128 kbit/s: transparent enough for a demo, ~1.5 MB
constexpr int kSerial = 0x74726962; // "trib": a fixed stream serial keeps the file reproducible
constexpr int kBlock = 1024;

bool write_pages(ogg_stream_state* os, std::FILE* out, bool flush) {
    ogg_page page;
    while (flush ? ogg_stream_flush(os, &page) : ogg_stream_pageout(os, &page)) {
        if (std::fwrite(page.header, 1, std::size_t(page.header_len), out) != std::size_t(page.header_len) ||
            std::fwrite(page.body, 1, std::size_t(page.body_len), out) != std::size_t(page.body_len))
            return false;
    }
    return true;
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s OUT_PREFIX   (writes OUT_PREFIX.ogg and OUT_PREFIX.beats.txt)\n", argv[0]);
        return 2;
    }
    const std::string prefix = argv[1];
    const synth::TrackSpec spec = synth::default_track();
    synth::TrackSynth synth(spec);

    std::FILE* out = std::fopen((prefix + ".ogg").c_str(), "wb");
    if (!out) {
        std::fprintf(stderr, "cannot write %s.ogg\n", prefix.c_str());
        return 1;
    }
    vorbis_info vi;
    vorbis_info_init(&vi);
    if (vorbis_encode_init_vbr(&vi, spec.channels, spec.sample_rate, kQuality) != 0) {
        std::fprintf(stderr, "libvorbisenc refused the format\n");
        return 1;
    }
    vorbis_comment vc;
    vorbis_comment_init(&vc);
    vorbis_comment_add_tag(&vc, "TITLE", "Tribble Groove");
    vorbis_comment_add_tag(&vc, "ARTIST", "tribbles music generator");
    vorbis_comment_add_tag(&vc, "BPM", "112");
    vorbis_dsp_state vd;
    vorbis_block vb;
    vorbis_analysis_init(&vd, &vi);
    vorbis_block_init(&vd, &vb);
    ogg_stream_state os;
    ogg_stream_init(&os, kSerial);
    ogg_packet header, comments, codebooks;
    vorbis_analysis_headerout(&vd, &vc, &header, &comments, &codebooks);
    ogg_stream_packetin(&os, &header);
    ogg_stream_packetin(&os, &comments);
    ogg_stream_packetin(&os, &codebooks);
    bool ok = write_pages(&os, out, true); // the audio starts on a page of its own

    std::vector<float> pcm(std::size_t(kBlock * spec.channels));
    for (bool done = false; ok && !done;) {
        const int n = synth.render(pcm.data(), kBlock);
        if (n == 0) {
            vorbis_analysis_wrote(&vd, 0); // end of stream
            done = true;
        } else {
            float** buffer = vorbis_analysis_buffer(&vd, n);
            for (int i = 0; i < n; ++i)
                for (int c = 0; c < spec.channels; ++c) buffer[c][i] = pcm[std::size_t(i * spec.channels + c)];
            vorbis_analysis_wrote(&vd, n);
        }
        while (vorbis_analysis_blockout(&vd, &vb) == 1) {
            vorbis_analysis(&vb, nullptr);
            vorbis_bitrate_addblock(&vb);
            ogg_packet packet;
            while (vorbis_bitrate_flushpacket(&vd, &packet)) {
                ogg_stream_packetin(&os, &packet);
                ok = ok && write_pages(&os, out, false);
            }
        }
    }
    ok = ok && write_pages(&os, out, true);
    ogg_stream_clear(&os);
    vorbis_block_clear(&vb);
    vorbis_dsp_clear(&vd);
    vorbis_comment_clear(&vc);
    vorbis_info_clear(&vi);
    ok = std::fclose(out) == 0 && ok;

    std::FILE* beats = std::fopen((prefix + ".beats.txt").c_str(), "w");
    if (!beats) ok = false;
    else {
        for (double t : synth.beats()) std::fprintf(beats, "%.4f\n", t);
        ok = std::fclose(beats) == 0 && ok;
    }
    if (!ok) {
        std::fprintf(stderr, "writing %s.ogg / .beats.txt failed\n", prefix.c_str());
        return 1;
    }
    std::printf("wrote %s.ogg (%.1f s, %zu beats at %.0f BPM) and %s.beats.txt\n", prefix.c_str(), synth.duration_s(),
                synth.beats().size(), spec.bpm, prefix.c_str());
    return 0;
}
