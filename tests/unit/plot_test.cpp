#include <gtest/gtest.h>

#include <cmath>

#include "bench/plot.h"

using namespace tribbles;

TEST(Plot, ParetoFrontKeepsOnlyUnbeatenRows) {
    const std::vector<PlotPoint> rows = {
        {"reference", 100, 1.0}, {"high", 20, 0.98}, {"naive", 60, 0.98}, {"low", 5, 0.9}, {"bad", 30, 0.8}};
    const std::vector<int> front = pareto_front(rows);
    EXPECT_EQ(front, (std::vector<int>{3, 1, 0})); // low, high, reference: fastest first
}

TEST(Plot, DrawsEveryPoint) {
    const std::vector<PlotPoint> rows = {{"a", 10, 0.9}, {"b", 40, 0.99}};
    const Image img = plot_points(rows, PlotDesc{});
    ASSERT_EQ(img.width, 960);
    EXPECT_FALSE(is_uniform(img));
    // Both points are on the front: orange discs somewhere in the plot area.
    int orange = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const std::uint8_t* p = img.pixel(x, y);
            orange += p[0] == 215 && p[1] == 80 && p[2] == 40;
        }
    EXPECT_GT(orange, 100);
}

TEST(Plot, SurvivesNoRowsAndNonFiniteValues) {
    EXPECT_FALSE(is_uniform(plot_points({}, PlotDesc{})));
    EXPECT_FALSE(is_uniform(plot_points({{"nan", NAN, 0.5}, {"inf", 3, INFINITY}}, PlotDesc{})));
}

TEST(Plot, LogTimeAxisAndCrowdedLabels) {
    // Times over three decades, a crowd of near-equal rows: drawn, no crash;
    // a zero time falls back to a linear axis.
    std::vector<PlotPoint> rows = {{"reference", 4000, 1.0}, {"low", 40, 0.98}};
    for (int i = 0; i < 20; ++i) rows.push_back({"crowd " + std::to_string(i), 100.0 + i, 0.995, false});
    EXPECT_FALSE(is_uniform(plot_points(rows, PlotDesc{})));
    rows.push_back({"zero", 0, 0.5});
    EXPECT_FALSE(is_uniform(plot_points(rows, PlotDesc{})));
}
