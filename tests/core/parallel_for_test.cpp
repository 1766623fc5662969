// parallelFor (core/base/parallel_for.h) over the process's one pool: every index exactly once,
// loop after loop on the same threads; a loop inside a body, and loops from several threads at
// once, run (in place) instead of waiting on the pool; an exception reaches the caller and the
// pool still serves the next loop; and a result written per index does not depend on the threads.
#include "core/base/parallel_for.h"
#include "core/base/random.h"

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <vector>

using namespace rad;

TEST(ParallelFor, EveryIndexOnceLoopAfterLoop) {
    for (size_t n : {0u, 1u, 15u, 16u, 17u, 1000u, 4097u}) {
        std::vector<std::atomic<int>> hits(n);
        for (int loop = 0; loop < 50; ++loop) parallelFor(n, [&](size_t i) { ++hits[i]; });
        for (size_t i = 0; i < n; ++i) ASSERT_EQ(hits[i].load(), 50) << "n " << n << " i " << i;
    }
}

// The pool is started once: many loops run on at most workerThreads() distinct threads.
TEST(ParallelFor, LoopsReuseTheSameThreads) {
    std::mutex lock;
    std::set<std::thread::id> seen;
    for (int loop = 0; loop < 200; ++loop)
        parallelFor(256, [&](size_t) {
            std::lock_guard<std::mutex> hold(lock);
            seen.insert(std::this_thread::get_id());
        });
    EXPECT_GE(seen.size(), 1u);
    EXPECT_LE(seen.size(), size_t(workerThreads()));
}

TEST(ParallelFor, NestedLoopsRunInPlace) {
    const size_t outer = 64, inner = 100;
    std::vector<std::atomic<int>> hits(outer * inner);
    parallelFor(
        outer, [&](size_t i) { parallelFor(inner, [&](size_t j) { ++hits[i * inner + j]; }); }, 1);
    for (auto& h : hits) ASSERT_EQ(h.load(), 1);
}

TEST(ParallelFor, LoopsFromSeveralThreadsAtOnce) {
    const size_t n = 5000;
    std::vector<std::vector<double>> out(4, std::vector<double>(n, 0));
    std::vector<std::thread> callers;
    for (size_t t = 0; t < out.size(); ++t)
        callers.emplace_back([&, t] {
            for (int loop = 0; loop < 20; ++loop)
                parallelFor(n, [&](size_t i) { out[t][i] += double(i + t); });
        });
    for (auto& c : callers) c.join();
    for (size_t t = 0; t < out.size(); ++t)
        for (size_t i = 0; i < n; ++i) ASSERT_EQ(out[t][i], 20.0 * double(i + t));
}

TEST(ParallelFor, AnExceptionReachesTheCallerAndThePoolGoesOn) {
    EXPECT_THROW(parallelFor(10000,
                             [](size_t i) {
                                 if (i == 4321) throw std::runtime_error("body failed");
                             }),
                 std::runtime_error);
    std::atomic<size_t> sum{0};
    parallelFor(1000, [&](size_t i) { sum += i; });
    EXPECT_EQ(sum.load(), 999u * 1000u / 2);
}

// Per-index streams (base/random.h) written per index: the same bytes as a serial loop.
TEST(ParallelFor, PerIndexResultsMatchASerialLoop) {
    const size_t n = 20000;
    std::vector<double> parallel(n), serial(n);
    auto body = [](size_t i) {
        std::uint64_t s = streamSeed(7, i);
        double x = 0;
        for (int k = 0; k < 50; ++k) x += uniform01(s);
        return x;
    };
    parallelFor(n, [&](size_t i) { parallel[i] = body(i); });
    for (size_t i = 0; i < n; ++i) serial[i] = body(i);
    EXPECT_EQ(parallel, serial);
}
