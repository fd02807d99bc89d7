#include "bench/plot.h"

#include <stb_easy_font.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace tribbles {
namespace {

struct Rgb {
    std::uint8_t r, g, b;
};
const Rgb kBackground{250, 250, 248}, kAxis{60, 60, 60}, kGrid{225, 225, 222}, kPoint{70, 110, 180},
    kFront{215, 80, 40}, kText{30, 30, 30};

class Canvas {
public:
    explicit Canvas(Image* img) : img_(img) {}
    void pixel(int x, int y, Rgb c) {
        if (x < 0 || y < 0 || x >= img_->width || y >= img_->height) return;
        std::uint8_t* p = img_->pixel(x, y);
        p[0] = c.r, p[1] = c.g, p[2] = c.b, p[3] = 255;
    }
    void rect(int x0, int y0, int x1, int y1, Rgb c) {
        for (int y = std::min(y0, y1); y <= std::max(y0, y1); ++y)
            for (int x = std::min(x0, x1); x <= std::max(x0, x1); ++x) pixel(x, y, c);
    }
    void line(double x0, double y0, double x1, double y1, int width, Rgb c) {
        const int steps = int(std::ceil(std::max(std::fabs(x1 - x0), std::fabs(y1 - y0)))) + 1;
        for (int i = 0; i <= steps; ++i) {
            const double t = double(i) / steps;
            const int x = int(std::lround(x0 + (x1 - x0) * t)), y = int(std::lround(y0 + (y1 - y0) * t));
            rect(x - width / 2, y - width / 2, x + (width - 1) / 2, y + (width - 1) / 2, c);
        }
    }
    void disc(double cx, double cy, double r, Rgb c) {
        for (int y = int(cy - r); y <= int(cy + r) + 1; ++y)
            for (int x = int(cx - r); x <= int(cx + r) + 1; ++x)
                if ((x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r) pixel(x, y, c);
    }
    // stb_easy_font emits axis-aligned quads (4 vertices of 16 bytes each).
    void text(int x, int y, const std::string& s, int scale, Rgb c) {
        static char buffer[99999];
        const int quads = stb_easy_font_print(0, 0, const_cast<char*>(s.c_str()), nullptr, buffer, sizeof buffer);
        for (int q = 0; q < quads; ++q) {
            const float* v = reinterpret_cast<const float*>(buffer + q * 64);
            rect(x + int(v[0] * scale), y + int(v[1] * scale), x + int(v[8] * scale) - 1, y + int(v[9] * scale) - 1, c);
        }
    }
    static int text_width(const std::string& s, int scale) {
        return stb_easy_font_width(const_cast<char*>(s.c_str())) * scale;
    }

private:
    Image* img_;
};

// A tick label with as many decimals as the tick step needs.
std::string format(double v, double step) {
    char buf[32];
    const int decimals = std::max(0, int(-std::floor(std::log10(step) + 1e-9)));
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}

// A "nice" tick step (1, 2 or 5 times a power of ten) giving about n ticks.
double tick_step(double span, int n) {
    const double raw = span / n, p = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (raw <= m * p) return m * p;
    return 10 * p;
}

} // namespace

std::vector<int> pareto_front(const std::vector<PlotPoint>& points) {
    std::vector<int> front;
    for (int i = 0; i < int(points.size()); ++i) {
        bool dominated = false;
        for (int j = 0; j < int(points.size()) && !dominated; ++j) {
            const PlotPoint &a = points[std::size_t(i)], &b = points[std::size_t(j)];
            dominated = j != i && b.x <= a.x && b.y >= a.y && (b.x < a.x || b.y > a.y);
        }
        if (!dominated) front.push_back(i);
    }
    std::sort(front.begin(), front.end(), [&](int a, int b) { return points[std::size_t(a)].x < points[std::size_t(b)].x; });
    return front;
}

namespace {

// The axes' extent: every finite point with a margin, x from 0 (linear) or
// logarithmic where every x is positive.
struct PlotRange {
    bool log_x;
    double x0, x1, y0, y1;
};

PlotRange plot_range(const std::vector<PlotPoint>& points, bool want_log_x) {
    const bool log_x = want_log_x && std::all_of(points.begin(), points.end(), [](const PlotPoint& p) {
        return !std::isfinite(p.x) || p.x > 0;
    });
    double x0 = log_x ? INFINITY : 0, x1 = log_x ? 0 : 1, y0 = 1, y1 = 0;
    for (const PlotPoint& p : points) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;
        x0 = std::min(x0, p.x);
        x1 = std::max(x1, p.x);
        y0 = std::min(y0, p.y);
        y1 = std::max(y1, p.y);
    }
    if (log_x) {
        if (!(x0 < x1)) x0 = 1, x1 = 10;
        x0 /= 1.3;
        x1 *= 1.3;
    } else {
        x0 = 0;
        x1 *= 1.1;
    }
    const double y_pad = std::max(0.01, (y1 - y0) * 0.1);
    return {log_x, x0, x1, y0 - y_pad, y1 + y_pad};
}

} // namespace

