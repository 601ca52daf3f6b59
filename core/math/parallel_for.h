#pragma once
// The one parallel loop of the code base (the Allan engine's tiles, the log reader's chunks, page
// pre-faulting): `body(i)` for every i in [0, count), on up to `threads` threads, the calling thread being
// one of them. Items are handed out one at a time from a shared counter, so uneven items balance. With
// threads <= 1 or count <= 1 it is a plain loop on the calling thread (no thread is started). `body` must not
// throw. Plain C++17: std::thread, joined before returning.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace northseek {

// Threads worth starting on this machine for CPU-bound work (at least 1).
inline unsigned hardwareThreads() {
    return std::max(1u, std::thread::hardware_concurrency());
}

template <class Body> void parallelFor(std::size_t count, unsigned threads, Body&& body) {
    threads = static_cast<unsigned>(std::min<std::size_t>(threads, count));
    if (threads <= 1) {
        for (std::size_t i = 0; i < count; ++i)
            body(i);
        return;
    }
    std::atomic<std::size_t> next{0};
    auto loop = [&] {
        for (std::size_t i = next++; i < count; i = next++)
            body(i);
    };
    std::vector<std::thread> pool;
    pool.reserve(threads - 1);
    for (unsigned t = 1; t < threads; ++t)
        pool.emplace_back(loop);
    loop();
    for (auto& t : pool)
        t.join();
}

} // namespace northseek
