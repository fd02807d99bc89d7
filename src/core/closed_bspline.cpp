#include "core/closed_bspline.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <glm/geometric.hpp>

namespace tribbles {

ClosedBSpline::ClosedBSpline(std::vector<glm::vec3> control_points, int samples_per_segment)
    : points_(std::move(control_points)), samples_(std::max(4, samples_per_segment)) {
    if (points_.size() < 4) throw std::invalid_argument("a closed cubic B-spline needs at least 4 control points");
    const int n = segments() * samples_;
    cumulative_.resize(std::size_t(n) + 1);
    cumulative_[0] = 0;
    // Each table interval integrated with 3-point Gauss-Legendre on |dP/du|.
    const double h = 1.0 / samples_;
    const double nodes[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)}, weights[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
    for (int i = 0; i < n; ++i) {
        double sum = 0;
        for (int k = 0; k < 3; ++k) sum += weights[k] * glm::length(derivative((i + 0.5 + 0.5 * nodes[k]) * h));
        cumulative_[std::size_t(i) + 1] = cumulative_[std::size_t(i)] + 0.5 * h * sum;
    }
}

const glm::vec3& ClosedBSpline::point(int i) const {
    const int n = segments();
    return points_[std::size_t(((i % n) + n) % n)];
}

void ClosedBSpline::locate(double u, int* segment, double* t) const {
    const double n = segments();
    double w = std::fmod(u, n);
    if (w < 0) w += n;
    if (!std::isfinite(w)) w = 0;
    const double s = std::floor(w);
    *segment = std::min(int(s), segments() - 1);
    *t = w - *segment;
}

glm::vec3 ClosedBSpline::position(double u) const {
    int i = 0;
    double t = 0;
    locate(u, &i, &t);
    const double t2 = t * t, t3 = t2 * t;
    // Uniform cubic B-spline basis.
    const double b0 = (1 - 3 * t + 3 * t2 - t3) / 6, b1 = (4 - 6 * t2 + 3 * t3) / 6,
                 b2 = (1 + 3 * t + 3 * t2 - 3 * t3) / 6, b3 = t3 / 6;
    return point(i - 1) * float(b0) + point(i) * float(b1) + point(i + 1) * float(b2) + point(i + 2) * float(b3);
}

glm::vec3 ClosedBSpline::derivative(double u) const {
    int i = 0;
    double t = 0;
    locate(u, &i, &t);
    const double t2 = t * t;
    const double d0 = (-3 + 6 * t - 3 * t2) / 6, d1 = (-12 * t + 9 * t2) / 6, d2 = (3 + 6 * t - 9 * t2) / 6,
                 d3 = 3 * t2 / 6;
    return point(i - 1) * float(d0) + point(i) * float(d1) + point(i + 1) * float(d2) + point(i + 2) * float(d3);
}

glm::vec3 ClosedBSpline::second_derivative(double u) const {
    int i = 0;
    double t = 0;
    locate(u, &i, &t);
    const double a0 = 1 - t, a1 = 3 * t - 2, a2 = 1 - 3 * t, a3 = t;
    return point(i - 1) * float(a0) + point(i) * float(a1) + point(i + 1) * float(a2) + point(i + 2) * float(a3);
}

double ClosedBSpline::parameter_at_distance(double s) const {
    const double total = length();
    if (!(total > 0) || !std::isfinite(s)) return 0;
    s = std::fmod(s, total);
    if (s < 0) s += total;
    const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
    const std::size_t hi = std::min<std::size_t>(std::size_t(it - cumulative_.begin()), cumulative_.size() - 1);
    const std::size_t lo = hi - 1;
    const double span = cumulative_[hi] - cumulative_[lo];
    const double f = span > 0 ? (s - cumulative_[lo]) / span : 0;
    return (double(lo) + f) / samples_;
}

} // namespace tribbles
