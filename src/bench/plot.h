// A scatter plot of run time against image error for the benchmark's rows,
// drawn on the CPU into an Image (bench.png): one point per row, the Pareto
// front (rows no other row beats on both speed and accuracy) joined,
// highlighted and labelled, other rows labelled when asked (so clusters stay
// readable); time on a log axis by default. Text comes from stb_easy_font.
#pragma once
#include <string>
#include <vector>

#include "core/image.h"

namespace tribbles {

struct PlotPoint {
    std::string label;
    double x;   // ms per frame (lower is better)
    double y;   // similarity, e.g. mean SSIM (higher is better)
    bool named = true; // labelled even off the Pareto front (front points always are)
};

struct PlotDesc {
    int width = 960, height = 600;
    std::string title = "run time against image error";
    std::string x_label = "ms per frame (median)";
    std::string y_label = "SSIM vs reference (mean)";
    bool log_x = true; // run times span decades: 1-2-5 ticks on a log axis
};

// Indices of the points on the Pareto front, fastest first.
std::vector<int> pareto_front(const std::vector<PlotPoint>& points);

Image plot_points(const std::vector<PlotPoint>& points, const PlotDesc& desc);

} // namespace tribbles
