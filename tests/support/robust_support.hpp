// Shared by the robustness property tests: run an extraction, expect either a verified
// BRep or an InvalidInput, and check the invariants every result must satisfy.
#pragma once

#include <optional>
#include <random>
#include <string>

#include "meshbrep/errors.hpp"
#include "meshbrep/extract.hpp"
#include "meshbrep/shell_checks.hpp"
#include "test_support.hpp"

namespace meshbrep::test {

// Deterministic small integers and reals (no std distributions: portable across libraries).
struct Rng {
    std::mt19937 gen;
    explicit Rng(unsigned seed) : gen(seed) {}
    std::uint32_t below(std::uint32_t n) { return static_cast<std::uint32_t>((std::uint64_t(gen()) * n) >> 32); }
    double unit() { return double(gen()) / 4294967296.0; }  // [0, 1)
};

inline std::string problems_of(const ExtractResult& r) {
    std::string s;
    for (const auto& p : r.verify.problems) s += p + "\n";
    return s;
}

// Invariants of every successful extraction beyond the verifier: the shell checks agree with the
// formulas (a closed, connected, orientable shell has chi = 2 - 2g) and each TF's MFs add up.
inline void check_result(const ExtractResult& r) {
    INFO(problems_of(r));
    REQUIRE(r.verify.ok());
    const Brep& b = r.brep;
    for (std::uint32_t s = 0; s < b.num_shells(); ++s) {
        const ShellCheck& c = b.shell_checks[ShellId(s)];
        CHECK(c.euler == c.mesh_vertices - c.mesh_edges + c.mesh_faces);
        if (c.genus) CHECK(c.euler == 2 - 2 * *c.genus - c.boundary_loops);
    }
    CHECK(r.conservation.on_faces == b.mesh.num_triangles());
}

// Runs F (an extraction); returns the result when it succeeded (and checks it), nothing when it
// threw InvalidInput (whose message must say something). Anything else fails the test.
template <class F>
std::optional<ExtractResult> attempt(F&& f) {
    try {
        ExtractResult r = f();
        check_result(r);
        return r;
    } catch (const InvalidInput& e) {
        CHECK(std::string(e.what()).size() > 10);
        return std::nullopt;
    }
}

inline PolygonSoup soup_of(const SurfaceMesh& m) {
    PolygonSoup s;
    s.points = m.points;
    for (const auto& t : m.triangles) s.polygons.push_row(t);
    return s;
}

// Every triangle with its own three corners (as STL stores them): welding must restore the mesh.
inline PolygonSoup unwelded_soup_of(const SurfaceMesh& m) {
    PolygonSoup s;
    for (const auto& t : m.triangles) {
        std::array<MeshVertexId, 3> c;
        for (int k = 0; k < 3; ++k) {
            c[k] = MeshVertexId(static_cast<std::uint32_t>(s.points.size()));
            s.points.push_back(m.points[t[k]]);
        }
        s.polygons.push_row(c);
    }
    return s;
}

// The mesh moved and scaled: p -> offset + scale * p.
inline SurfaceMesh transformed(SurfaceMesh m, double scale, Point offset) {
    for (Point& p : m.points)
        for (int a = 0; a < 3; ++a) p[a] = offset[a] + scale * p[a];
    return m;
}

inline double total_volume(const Brep& b) {
    double v = 0;
    for (double x : b.region_volume) v += x;
    return v;
}

}  // namespace meshbrep::test
