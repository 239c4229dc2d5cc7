// UnionFind and ParityUnionFind (src/util/union_find.hpp): roots are the smallest members, parities
// compose along paths, and a contradiction is refused without changing anything.
#include <catch2/catch.hpp>

#include <cstdint>

#include "util/union_find.hpp"

using namespace meshbrep;

TEST_CASE("UnionFind: the root of a set is its smallest member", "[union_find]") {
    UnionFind u(6);
    u.unite(4, 2);
    u.unite(5, 4);
    u.unite(3, 1);
    CHECK(u.find(5) == 2);
    CHECK(u.find(4) == 2);
    CHECK(u.find(3) == 1);
    CHECK(u.find(0) == 0);
    u.unite(5, 3);
    for (std::uint32_t x : {1u, 2u, 3u, 4u, 5u}) CHECK(u.find(x) == 1);
}

TEST_CASE("ParityUnionFind: parities compose and contradictions are refused", "[union_find]") {
    // a chain 0 -1- 1 -0- 2 -1- 3 (parity 1 = "differs"): 3 differs from 0 by 1 ^ 0 ^ 1 = 0
    ParityUnionFind u(5);
    CHECK(u.relate(1, 0, 1));
    CHECK(u.relate(2, 1, 0));
    CHECK(u.relate(3, 2, 1));
    std::uint32_t p = 9;
    CHECK(u.find(3, p) == 0);
    CHECK(p == 0);
    CHECK(u.find(2, p) == 0);
    CHECK(p == 1);
    CHECK(u.relate(0, 3, 0));   // agrees with what is known
    CHECK_FALSE(u.relate(0, 2, 0));  // 2 differs from 0: refused
    CHECK(u.find(2, p) == 0);
    CHECK(p == 1);               // and nothing changed
    // joining two sets keeps the smaller root and the relation asked for
    CHECK(u.relate(4, 2, 0));
    CHECK(u.find(4, p) == 0);
    CHECK(p == 1);
}
