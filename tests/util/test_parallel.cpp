// detail::for_chunks / run_both (src/util/parallel.hpp): every item visited once, in contiguous chunks
// (the property the 1-vs-N-threads guarantee rests on), and errors rethrown.
#include <catch2/catch.hpp>

#include <atomic>
#include <cstdint>
#include <stdexcept>
#include <utility>
#include <vector>

#include "util/parallel.hpp"

using namespace meshbrep::detail;

TEST_CASE("for_chunks covers [0, n) once in contiguous chunks", "[parallel]") {
    for (unsigned threads : {1u, 2u, 3u, 8u}) {
        for (std::size_t n : {std::size_t{0}, std::size_t{1}, std::size_t{7}, std::size_t{1000}}) {
            std::vector<int> seen(n, 0);
            std::vector<std::pair<std::size_t, std::size_t>> ranges(threads, {0, 0});
            const unsigned used = for_chunks(threads, n, 2, [&](unsigned c, std::size_t b, std::size_t e) {
                ranges[c] = {b, e};
                for (std::size_t i = b; i < e; ++i) ++seen[i];
            });
            for (int s : seen) CHECK(s == 1);
            CHECK(used >= 1);
            CHECK(used <= threads);
            CHECK(ranges[0].first == 0);
            for (unsigned c = 1; c < used; ++c) CHECK(ranges[c].first == ranges[c - 1].second);
            CHECK(ranges[used - 1].second == n);
        }
    }
}

TEST_CASE("for_chunks rethrows the lowest chunk's exception after all chunks ran", "[parallel]") {
    std::atomic<int> ran{0};
    try {
        for_chunks(4, 4, 1, [&](unsigned c, std::size_t, std::size_t) {
            ++ran;
            if (c >= 1) throw std::runtime_error("chunk " + std::to_string(c));
        });
        FAIL("no exception");
    } catch (const std::runtime_error& e) {
        CHECK(std::string(e.what()) == "chunk 1");
    }
    CHECK(ran == 4);
}

TEST_CASE("run_both runs each function once", "[parallel]") {
    for (unsigned threads : {1u, 2u}) {
        int a = 0, b = 0;
        run_both(threads, [&] { ++a; }, [&] { ++b; });
        CHECK(a == 1);
        CHECK(b == 1);
    }
}
