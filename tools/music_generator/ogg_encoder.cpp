#include "ogg_encoder.h"

#include <cstdio>
#include <vector>

#include <vorbis/vorbisenc.h>

namespace tribbles::tools {
namespace {

constexpr int kSerial = 0x74726962; // "trib"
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

bool encode_ogg(synth::TrackSynth& synth, const std::string& path, float quality, const std::string& title,
                std::string* error) {
    std::FILE* out = std::fopen(path.c_str(), "wb");
    if (!out) {
        *error = "cannot write " + path;
        return false;
    }
    const int channels = synth.channels();
    vorbis_info vi;
    vorbis_info_init(&vi);
    if (vorbis_encode_init_vbr(&vi, channels, synth.sample_rate(), quality) != 0) {
        std::fclose(out);
        *error = "libvorbisenc refused the format";
        return false;
    }
    vorbis_comment vc;
    vorbis_comment_init(&vc);
    vorbis_comment_add_tag(&vc, "TITLE", title.c_str());
    vorbis_comment_add_tag(&vc, "ARTIST", "tribbles music generator");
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

    std::vector<float> pcm(std::size_t(kBlock * channels));
    for (bool done = false; ok && !done;) {
        const int n = synth.render(pcm.data(), kBlock);
        if (n == 0) {
            vorbis_analysis_wrote(&vd, 0); // end of stream
            done = true;
        } else {
            float** buffer = vorbis_analysis_buffer(&vd, n);
            for (int i = 0; i < n; ++i)
                for (int c = 0; c < channels; ++c) buffer[c][i] = pcm[std::size_t(i * channels + c)];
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
    if (!ok) *error = "writing " + path + " failed";
    return ok;
}

} // namespace tribbles::tools
