// The body of every fuzz harness, shared by the libFuzzer executables (fuzz/fuzz_*.cpp)
// and the regression test (tests/robust/test_fuzz_regress.cpp), so both run the identical function on a
// file. Cost: one read (and, for `extract`, one extraction) of the input bytes.
//
// Rule: IoError and InvalidInput are expected outcomes and are swallowed here. Anything else is a
// finding and leaves the function: another exception type (std::bad_alloc, std::out_of_range, ...),
// a Finding (a reader returned a mesh breaking its own invariants, or extract returned a BRep that
// fails verify), and of course any crash or sanitizer report. libFuzzer turns an escaping exception
// into an abort (a crash artifact); the regression test reports it as a failure.
#pragma once

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "io/read/readers.hpp"
#include "meshbrep/errors.hpp"
#include "meshbrep/extract.hpp"
#include "meshbrep/verify.hpp"

namespace meshbrep::fuzz {

// A result that breaks an invariant the library promises (never thrown by the library itself).
class Finding : public std::logic_error {
public:
    using std::logic_error::logic_error;
};

// ---- invariants of a reader's output (mesh.hpp) ----

inline void check_points(const IdVector<MeshVertexId, Point>& points) {
    for (std::uint32_t i = 0; i < points.size(); ++i)
        for (double c : points[MeshVertexId(i)])
            if (!std::isfinite(c)) throw Finding("point " + std::to_string(i) + " has a non-finite coordinate");
}

template <class I>
void check_csr(const CsrList<I, MeshVertexId>& csr, std::size_t num_points, const char* what) {
    const auto& off = csr.offsets();
    if (off.empty() || off.front() != 0 || off.back() != csr.items().size())
        throw Finding(std::string(what) + ": CSR offsets do not span the items");
    for (std::size_t i = 1; i < off.size(); ++i)
        if (off[i] < off[i - 1]) throw Finding(std::string(what) + ": CSR offsets decrease at row " + std::to_string(i - 1));
    for (MeshVertexId v : csr.items())
        if (v.value >= num_points)
            throw Finding(std::string(what) + ": node " + std::to_string(v.value) + " out of range (" +
                          std::to_string(num_points) + " points)");
}

inline void check_soup(const PolygonSoup& s) {
    check_points(s.points);
    check_csr(s.polygons, s.points.size(), "polygons");
    for (std::uint32_t p = 0; p < s.polygons.size(); ++p)
        if (s.polygons.row_size(PolygonId(p)) < 3) throw Finding("polygon " + std::to_string(p) + " has fewer than 3 corners");
    if (!s.polygon_tag.empty() && s.polygon_tag.size() != s.polygons.size())
        throw Finding("polygon tags for " + std::to_string(s.polygon_tag.size()) + " of " +
                      std::to_string(s.polygons.size()) + " polygons");
}

inline void check_volume(const VolumeMesh& m) {
    check_points(m.points);
    check_csr(m.cell_nodes, m.points.size(), "cells");
    check_csr(m.facet_nodes, m.points.size(), "facets");
    if (m.cell_nodes.size() != m.num_cells() || m.cell_tag.size() != m.num_cells())
        throw Finding("cell tables of different lengths");
    for (std::uint32_t c = 0; c < m.num_cells(); ++c)
        if (m.cell_nodes.row_size(CellId(c)) != static_cast<std::size_t>(corner_count(m.cell_type[CellId(c)])))
            throw Finding("cell " + std::to_string(c) + " has the wrong number of corners for its type");
    if (m.facet_nodes.size() != m.num_facets()) throw Finding("facet tables of different lengths");
    for (std::uint32_t f = 0; f < m.num_facets(); ++f) {
        auto n = m.facet_nodes.row_size(FacetId(f));
        if (n != 3 && n != 4) throw Finding("facet " + std::to_string(f) + " has " + std::to_string(n) + " corners");
    }
}

inline void check_input(const MeshInput& in) {
    if (const auto* s = std::get_if<PolygonSoup>(&in.mesh)) check_soup(*s);
    else check_volume(std::get<VolumeMesh>(in.mesh));
}

using Reader = MeshInput (*)(const std::string&, std::string_view, const ReadOptions&);

// One reader on the bytes, then the invariants of what it returned.
inline void read_one(Reader reader, const std::string& file, std::string_view data) {
    try {
        check_input(reader(file, data, {}));
    } catch (const IoError&) {
    } catch (const InvalidInput&) {
    }
}

// ---- TetGen: the input is X.node, optionally followed by "#@ele" and "#@face" lines that start
// the sibling files ('#' starts a TetGen comment, so a whole input is still a valid .node). The
// siblings go to a private directory, since read_tetgen loads them by name. ----

inline const std::filesystem::path& tetgen_dir() {
    static const std::filesystem::path dir = [] {
        std::string tmpl = (std::filesystem::temp_directory_path() / "meshbrep-fuzz-XXXXXX").string();
        if (!mkdtemp(tmpl.data())) throw std::runtime_error("fuzz: cannot create a temporary directory");
        static std::string to_remove = tmpl;
        std::atexit([] {
            std::error_code ec;
            std::filesystem::remove_all(to_remove, ec);
        });
        return std::filesystem::path(tmpl);
    }();
    return dir;
}

inline void put_file(const std::filesystem::path& p, std::string_view text, bool present) {
    std::error_code ec;
    std::filesystem::remove(p, ec);
    std::filesystem::remove(p.string() + ".gz", ec);
    if (!present) return;
    std::ofstream(p, std::ios::binary).write(text.data(), static_cast<std::streamsize>(text.size()));
}

inline void tetgen(std::string_view data) {
    auto cut = [&](std::string_view marker) {
        auto at = data.find(marker);
        return at == std::string_view::npos ? data.size() : at;
    };
    const std::size_t ele_at = cut("#@ele"), face_at = cut("#@face");
    auto part = [&](std::size_t from) {
        if (from >= data.size()) return std::string_view{};
        std::size_t to = data.size();
        for (std::size_t m : {ele_at, face_at})
            if (m > from && m < to) to = m;
        return data.substr(from, to - from);
    };
    const auto& dir = tetgen_dir();
    put_file(dir / "f.ele", part(ele_at), ele_at < data.size());
    put_file(dir / "f.face", part(face_at), face_at < data.size());
    read_one(io::read_tetgen, (dir / "f.node").string(), part(0));
}

// ---- extract: a small surface file (format by content) -> extract_soup -> verify, in input and Morton order ----

inline Reader surface_reader(std::string_view data) {
    auto starts = [&](std::string_view w) { return data.substr(0, w.size()) == w; };
    if (starts("ply")) return io::read_ply;
    if (starts("OFF") || starts("COFF") || starts("NOFF") || starts("STOFF")) return io::read_off;
    if (starts("solid") || data.size() >= 84) {
        // ASCII "solid" or the binary size rule 84 + 50n
        std::uint32_t n = 0;
        if (data.size() >= 84) std::memcpy(&n, data.data() + 80, 4);
        if (starts("solid") || 84 + 50 * std::uint64_t(n) == data.size()) return io::read_stl;
    }
    return io::read_obj;
}

inline constexpr std::size_t kExtractMaxBytes = 1 << 16;       // "small surfaces"
inline constexpr std::size_t kExtractMaxCorners = 1 << 13;

inline void extract(std::string_view data) {
    if (data.size() > kExtractMaxBytes) return;
    try {
        MeshInput in = surface_reader(data)("fuzz", data, {});
        check_input(in);
        const auto& soup = std::get<PolygonSoup>(in.mesh);
        if (soup.polygons.items().size() > kExtractMaxCorners) return;
        ExtractResult r = extract_soup(soup);
        if (!r.verify.ok()) throw Finding("extract: verify failed: " + r.verify.problems.front());
        VerifyReport again = verify(r.brep);
        if (!again.ok()) throw Finding("verify of the returned BRep failed: " + again.problems.front());
        // the same in Morton order: verified, the same triangles kept, each mapped to a polygon
        ExtractOptions morton;
        morton.order = TriangleOrder::morton;
        ExtractResult m = extract_soup(soup, morton);
        if (!m.verify.ok()) throw Finding("extract --order morton: verify failed: " + m.verify.problems.front());
        if (m.brep.mesh.num_triangles() != r.brep.mesh.num_triangles() || m.triangle_polygon.size() != m.brep.mesh.num_triangles())
            throw Finding("extract --order morton kept " + std::to_string(m.brep.mesh.num_triangles()) + " triangles, not " +
                          std::to_string(r.brep.mesh.num_triangles()));
    } catch (const IoError&) {
    } catch (const InvalidInput&) {
    }
}

// ---- the table: harness name -> body ----

inline void stl(std::string_view d) { read_one(io::read_stl, "fuzz.stl", d); }
inline void obj(std::string_view d) { read_one(io::read_obj, "fuzz.obj", d); }
inline void off(std::string_view d) { read_one(io::read_off, "fuzz.off", d); }
inline void ply(std::string_view d) { read_one(io::read_ply, "fuzz.ply", d); }
inline void msh(std::string_view d) { read_one(io::read_msh, "fuzz.msh", d); }
inline void medit(std::string_view d) { read_one(io::read_medit, "fuzz.mesh", d); }
inline void meshb(std::string_view d) { read_one(io::read_meshb, "fuzz.meshb", d); }
inline void mfem(std::string_view d) { read_one(io::read_mfem, "fuzz.mesh", d); }
inline void vtk(std::string_view d) { read_one(io::read_vtk, "fuzz.vtk", d); }
inline void vtu(std::string_view d) { read_one(io::read_vtu, "fuzz.vtu", d); }
inline void abaqus(std::string_view d) { read_one(io::read_abaqus, "fuzz.inp", d); }

struct Harness {
    const char* name;
    void (*run)(std::string_view data);
};

inline constexpr Harness kHarnesses[] = {
    {"stl", stl},   {"obj", obj},   {"off", off}, {"ply", ply}, {"msh", msh},       {"medit", medit},
    {"meshb", meshb}, {"mfem", mfem}, {"vtk", vtk}, {"vtu", vtu}, {"abaqus", abaqus}, {"tetgen", tetgen},
    {"extract", extract},
};

inline std::string_view bytes(const std::uint8_t* data, std::size_t size) {
    return {reinterpret_cast<const char*>(data), size};
}

}  // namespace meshbrep::fuzz

// The libFuzzer entry point of harness NAME (one line per fuzz/fuzz_NAME.cpp).
#define MESHBREP_FUZZ_ENTRY(NAME)                                                      \
    extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) { \
        meshbrep::fuzz::NAME(meshbrep::fuzz::bytes(data, size));                        \
        return 0;                                                                       \
    }
