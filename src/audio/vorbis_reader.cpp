#include "audio/vorbis_reader.h"

#include <algorithm>

#include "audio/decode/pcm_s16.h"

namespace tribbles::audio {

VorbisReader::VorbisReader() = default;
VorbisReader::~VorbisReader() = default;

void VorbisReader::close() {
    decoder_.reset();
    pending_frames_ = pending_at_ = 0;
}

bool VorbisReader::open(const std::string& path, std::string* error, VorbisDecoderKind kind) {
    close();
    path_ = path;
    std::FILE* file = open_ogg_vorbis_file(path, &info_, error);
    if (!file) return false;
    decoder_ = open_vorbis_decoder(file, info_, path, kind, error);
    return decoder_ != nullptr;
}

const std::string& VorbisReader::error() const {
    static const std::string none;
    return decoder_ ? decoder_->error() : none;
}

int VorbisReader::read_planar(float*** channels) { return decoder_ ? decoder_->next_block(channels) : 0; }

int VorbisReader::read_s16(std::int16_t* out, int out_channels, int max_frames) {
    int written = 0;
    while (written < max_frames) {
        if (pending_at_ == pending_frames_) {
            pending_frames_ = read_planar(&pending_);
            pending_at_ = 0;
            if (pending_frames_ == 0) break;
        }
        const int n = std::min(max_frames - written, pending_frames_ - pending_at_);
        mix_to_s16(pending_, channels(), pending_at_, n, out + std::size_t(written) * std::size_t(out_channels), out_channels);
        pending_at_ += n;
        written += n;
    }
    return written;
}

bool VorbisReader::rewind() {
    pending_frames_ = pending_at_ = 0;
    return decoder_ && decoder_->restart();
}

} // namespace tribbles::audio
