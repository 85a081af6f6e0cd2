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

template <class Work>
void parallel_for(std::size_t n, unsigned threads, const Work& work) {
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    const auto workers = static_cast<unsigned>(std::min<std::size_t>(threads, n));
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
    std::vector<std::thread> pool;
    pool.reserve(workers - 1);
    try {
        for (unsigned t = 1; t < workers; ++t) pool.emplace_back(loop);
    } catch (const std::system_error&) {
        // No more threads to be had: the ones started and this one do the work.
    }
    loop();
    for (auto& th : pool) th.join();
    for (const auto& e : errors)
        if (e) std::rethrow_exception(e);
}

}  // namespace fr9dof::detail
