#include "ogg_encoder.h"

#include <vector>

#include <vorbis/vorbisenc.h>

namespace tribbles::tools {
namespace {

constexpr int kSerial = 0x74726962; // "trib"
constexpr int kBlock = 1024;

} // namespace

struct OggWriter::State {
    std::FILE* out = nullptr;
    vorbis_info vi;
    vorbis_comment vc;
    vorbis_dsp_state vd;
    vorbis_block vb;
    ogg_stream_state os;
    int channels = 0;
    bool ok = true;
};

OggWriter::OggWriter() = default;

OggWriter::~OggWriter() {
    std::string ignored;
    if (s_) finish(&ignored);
}

bool OggWriter::drain(bool flush) {
    State& s = *s_;
    while (vorbis_analysis_blockout(&s.vd, &s.vb) == 1) {
        vorbis_analysis(&s.vb, nullptr);
        vorbis_bitrate_addblock(&s.vb);
        ogg_packet packet;
        while (vorbis_bitrate_flushpacket(&s.vd, &packet)) ogg_stream_packetin(&s.os, &packet);
    }
    ogg_page page;
    while (flush ? ogg_stream_flush(&s.os, &page) : ogg_stream_pageout(&s.os, &page))
        s.ok = s.ok && std::fwrite(page.header, 1, std::size_t(page.header_len), s.out) == std::size_t(page.header_len) &&
               std::fwrite(page.body, 1, std::size_t(page.body_len), s.out) == std::size_t(page.body_len);
    return s.ok;
}

bool OggWriter::open(const std::string& path, int sample_rate, int channels, float quality, const std::string& title,
                     const std::string& artist, std::string* error) {
    std::string ignored;
    if (s_) finish(&ignored);
    path_ = path;
    std::FILE* out = std::fopen(path.c_str(), "wb");
    if (!out) {
        *error = "cannot write " + path;
        return false;
    }
    s_ = std::make_unique<State>();
    State& s = *s_;
    s.out = out;
    s.channels = channels;
    vorbis_info_init(&s.vi);
    if (vorbis_encode_init_vbr(&s.vi, channels, sample_rate, quality) != 0) {
        vorbis_info_clear(&s.vi);
        std::fclose(out);
        s_.reset();
        *error = "libvorbisenc refused the format";
        return false;
    }
    vorbis_comment_init(&s.vc);
    vorbis_comment_add_tag(&s.vc, "TITLE", title.c_str());
    vorbis_comment_add_tag(&s.vc, "ARTIST", artist.c_str());
    vorbis_analysis_init(&s.vd, &s.vi);
    vorbis_block_init(&s.vd, &s.vb);
    ogg_stream_init(&s.os, kSerial);
    ogg_packet header, comments, codebooks;
    vorbis_analysis_headerout(&s.vd, &s.vc, &header, &comments, &codebooks);
    ogg_stream_packetin(&s.os, &header);
    ogg_stream_packetin(&s.os, &comments);
    ogg_stream_packetin(&s.os, &codebooks);
    return drain(true); // the audio starts on a page of its own
}

bool OggWriter::write(const float* const* planar, int frames) {
    if (!s_ || frames <= 0) return s_ && s_->ok;
    float** buffer = vorbis_analysis_buffer(&s_->vd, frames);
    for (int c = 0; c < s_->channels; ++c)
        for (int i = 0; i < frames; ++i) buffer[c][i] = planar[c][i];
    vorbis_analysis_wrote(&s_->vd, frames);
    return drain(false);
}

bool OggWriter::finish(std::string* error) {
    if (!s_) return false;
    State& s = *s_;
    vorbis_analysis_wrote(&s.vd, 0); // end of stream
    drain(true);
    ogg_stream_clear(&s.os);
    vorbis_block_clear(&s.vb);
    vorbis_dsp_clear(&s.vd);
    vorbis_comment_clear(&s.vc);
    vorbis_info_clear(&s.vi);
    const bool ok = std::fclose(s.out) == 0 && s.ok;
    s_.reset();
    if (!ok) *error = "writing " + path_ + " failed";
    return ok;
}

bool encode_ogg(synth::TrackSynth& synth, const std::string& path, float quality, const std::string& title,
                std::string* error) {
    OggWriter writer;
    const int channels = synth.channels();
    if (!writer.open(path, synth.sample_rate(), channels, quality, title, "tribbles music generator", error)) return false;
    std::vector<float> pcm(std::size_t(kBlock * channels)), planes(std::size_t(kBlock * channels));
    std::vector<const float*> planar(std::size_t(channels), nullptr);
    for (int c = 0; c < channels; ++c) planar[std::size_t(c)] = planes.data() + std::size_t(c * kBlock);
    bool ok = true;
    while (const int n = synth.render(pcm.data(), kBlock)) {
        for (int i = 0; i < n; ++i)
            for (int c = 0; c < channels; ++c) planes[std::size_t(c * kBlock + i)] = pcm[std::size_t(i * channels + c)];
        ok = ok && writer.write(planar.data(), n);
    }
    return writer.finish(error) && ok;
}

} // namespace tribbles::tools
