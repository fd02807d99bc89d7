// An 8-bit RGBA image in memory, top row first, and its PNG file form
// (stb_image_write / stb_image from Debian's libstb).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace tribbles {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba; // width * height * 4, row 0 at the top

    Image() = default;
    Image(int w, int h) : width(w), height(h), rgba(std::size_t(w) * h * 4, 0) {}
    std::uint8_t* pixel(int x, int y) { return &rgba[(std::size_t(y) * width + x) * 4]; }
    const std::uint8_t* pixel(int x, int y) const { return &rgba[(std::size_t(y) * width + x) * 4]; }
    bool empty() const { return rgba.empty(); }
};

// OpenGL returns rows bottom-up; this turns them top-down (in place).
void flip_rows(Image& image);

bool write_png(const std::string& path, const Image& image, std::string* error);
bool read_png(const std::string& path, Image* image, std::string* error);

// Sets every alpha to 255: a screenshot is opaque whatever the framebuffer's
// alpha channel holds.
void make_opaque(Image& image);

// True when every pixel has the same colour (a blank frame).
bool is_uniform(const Image& image);

} // namespace tribbles
