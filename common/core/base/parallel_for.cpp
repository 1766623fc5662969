#include "core/base/parallel_for.h"

#include <condition_variable>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

namespace rad {

unsigned workerThreads() {
    static const unsigned count = [] {
#if defined(__EMSCRIPTEN__) && !defined(__EMSCRIPTEN_PTHREADS__)
        return 1u; // a web page without WebAssembly threads: every loop runs in place
#endif
        if (const char* env = std::getenv("RAD_THREADS")) {
            char* end = nullptr;
            const long v = std::strtol(env, &end, 10);
            if (end != env && *end == '\0' && v >= 1 && v <= 1024) return unsigned(v);
        }
        const unsigned hw = std::thread::hardware_concurrency();
        return hw == 0 ? 1u : hw;
    }();
    return count;
}

namespace {

// True on a thread while it runs a loop's work: a parallelFor there runs in place.
thread_local bool insideLoop = false;

// workerThreads() - 1 threads that sleep until a loop is posted (a new generation), run its
// work if their number is below the loop's count, and report back. The caller of a loop is its
// first thread; one loop at a time holds the pool.
class Pool {
  public:
    explicit Pool(unsigned workers) {
        for (unsigned i = 0; i < workers; ++i) threads_.emplace_back([this, i] { serve(i); });
    }
    ~Pool() {
        {
            std::lock_guard<std::mutex> lock(lock_);
            stop_ = true;
        }
        wake_.notify_all();
        for (std::thread& t : threads_) t.join();
    }
    Pool(const Pool&) = delete;
    Pool& operator=(const Pool&) = delete;

    void run(unsigned threads, void (*work)(void*), void* context) {
        // Nested: checked first, as the caller of a loop holds busy_ (try_lock would be undefined)
        if (insideLoop) {
            work(context);
            return;
        }
        std::unique_lock<std::mutex> holder(busy_, std::try_to_lock);
        if (!holder.owns_lock()) {
            work(context);
            return;
        }
        {
            std::lock_guard<std::mutex> lock(lock_);
            work_ = work;
            context_ = context;
            helpers_ = std::min<unsigned>(threads - 1, unsigned(threads_.size()));
            pending_ = helpers_;
            ++generation_;
        }
        wake_.notify_all();
        insideLoop = true;
        work(context);
        insideLoop = false;
        std::unique_lock<std::mutex> lock(lock_);
        done_.wait(lock, [this] { return pending_ == 0; });
    }

  private:
    void serve(unsigned index) {
        std::uint64_t seen = 0;
        std::unique_lock<std::mutex> lock(lock_);
        for (;;) {
            wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
            if (stop_) return;
            seen = generation_;
            if (index >= helpers_) continue;
            void (*work)(void*) = work_;
            void* context = context_;
            lock.unlock();
            insideLoop = true;
            work(context);
            insideLoop = false;
            lock.lock();
            if (--pending_ == 0) done_.notify_one();
        }
    }

    std::mutex busy_; // held by the thread whose loop runs
    std::mutex lock_; // guards what follows
    std::condition_variable wake_, done_;
    std::uint64_t generation_ = 0;
    unsigned helpers_ = 0, pending_ = 0;
    void (*work_)(void*) = nullptr;
    void* context_ = nullptr;
    bool stop_ = false;
    std::vector<std::thread> threads_;
};

} // namespace

void detail::runOnPool(unsigned threads, void (*work)(void*), void* context) {
    static Pool pool(workerThreads() - 1);
    pool.run(threads, work, context);
}

} // namespace rad
