// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// A loop over independent items on the machine's threads, for the stages' own parts (not
// installed): matching's candidates and glyphs, the baseline alignment's rooms and places.
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace callipack::stages {

/// `threads`, or the machine's hardware threads when it is 0 or less.
int threadCount(int threads);

/// Runs body(i, thread) for i in [0, count) on up to `threads` threads (thread in [0, threads));
/// the first exception thrown stops the others from starting more and is rethrown.
template <typename Body>
void parallelFor(size_t count, int threads, Body &&body)
{
    threads = threadCount(threads);
    std::atomic<size_t> next{0};
    std::exception_ptr failure;
    std::mutex failureMutex;
    auto worker = [&](int thread) {
        for (size_t i = next++; i < count; i = next++) {
            try {
                body(i, thread);
            } catch (...) {
                std::lock_guard<std::mutex> lock(failureMutex);
                if (!failure)
                    failure = std::current_exception();
                next = count;
                return;
            }
        }
    };
    std::vector<std::thread> pool;
    for (int t = 1; t < std::min<int>(threads, int(count)); ++t)
        pool.emplace_back(worker, t);
    worker(0);
    for (std::thread &t : pool)
        t.join();
    if (failure)
        std::rethrow_exception(failure);
}

} // namespace callipack::stages
