#include "core/ssim.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace tribbles {
namespace {

std::vector<double> luma(const Image& img) {
    std::vector<double> y(std::size_t(img.width) * img.height);
    for (std::size_t i = 0; i < y.size(); ++i) {
        const std::uint8_t* p = &img.rgba[i * 4];
        y[i] = 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
    }
    return y;
}

std::vector<double> gaussian(int size, double sigma) {
    std::vector<double> w(static_cast<std::size_t>(size));
    double sum = 0;
    for (int i = 0; i < size; ++i) {
        const double x = i - (size - 1) / 2.0;
        sum += w[std::size_t(i)] = std::exp(-x * x / (2 * sigma * sigma));
    }
    for (double& v : w) v /= sum;
    return w;
}

// Separable 'valid' filtering: out is (w - k + 1) x (h - k + 1).
std::vector<double> filter(const std::vector<double>& in, int w, int h, const std::vector<double>& k) {
    const int n = int(k.size()), ow = w - n + 1, oh = h - n + 1;
    std::vector<double> rows(std::size_t(ow) * h), out(std::size_t(ow) * oh);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < ow; ++x) {
            double s = 0;
            for (int i = 0; i < n; ++i) s += k[std::size_t(i)] * in[std::size_t(y) * w + x + i];
            rows[std::size_t(y) * ow + x] = s;
        }
    for (int y = 0; y < oh; ++y)
        for (int x = 0; x < ow; ++x) {
            double s = 0;
            for (int i = 0; i < n; ++i) s += k[std::size_t(i)] * rows[std::size_t(y + i) * ow + x];
            out[std::size_t(y) * ow + x] = s;
        }
    return out;
}

} // namespace

SsimMap ssim_map(const Image& a, const Image& b) {
    SsimMap map;
    const int w = a.width, h = a.height;
    if (w <= 0 || h <= 0) return map;
    int size = std::min({11, w, h});
    if (size % 2 == 0) --size;
    const std::vector<double> k = gaussian(size, 1.5 * size / 11.0);
    const std::vector<double> x = luma(a), y = luma(b);
    std::vector<double> xx(x.size()), yy(x.size()), xy(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        xx[i] = x[i] * x[i];
        yy[i] = y[i] * y[i];
        xy[i] = x[i] * y[i];
    }
    const std::vector<double> mx = filter(x, w, h, k), my = filter(y, w, h, k), sxx = filter(xx, w, h, k),
                              syy = filter(yy, w, h, k), sxy = filter(xy, w, h, k);
    const double c1 = (0.01 * 255) * (0.01 * 255), c2 = (0.03 * 255) * (0.03 * 255);
    map.width = w - size + 1;
    map.height = h - size + 1;
    map.offset = size / 2;
    map.windows.resize(mx.size());
    for (std::size_t i = 0; i < mx.size(); ++i) {
        const double vx = sxx[i] - mx[i] * mx[i], vy = syy[i] - my[i] * my[i], cxy = sxy[i] - mx[i] * my[i];
        map.windows[i] =
            ((2 * mx[i] * my[i] + c1) * (2 * cxy + c2)) / ((mx[i] * mx[i] + my[i] * my[i] + c1) * (vx + vy + c2));
    }
    return map;
}

double SsimMap::at_pixel(int x, int y) const {
    const int wx = std::clamp(x - offset, 0, width - 1), wy = std::clamp(y - offset, 0, height - 1);
    return windows[std::size_t(wy) * std::size_t(width) + std::size_t(wx)];
}

double SsimMap::mean() const {
    double sum = 0;
    for (double v : windows) sum += v;
    return windows.empty() ? 1.0 : sum / double(windows.size());
}

double ssim(const Image& a, const Image& b) { return ssim_map(a, b).mean(); }

} // namespace tribbles
