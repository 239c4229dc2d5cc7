// Using both cores where it pays, with results that do not depend on the thread count:
// work is cut into contiguous chunks whose results are combined in chunk order, so 1 and N threads
// give the same bytes. Plain std::thread; no pool (the stages that use it run far longer than a
// thread takes to start).
#pragma once

#include <algorithm>
#include <cstddef>
#include <exception>
#include <system_error>
#include <thread>
#include <vector>

namespace meshbrep::detail {

// The thread count a stage uses: REQUESTED, or every hardware thread when it is 0.
inline unsigned thread_count(unsigned requested) {
    if (requested) return requested;
    const unsigned h = std::thread::hardware_concurrency();
    return h ? h : 1;
}

// Runs BODY(chunk, begin, end) over [0, N) cut into at most THREADS contiguous chunks of at least
// MIN_CHUNK items (chunk 0 on the caller's thread). An exception from any chunk is rethrown, the
// lowest chunk's first, after every chunk has finished. Returns the number of chunks used.
template <class Body>
unsigned for_chunks(unsigned threads, std::size_t n, std::size_t min_chunk, Body&& body) {
    std::size_t chunks = std::max<std::size_t>(1, std::min<std::size_t>(threads ? threads : 1, n / std::max<std::size_t>(min_chunk, 1)));
    if (chunks <= 1) {
        body(0u, std::size_t{0}, n);
        return 1;
    }
    std::vector<std::exception_ptr> errors(chunks);
    std::vector<std::thread> workers;
    workers.reserve(chunks - 1);
    auto run = [&](std::size_t c) {
        try {
            body(static_cast<unsigned>(c), n * c / chunks, n * (c + 1) / chunks);
        } catch (...) {
            errors[c] = std::current_exception();
        }
    };
    for (std::size_t c = 1; c < chunks; ++c) {
        try {
            workers.emplace_back(run, c);
        } catch (const std::system_error&) {  // no thread to be had: run it here
            run(c);
        }
    }
    run(0);
    for (std::thread& w : workers) w.join();
    for (const std::exception_ptr& e : errors)
        if (e) std::rethrow_exception(e);
    return static_cast<unsigned>(chunks);
}

// Runs A() and B(), B on a second thread when THREADS > 1; rethrows A's exception, else B's.
template <class A, class B>
void run_both(unsigned threads, A&& a, B&& b) {
    for_chunks(threads > 1 ? 2u : 1u, 2, 1, [&](unsigned, std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) i == 0 ? a() : b();
    });
}

}  // namespace meshbrep::detail
