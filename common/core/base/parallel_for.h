// Work spread over the machine's cores: parallelFor(n, body) calls body(i) once for every i in
// [0, n), from a few threads that take the indices in small chunks (so uneven work balances).
// The body must be safe to call concurrently for different i (write only to slot i, or to
// per-thread state). Used by the ray-cast passes (final gather, Monte-Carlo rows, the tracer)
// and the hierarchical solver's sweeps.
//
// The threads are the process's own pool, started at the first parallel call and kept until
// exit, so a loop costs a wake-up rather than a thread start. A parallelFor inside a body (or
// one called while another thread's loop holds the pool) runs its loop on the calling thread.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>

namespace rad {

// Threads parallelFor uses: the RAD_THREADS environment variable when set (1 = serial, for
// debugging and for reproducible timings), else the hardware's count.
unsigned workerThreads();

namespace detail {
// Calls work(context) on `threads` threads at once, the caller's among them, and returns when
// every call has returned; work must not throw. Where the pool is taken (a nested call, or a
// loop of another thread), work runs once, on the caller's thread only.
void runOnPool(unsigned threads, void (*work)(void*), void* context);
} // namespace detail

template <class Body> void parallelFor(size_t n, Body&& body, size_t chunk = 16) {
    const unsigned threads = unsigned(std::min<size_t>(workerThreads(), (n + chunk - 1) / chunk));
    if (threads <= 1) {
        for (size_t i = 0; i < n; ++i) body(i);
        return;
    }
    std::atomic<size_t> next{0};
    std::exception_ptr failure;
    std::mutex failureLock;
    auto work = [&] {
        try {
            for (size_t begin; (begin = next.fetch_add(chunk)) < n;)
                for (size_t i = begin; i < std::min(n, begin + chunk); ++i) body(i);
        } catch (...) {
            std::lock_guard<std::mutex> lock(failureLock);
            if (!failure) failure = std::current_exception();
            next = n; // the others stop at their next chunk
        }
    };
    detail::runOnPool(
        threads, [](void* w) { (*static_cast<decltype(work)*>(w))(); }, &work);
    if (failure) std::rethrow_exception(failure);
}

} // namespace rad
