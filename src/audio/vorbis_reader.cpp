#include "audio/vorbis_reader.h"

#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

// Debian builds stb_vorbis into libstb.so; only its declarations are wanted here.
#define STB_VORBIS_HEADER_ONLY
#include <stb_vorbis.h>

namespace tribbles::audio {

VorbisReader::~VorbisReader() { close(); }

void VorbisReader::close() {
    if (decoder_) stb_vorbis_close(decoder_);
    decoder_ = nullptr;
    if (mapped_) ::munmap(mapped_, mapped_size_);
    mapped_ = nullptr;
    mapped_size_ = released_ = 0;
}

// The checked file mapped read-only: stb_vorbis then reads bytes from memory
// instead of calling fgetc for each (a tenth of the decoding time). The
// mapping is backed by the file, so it costs page cache, not heap. Null
// where the file cannot be mapped (then it is decoded through the FILE).
void* VorbisReader::map_file(std::FILE* file) {
    struct stat st;
    if (::fstat(fileno(file), &st) != 0 || st.st_size <= 0 || st.st_size > 0x7fffffff) return nullptr;
    void* p = ::mmap(nullptr, std::size_t(st.st_size), PROT_READ, MAP_PRIVATE, fileno(file), 0);
    if (p == MAP_FAILED) return nullptr;
    ::madvise(p, std::size_t(st.st_size), MADV_SEQUENTIAL);
    mapped_size_ = std::size_t(st.st_size);
    return p;
}

bool VorbisReader::open(const std::string& path, std::string* error) {
    close();
    error_.clear();
    path_ = path;
    std::FILE* file = open_ogg_vorbis_file(path, &info_, error);
    if (!file) return false;
    int code = 0;
    if ((mapped_ = map_file(file))) {
        std::fclose(file);
        decoder_ = stb_vorbis_open_memory(static_cast<const unsigned char*>(mapped_), int(mapped_size_), &code, nullptr);
    } else {
        decoder_ = stb_vorbis_open_file(file, /*close_handle_on_close=*/1, &code, nullptr);
        if (!decoder_) std::fclose(file);
    }
    if (!decoder_) {
        close();
        *error = path + ": the Vorbis decoder refused it (stb_vorbis error " + std::to_string(code) + ")";
        return false;
    }
    return true;
}

void VorbisReader::note_error() {
    const int code = stb_vorbis_get_error(decoder_);
    // At the end of the data stb_vorbis reports an unexpected end of file;
    // everything else means the audio packets are damaged.
    if (code != VORBIS__no_error && code != VORBIS_unexpected_eof && error_.empty())
        error_ = path_ + ": damaged audio data (stb_vorbis error " + std::to_string(code) + ")";
}

// Pages of the mapping behind the decoder's position are given back once a
// chunk of them is read, so the file's pages held stay about one chunk,
// however long the track (a page read again, after a rewind, comes back
// from the file).
void VorbisReader::release_read_pages() {
    constexpr std::size_t kChunk = std::size_t(1) << 20;
    if (!mapped_) return;
    const std::size_t offset = std::size_t(stb_vorbis_get_file_offset(decoder_));
    const std::size_t page = std::size_t(::sysconf(_SC_PAGESIZE));
    const std::size_t end = offset / page * page;
    if (end < released_ + kChunk) return;
    ::madvise(static_cast<char*>(mapped_) + released_, end - released_, MADV_DONTNEED);
    released_ = end;
}

int VorbisReader::read_planar(float*** channels) {
    if (!decoder_) return 0;
    int file_channels = 0;
    const int n = stb_vorbis_get_frame_float(decoder_, &file_channels, channels);
    if (n <= 0) note_error();
    release_read_pages();
    return n > 0 ? n : 0;
}

int VorbisReader::read_s16(std::int16_t* out, int out_channels, int max_frames) {
    if (!decoder_) return 0;
    const int n = stb_vorbis_get_samples_short_interleaved(decoder_, out_channels, out, max_frames * out_channels);
    if (n <= 0) note_error();
    release_read_pages();
    return n > 0 ? n : 0;
}

bool VorbisReader::rewind() {
    released_ = 0;
    return decoder_ && stb_vorbis_seek_start(decoder_) != 0;
}

} // namespace tribbles::audio
