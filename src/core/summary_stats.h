// Order statistics of a sample (frame times, step times).
#pragma once
#include <vector>

namespace tribbles {

struct Summary {
    double median = 0, p95 = 0, max = 0, mean = 0;
};

// Percentiles by nearest rank; an empty sample gives zeros.
Summary summarize(std::vector<double> samples);

} // namespace tribbles