Image plot_points(const std::vector<PlotPoint>& points, const PlotDesc& d) {
    Image img(d.width, d.height);
    Canvas c(&img);
    c.rect(0, 0, d.width - 1, d.height - 1, kBackground);
    const int left = 90, right = d.width - 120, top = 70, bottom = d.height - 70;

    const PlotRange range = plot_range(points, d.log_x);
    const bool log_x = range.log_x;
    const double x0 = range.x0, x1 = range.x1, y0 = range.y0, y1 = range.y1;
    auto px = [&](double x) {
        const double f = log_x ? std::log(x / x0) / std::log(x1 / x0) : (x - x0) / (x1 - x0);
        return left + f * (right - left);
    };
    auto py = [&](double y) { return bottom - (y - y0) / (y1 - y0) * (bottom - top); };

    const auto x_tick = [&](double x, double step) {
        c.line(px(x), top, px(x), bottom, 1, kGrid);
        c.text(int(px(x)) - Canvas::text_width(format(x, step), 2) / 2, bottom + 10, format(x, step), 2, kText);
    };
    if (log_x) {
        for (double decade = std::pow(10.0, std::floor(std::log10(x0))); decade <= x1; decade *= 10)
            for (double m : {1.0, 2.0, 5.0})
                if (m * decade >= x0 && m * decade <= x1) x_tick(m * decade, decade);
    } else {
        const double xs = tick_step(x1 - x0, 8);
        for (double x = std::ceil(x0 / xs) * xs; x <= x1; x += xs) x_tick(x, xs);
    }
    const double ys = tick_step(y1 - y0, 6);
    for (double y = std::ceil(y0 / ys) * ys; y <= y1; y += ys) {
        c.line(left, py(y), right, py(y), 1, kGrid);
        c.text(left - 10 - Canvas::text_width(format(y, ys), 2), int(py(y)) - 6, format(y, ys), 2, kText);
    }
    c.line(left, bottom, right, bottom, 2, kAxis);
    c.line(left, top, left, bottom, 2, kAxis);
    c.text(left, 12, d.title, 2, kText);
    const std::string legend = "orange: Pareto front";
    c.text(right - Canvas::text_width(legend, 2), top - 26, legend, 2, kFront);
    c.text((left + right) / 2 - Canvas::text_width(d.x_label, 2) / 2, d.height - 30, d.x_label, 2, kText);
    c.text(10, top - 26, d.y_label, 2, kText);

    const std::vector<int> front = pareto_front(points);
    for (std::size_t i = 1; i < front.size(); ++i) {
        const PlotPoint &a = points[std::size_t(front[i - 1])], &b = points[std::size_t(front[i])];
        c.line(px(a.x), py(a.y), px(b.x), py(b.y), 3, kFront);
    }
    const auto on_front = [&](int i) { return std::find(front.begin(), front.end(), i) != front.end(); };
    for (int i = 0; i < int(points.size()); ++i) {
        const PlotPoint& p = points[std::size_t(i)];
        if (std::isfinite(p.x) && std::isfinite(p.y))
            c.disc(px(p.x), py(p.y), on_front(i) ? 7 : 5, on_front(i) ? kFront : kPoint);
    }
    // Labels: named points first, then the rest of the front; one that would
    // overlap a label already drawn is left out (its row is in the table).
    struct Box {
        int x0, y0, x1, y1;
    };
    std::vector<Box> drawn;
    for (const bool named_pass : {true, false})
        for (int i = 0; i < int(points.size()); ++i) {
            const PlotPoint& p = points[std::size_t(i)];
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || p.named != named_pass || !(p.named || on_front(i)))
                continue;
            const Box b{int(px(p.x)) + 10, int(py(p.y)) - 18, int(px(p.x)) + 10 + Canvas::text_width(p.label, 2),
                        int(py(p.y)) - 2};
            const bool overlaps = std::any_of(drawn.begin(), drawn.end(), [&](const Box& o) {
                return b.x0 < o.x1 && o.x0 < b.x1 && b.y0 < o.y1 && o.y0 < b.y1;
            });
            if (overlaps) continue;
            c.text(b.x0, b.y0, p.label, 2, kText);
            drawn.push_back(b);
        }
    return img;
}

} // namespace tribbles
