// parallelFor's cost per loop (docs/BENCHMARKS.md, "Threads"): the process's pool against the
// loop it replaced, which started and joined its threads on every call (kept here as
// `spawnFor`, the baseline in the same run). Each case runs loops of n cheap bodies (a few
// hundred nanoseconds each, like a hierarchical sweep's gather over a node's links); counters:
//   per_loop_us: the wall time of one loop; vs_spawn: the pool's time over the baseline's for the
//   same n (below 1: the pool is faster); sum: a checksum, the same for both.
#include "core/base/parallel_for.h"

#include <benchmark/benchmark.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <map>
#include <thread>
#include <vector>

using namespace rad;

namespace {

// The loop before the pool: the same chunks, threads started and joined per call.
template <class Body> void spawnFor(size_t n, Body&& body, size_t chunk = 16) {
    const unsigned threads = unsigned(std::min<size_t>(workerThreads(), (n + chunk - 1) / chunk));
    if (threads <= 1) {
        for (size_t i = 0; i < n; ++i) body(i);
        return;
    }
    std::atomic<size_t> next{0};
    auto work = [&] {
        for (size_t begin; (begin = next.fetch_add(chunk)) < n;)
            for (size_t i = begin; i < std::min(n, begin + chunk); ++i) body(i);
    };
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
    work();
    for (auto& t : pool) t.join();
}

double cheap(size_t i) {
    double x = double(i);
    for (int k = 0; k < 64; ++k) x = std::sqrt(x + 1.0);
    return x;
}

std::map<size_t, double> spawnSeconds; // per loop, by n: the baseline of vs_spawn

template <bool Pool> void loops(benchmark::State& state) {
    const size_t n = size_t(state.range(0));
    std::vector<double> out(n);
    double seconds = 0, sum = 0;
    long loopsRun = 0;
    for (auto _ : state) {
        const auto t0 = std::chrono::steady_clock::now();
        if constexpr (Pool)
            parallelFor(n, [&](size_t i) { out[i] = cheap(i); });
        else
            spawnFor(n, [&](size_t i) { out[i] = cheap(i); });
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        ++loopsRun;
        benchmark::DoNotOptimize(out.data());
    }
    for (double v : out) sum += v;
    const double perLoop = seconds / double(loopsRun);
    state.counters["per_loop_us"] = perLoop * 1e6;
    state.counters["sum"] = sum;
    state.counters["threads"] = workerThreads();
    if constexpr (!Pool)
        spawnSeconds[n] = perLoop;
    else if (spawnSeconds.count(n))
        state.counters["vs_spawn"] = perLoop / spawnSeconds[n];
}

} // namespace

// The baseline first, so that the pool's cases find its time.
BENCHMARK(loops<false>)->Name("spawn")->Arg(64)->Arg(1000)->Arg(30000)->UseRealTime();
BENCHMARK(loops<true>)->Name("pool")->Arg(64)->Arg(1000)->Arg(30000)->UseRealTime();

BENCHMARK_MAIN();
