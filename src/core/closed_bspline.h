// A closed uniform cubic B-spline through (near) a loop of control points:
// C2-continuous everywhere, so camera flights and scripted movements have no
// jolts in velocity or acceleration. An arc-length table lets callers move
// along it at constant speed.
#pragma once
#include <vector>

#include <glm/vec3.hpp>

namespace tribbles {

class ClosedBSpline {
public:
    // At least 4 control points; the curve loops back to its start.
    // `samples_per_segment` sets the arc-length table's resolution.
    explicit ClosedBSpline(std::vector<glm::vec3> control_points, int samples_per_segment = 64);

    int segments() const { return int(points_.size()); }
    // u in [0, segments()) (any real value wraps around).
    glm::vec3 position(double u) const;
    glm::vec3 derivative(double u) const;        // d position / du
    glm::vec3 second_derivative(double u) const; // d^2 position / du^2

    double length() const { return cumulative_.back(); }
    // The parameter u at arc length s from the start (s wraps around).
    double parameter_at_distance(double s) const;
    glm::vec3 position_at_distance(double s) const { return position(parameter_at_distance(s)); }

private:
    // Segment index and local t in [0,1) for a wrapped u.
    void locate(double u, int* segment, double* t) const;
    const glm::vec3& point(int i) const;

    std::vector<glm::vec3> points_;
    int samples_;
    std::vector<double> cumulative_; // arc length at each table sample, [0] = 0
};

} // namespace tribbles
