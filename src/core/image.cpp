#include "core/image.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>

namespace tribbles {

void flip_rows(Image& image) {
    const std::size_t row = std::size_t(image.width) * 4;
    for (int y = 0; y < image.height / 2; ++y)
        std::swap_ranges(&image.rgba[y * row], &image.rgba[(y + 1) * row], &image.rgba[(image.height - 1 - y) * row]);
}

namespace {

struct PngSink {
    std::FILE* file;
    bool ok;
};

extern "C" void write_to_sink(void* context, void* data, int size) {
    PngSink* sink = static_cast<PngSink*>(context);
    if (sink->ok && std::fwrite(data, 1, std::size_t(size), sink->file) != std::size_t(size)) sink->ok = false;
}

} // namespace

bool write_png(const std::string& path, const Image& image, std::string* error) {
    if (image.empty()) {
        *error = "cannot write an empty image to " + path;
        return false;
    }
    // Written to a temporary name and renamed, and removed when any write
    // fails (full disk, file-size limit), so no half PNG is ever left behind.
    // stbi_write_png itself ignores fwrite's result.
    const std::string tmp = path + ".tmp";
    PngSink sink{std::fopen(tmp.c_str(), "wb"), true};
    if (!sink.file) {
        *error = "cannot write " + path + ": " + std::strerror(errno);
        return false;
    }
    errno = 0;
    const bool encoded = stbi_write_png_to_func(write_to_sink, &sink, image.width, image.height, 4, image.rgba.data(),
                                                image.width * 4) != 0;
    const int write_errno = errno;
    const bool closed = std::fclose(sink.file) == 0;
    if (!encoded || !sink.ok || !closed || std::rename(tmp.c_str(), path.c_str()) != 0) {
        const int e = write_errno ? write_errno : errno ? errno : EIO;
        std::remove(tmp.c_str());
        *error = "cannot write " + path + ": " + std::strerror(e);
        return false;
    }
    return true;
}

bool read_png(const std::string& path, Image* image, std::string* error) {
    int w = 0, h = 0, channels = 0;
    unsigned char* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
    if (!data) {
        *error = "cannot read image " + path + ": " + (stbi_failure_reason() ? stbi_failure_reason() : "unknown error");
        return false;
    }
    image->width = w;
    image->height = h;
    image->rgba.assign(data, data + std::size_t(w) * h * 4);
    stbi_image_free(data);
    return true;
}

void make_opaque(Image& image) {
    for (std::size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
}

bool is_uniform(const Image& image) {
    if (image.rgba.size() < 4) return true;
    const std::uint32_t* p = reinterpret_cast<const std::uint32_t*>(image.rgba.data());
    const std::size_t n = image.rgba.size() / 4;
    return std::all_of(p, p + n, [&](std::uint32_t v) { return v == p[0]; });
}

} // namespace tribbles
