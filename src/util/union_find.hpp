// Union-find over dense indices with iterative path halving; the root of a set is its smallest
// member (so ids derived from roots are deterministic). Near O(1) per operation.
#pragma once

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

namespace meshbrep {

struct UnionFind {
    std::vector<std::uint32_t> parent;
    explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
    std::uint32_t find(std::uint32_t x) {
        while (parent[x] != x) x = parent[x] = parent[parent[x]];
        return x;
    }
    void unite(std::uint32_t a, std::uint32_t b) {
        a = find(a);
        b = find(b);
        if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
};

// Union-find that also keeps, for each member, its parity (0 or 1) relative to its root: sets of
// MFs whose relative orientations are known, for instance. The root is the smallest member; paths
// are pointed straight at the root.
struct ParityUnionFind {
    std::vector<std::uint32_t> parent;
    std::vector<std::uint8_t> parity;  // relative to parent
    explicit ParityUnionFind(std::size_t n) : parent(n), parity(n, 0) { std::iota(parent.begin(), parent.end(), 0u); }
    // The root of X; P = the parity of X relative to it.
    std::uint32_t find(std::uint32_t x, std::uint32_t& p) {
        std::uint32_t r = x, q = 0;
        while (parent[r] != r) q ^= parity[r], r = parent[r];
        p = q;
        while (parent[x] != r) {  // second pass: each member on the path points at the root
            const std::uint32_t next = parent[x], px = parity[x];
            parent[x] = r;
            parity[x] = static_cast<std::uint8_t>(q);
            q ^= px;
            x = next;
        }
        return r;
    }
    // Records parity(A) ^ parity(B) == REL. False (nothing changed) when A and B are in one set
    // already with the other relation: a contradiction.
    bool relate(std::uint32_t a, std::uint32_t b, std::uint32_t rel) {
        std::uint32_t pa, pb;
        const std::uint32_t ra = find(a, pa), rb = find(b, pb);
        if (ra == rb) return (pa ^ pb) == rel;
        const std::uint32_t lo = std::min(ra, rb), hi = std::max(ra, rb);
        parent[hi] = lo;
        parity[hi] = static_cast<std::uint8_t>(pa ^ pb ^ rel);
        return true;
    }
};

}  // namespace meshbrep
