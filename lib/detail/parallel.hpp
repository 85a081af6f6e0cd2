// The library's one parallel primitive: worker threads that are joined whatever happens
// (WorkerThreads), the thread count of a request (thread_count), and on them parallel_for.
// analyse_speeds runs parallel_for; run_sweep (lib/sweep.cpp) runs its ordered delivery
// on WorkerThreads; the Python module's loops use parallel_for too.
//
// parallel_for: calls work(i) for i = 0 .. n-1 on up to `threads` threads, the calling
// thread included (0 = std::thread::hardware_concurrency()). Indices are handed out in
// increasing order; after a failure no new index is started, and the exception of the
// lowest failing index is rethrown once every thread has stopped: the error a sequential
// loop would have thrown, since every index below it was run. What each work(i) computes
// must not depend on the thread that runs it (then the results are those of the loop).
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <system_error>
#include <thread>
#include <vector>

namespace fr9dof::detail {

/// Threads for a request of `requested`: 0 = std::thread::hardware_concurrency(); at least 1.
inline unsigned thread_count(unsigned requested) {
    return std::max(1u, requested != 0 ? requested : std::thread::hardware_concurrency());
}

/// Up to `count` threads, each running a copy of `work`, joined by join() or the
/// destructor (so that no exit path, exception included, leaves a thread running). When
/// the system refuses a thread (std::system_error) the ones started are kept: callers
/// whose own thread works too lose speed, not results. Not copyable.
class WorkerThreads {
public:
    template <class Work>
    WorkerThreads(unsigned count, const Work& work) {
        threads_.reserve(count);
        try {
            for (unsigned t = 0; t < count; ++t) threads_.emplace_back(work);
        } catch (const std::system_error&) {
            // No more threads to be had: the ones started and the caller's do the work.
        }
    }
    WorkerThreads(const WorkerThreads&) = delete;
    WorkerThreads& operator=(const WorkerThreads&) = delete;
    ~WorkerThreads() { join(); }

    /// Waits for every thread (each must be able to finish: signal it to stop first).
    void join() {
        for (auto& t : threads_)
            if (t.joinable()) t.join();
    }
    /// Threads started.
    unsigned size() const { return static_cast<unsigned>(threads_.size()); }

private:
    std::vector<std::thread> threads_;
};

template <class Work>
void parallel_for(std::size_t n, unsigned threads, const Work& work) {
    const auto workers = static_cast<unsigned>(std::min<std::size_t>(thread_count(threads), n));
    if (workers <= 1) {
        for (std::size_t i = 0; i < n; ++i) work(i);
        return;
    }
    std::vector<std::exception_ptr> errors(n);
    std::atomic<std::size_t> next{0};
    std::atomic<bool> failed{false};
    auto loop = [&] {
        for (std::size_t i; !failed.load(std::memory_order_relaxed) && (i = next.fetch_add(1)) < n;) {
            try {
                work(i);
            } catch (...) {
                errors[i] = std::current_exception();
                failed.store(true, std::memory_order_relaxed);
            }
        }
    };
    {
        WorkerThreads pool(workers - 1, loop);
        loop();
    }  // joined
    for (const auto& e : errors)
        if (e) std::rethrow_exception(e);
}

}  // namespace fr9dof::detail
