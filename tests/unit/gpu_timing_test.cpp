// GPU timing without a GPU: the query ring's bookkeeping (never hands out a
// slot still in flight, reads results oldest first, skips instead of
// stalling), the rule that decides whether timer queries are trusted, and
// what --stats writes either way.
#include <gtest/gtest.h>

#include "demo/run_stats.h"
#include "gfx/query_ring.h"
#include "gfx/timer_trust.h"

using namespace tribbles;
using tribbles::gl::QueryRing;

TEST(QueryRing, DoubleBufferedFramesAlternateSlots) {
    QueryRing ring(2);
    for (int frame = 0; frame < 10; ++frame) {
        EXPECT_EQ(ring.begin(), frame % 2);
        ring.end();
        EXPECT_EQ(ring.oldest(), frame % 2);
        ring.pop(); // the result came back before the next frame
    }
    EXPECT_EQ(ring.skipped(), 0u);
    EXPECT_EQ(ring.oldest(), -1);
}

TEST(QueryRing, AFullRingSkipsTheFrameInsteadOfWaiting) {
    QueryRing ring(4);
    for (int frame = 0; frame < 4; ++frame) {
        EXPECT_EQ(ring.begin(), frame);
        ring.end();
    }
    EXPECT_EQ(ring.in_flight(), 4);
    // The GPU is four frames behind: no slot is free, nothing is overwritten.
    EXPECT_EQ(ring.begin(), -1);
    ring.end(); // ending a skipped frame changes nothing
    EXPECT_EQ(ring.in_flight(), 4);
    EXPECT_EQ(ring.skipped(), 1u);
    EXPECT_EQ(ring.oldest(), 0);
    ring.pop();
    EXPECT_EQ(ring.begin(), 0); // the slot just read is the next one free
    ring.end();
    EXPECT_EQ(ring.oldest(), 1); // results still come oldest first
}

TEST(QueryRing, ResultsComeBackInSubmissionOrderAcrossTheWrap) {
    QueryRing ring(3);
    std::vector<int> begun, read;
    for (int frame = 0; frame < 20; ++frame) {
        const int slot = ring.begin();
        if (slot >= 0) begun.push_back(slot);
        ring.end();
        if (frame % 3 != 2 && ring.oldest() >= 0) { // read two of every three frames
            read.push_back(ring.oldest());
            ring.pop();
        }
    }
    while (ring.oldest() >= 0) {
        read.push_back(ring.oldest());
        ring.pop();
    }
    EXPECT_EQ(read, begun);
    EXPECT_GT(ring.skipped(), 0u);
    EXPECT_EQ(begun.size() + ring.skipped(), 20u);
}

TEST(QueryRing, PopOnAnEmptyRingIsHarmless) {
    QueryRing ring(2);
    ring.pop();
    EXPECT_EQ(ring.oldest(), -1);
    EXPECT_EQ(ring.begin(), 0);
}

TEST(TimerTrust, SoftwareRasterizersAreNotTrusted) {
    for (const char* r : {"llvmpipe (LLVM 15.0.6, 256 bits)", "softpipe", "Mesa X11 swrast"}) {
        const gl::TimerTrust t = gl::judge_timer_queries(r, true, 64);
        EXPECT_FALSE(t.trusted) << r;
        EXPECT_NE(t.reason.find("software rasterizer"), std::string::npos) << t.reason;
    }
}

TEST(TimerTrust, GpusWithTimerQueriesAreTrusted) {
    for (const char* r : {"NVIDIA H100 80GB HBM3/PCIe/SSE2", "AMD Radeon RX 7900 XTX (radeonsi, navi31, LLVM 15.0.6)",
                          "Mesa Intel(R) UHD Graphics 620 (KBL GT2)"}) {
        const gl::TimerTrust t = gl::judge_timer_queries(r, true, 64);
        EXPECT_TRUE(t.trusted) << r;
        EXPECT_TRUE(t.reason.empty());
    }
}

TEST(TimerTrust, NoTimerOrANarrowCounterIsNotTrusted) {
    EXPECT_FALSE(gl::judge_timer_queries("NVIDIA H100", false, 64).trusted);
    const gl::TimerTrust narrow = gl::judge_timer_queries("NVIDIA H100", true, 0);
    EXPECT_FALSE(narrow.trusted);
    EXPECT_NE(narrow.reason.find("0 bits"), std::string::npos);
}

namespace {
std::string stats_json(bool trusted, const std::vector<double>& gpu_ms) {
    RunStats stats;
    for (double ms : gpu_ms) {
        gl::GpuFrameResult r;
        r.valid = true;
        r.fragments = 1000;
        r.timed = trusted;
        r.gpu_ms = ms;
        stats.add_gpu(r);
        stats.add_frame(2 * ms, RenderCounters{});
    }
    RunInfo info;
    info.gpu_time = trusted;
    info.gpu_time_reason = trusted ? "" : "llvmpipe is a software rasterizer";
    std::string compact; // without the writer's indentation
    for (char c : stats.to_json(info))
        if (c != ' ' && c != '\n') compact += c;
    return compact;
}
} // namespace

TEST(RunStatsGpu, TrustedTimersGiveMedianAndP95) {
    std::vector<double> ms;
    for (int i = 1; i <= 100; ++i) ms.push_back(i * 0.1);
    const std::string j = stats_json(true, ms);
    EXPECT_NE(j.find("\"gpu_ms\":{\"median\":5,\"p95\":9.5,\"max\":10,\"mean\":5.05,\"frames\":100}"),
              std::string::npos) << j;
    EXPECT_EQ(j.find("gpu_ms_reason"), std::string::npos) << j;
}

// The frames' CPU time: the process's (every thread) and the frame loop's
// thread alone, each its own median and mean.
TEST(RunStatsCpu, ProcessAndMainThreadEachGetTheirMedianAndMean) {
    RunStats stats;
    for (double ms : {10.0, 30.0, 20.0}) stats.add_cpu(ms, ms / 10);
    std::string j;
    for (char c : stats.to_json(RunInfo{}))
        if (c != ' ' && c != '\n') j += c;
    EXPECT_NE(j.find("\"cpu_ms\":{\"median\":20,\"mean\":20,\"main_thread_median\":2,\"main_thread_mean\":2}"),
              std::string::npos) << j;
}

TEST(RunStatsGpu, UntrustedTimersGiveNullAndTheReason) {
    const std::string j = stats_json(false, {1.0, 2.0});
    EXPECT_NE(j.find("\"gpu_ms\":null"), std::string::npos) << j;
    EXPECT_NE(j.find("\"gpu_ms_reason\":\"llvmpipeisasoftwarerasterizer\""), std::string::npos) << j;
}
