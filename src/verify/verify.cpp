// Verifier of BRep invariants (paper §9): MF/TF classification, TF bounding MEs, TE chains,
// TVs, loops head to tail on their face, TEUs against the sides of bounding MEs, shells and regions
// when present. Reports at most a few problems per invariant. O(n log n) in the mesh size.
#include "meshbrep/verify.hpp"

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "meshbrep/orient.hpp"
#include "topology/surface_brep_util.hpp"

namespace meshbrep {

namespace {

class Problems {
public:
    explicit Problems(VerifyReport& r) : report_(r) {}
    // Records one problem of a kind; after kMax of a kind only the count is kept.
    void add(const std::string& kind, const std::string& what) {
        auto it = std::find_if(counts_.begin(), counts_.end(), [&](auto& c) { return c.first == kind; });
        if (it == counts_.end()) counts_.push_back({kind, 0}), it = counts_.end() - 1;
        if (++it->second <= kMax) report_.problems.push_back(kind + ": " + what);
    }
    void finish() {
        for (auto& [kind, n] : counts_)
            if (n > kMax) report_.problems.push_back(kind + ": " + std::to_string(n - kMax) + " more");
    }

private:
    static constexpr int kMax = 5;
    VerifyReport& report_;
    std::vector<std::pair<std::string, int>> counts_;
};

std::string s(std::uint64_t v) { return std::to_string(v); }

// Reports a table whose row count is not the expected one; false if any is not.
class Sizes {
public:
    explicit Sizes(Problems& bad) : bad_(bad) {}
    void operator()(const char* what, std::size_t have, std::size_t want) {
        if (have == want) return;
        bad_.add("table", std::string(what) + " has " + std::to_string(have) + " rows, expected " + std::to_string(want));
        ok_ = false;
    }
    bool ok() const { return ok_; }

private:
    Problems& bad_;
    bool ok_ = true;  // every table is checked (and reported), not just up to the first wrong one
};

// The shell and region tables (filled by the last stage).
bool shell_table_sizes(const Brep& b, Problems& bad) {
    Sizes size_is(bad);
    size_is("face_regions", b.face_regions.size(), b.face_mesh_faces.size());
    size_is("shell_uses", b.shell_uses.size(), b.num_shells());
    size_is("region_shells", b.region_shells.size(), b.num_regions());
    size_is("region_volume", b.region_volume.size(), b.num_regions());
    return size_is.ok();
}

// True when the MEs and the MFs' sides agree, all of what check_complex's loop over the sides
// tests: every side names an ME, lists its MF and has its ends. Checked in ME order instead (the
// MEs' rows read in order, each listed MF's sides and corners at random, where the loop over the
// sides reads each side's ME row at random: 3 scattered reads per side instead of 2 per listed
// MF): every listed MF has a side on its ME with the ME's ends, no ME lists an MF twice, and the
// MEs list as many MFs as there are sides. Each listed (ME, MF) is then the side of that MF on that
// ME, distinct listings are distinct sides, and as many as the sides: every side is listed.
// On the way, INNER[e] (ne entries) = 1 when ME e joins two compatible MFs of one TF: it lists two
// MFs, they run it in opposite directions (compatibly_oriented, from the same corners) and MFF
// (mesh_face_face, nf entries) puts them on one TF; only meaningful when true is returned.
bool mesh_edges_agree(const SurfaceMesh& mesh, const MeshEdges& E, const IdVector<MeshFaceId, FaceId>& mff,
                      std::vector<std::uint8_t>& inner) {
    const std::size_t nf = mesh.num_triangles(), ne = E.size();
    for (MeshFaceId f : mesh.triangle_ids())
        for (const MeshEdgeId e : E.face_edges[f])
            if (e.value >= ne) return false;
    std::size_t listed = 0;
    for (MeshEdgeId e : E.ends.ids()) {
        const auto& ends = E.ends[e];
        const auto fs = E.faces[e];
        listed += fs.size();
        unsigned forward = 0;  // bit j: listed MF j runs the ME from ends[0]
        for (std::size_t j = 0; j < fs.size(); ++j) {
            const MeshFaceId f = fs[j];
            if (f.value >= nf || (j > 0 && !(fs[j - 1] < f))) return false;
            const auto& fe = E.face_edges[f];
            const int k = fe[0] == e ? 0 : fe[1] == e ? 1 : fe[2] == e ? 2 : -1;
            if (k < 0) return false;
            const auto& t = mesh.triangles[f];
            const MeshVertexId a = t[k], c = t[(k + 1) % 3];
            if (ends[0] == a && ends[1] == c) forward |= j < 2 ? 1u << j : 0u;
            else if (!(ends[0] == c && ends[1] == a)) return false;
        }
        inner[e.value] = fs.size() == 2 && (forward == 1u || forward == 2u) && mff[fs[0]] == mff[fs[1]];
    }
    return listed == 3 * nf;
}

// Everything up to the loops; reads no shell or region table, nor face_regions (not even its size,
// which is num_faces(): the TF count here is face_mesh_faces'), so that it can run beside the
// stage that fills them. One step per entity kind, in the order the stages fill them.
class ComplexCheck {
public:
    ComplexCheck(const Brep& b, Problems& bad)
        : b(b), bad(bad), mesh(b.mesh), E(b.mesh_edges), nf(mesh.num_triangles()), ne(E.size()),
          nv(mesh.num_vertices()), ntf(b.face_mesh_faces.size()), nte(b.num_edges()), ntv(b.num_vertices()),
          ntl(b.num_loops()) {}

    // False when the rest cannot be checked safely.
    bool run(bool with_shell_sizes) {
        if (!table_sizes(with_shell_sizes)) return false;
        mesh_edges();
        if (!faces()) return false;
        bounding_edges();
        vertices();
        edges();
        loops();
        return true;
    }

private:
    // Row counts of every table; without them nothing else can be checked safely.
    bool table_sizes(bool with_shell_sizes) {
        Sizes size_is(bad);
        size_is("mesh_edges.face_edges", E.face_edges.size(), nf);
        size_is("mesh_edges.faces", E.faces.size(), ne);
        size_is("mesh_face_face", b.mesh_face_face.size(), nf);
        size_is("mesh_edge_edge", b.mesh_edge_edge.size(), ne);
        size_is("mesh_vertex_vertex", b.mesh_vertex_vertex.size(), nv);
        size_is("face_loops", b.face_loops.size(), ntf);
        size_is("face_bounding_edges", b.face_bounding_edges.size(), ntf);
        size_is("face_surface_tag", b.face_surface_tag.size(), ntf);
        size_is("edge_chain", b.edge_chain.size(), nte);
        size_is("edge_mesh_edges", b.edge_mesh_edges.size(), nte);
        size_is("loop_uses", b.loop_uses.size(), ntl);
        const bool shell_sizes = !with_shell_sizes || shell_table_sizes(b, bad);
        return size_is.ok() && shell_sizes;
    }

    void mesh_edges() {
        // Mesh edges against the triangles: when the check in ME order finds them agreeing, the loop
        // over the MFs' sides would find nothing; only otherwise does it run, to name the problems.
        inner_edge.assign(ne, 0);
        agree = mesh_edges_agree(mesh, E, b.mesh_face_face, inner_edge);
        if (!agree) {
            for (std::uint32_t f = 0; f < nf; ++f) {
                const auto& t = mesh.triangles[MeshFaceId(f)];
                for (int k = 0; k < 3; ++k) {
                    const MeshEdgeId e = E.face_edges[MeshFaceId(f)][k];
                    if (e.value >= ne) { bad.add("mesh edges", "MF " + s(f) + " side " + std::to_string(k) + " has no ME"); continue; }
                    const auto& ends = E.ends[e];
                    const MeshVertexId a = t[k], c = t[(k + 1) % 3];
                    if (!((ends[0] == a && ends[1] == c) || (ends[0] == c && ends[1] == a)))
                        bad.add("mesh edges", "MF " + s(f) + " side " + std::to_string(k) + " is not ME " + s(e.value));
                    const auto fs = E.faces[e];
                    if (std::find(fs.begin(), fs.end(), MeshFaceId(f)) == fs.end())
                        bad.add("mesh edges", "ME " + s(e.value) + " does not list its MF " + s(f));
                }
            }
        }
    }

    // MF -> TF classification; false when an MF is on no TF, which the later steps index by.
    bool faces() {
        // Every MF on exactly one TF, and the TF lists it.
        std::vector<std::uint32_t> seen(nf, 0);
        for (std::uint32_t t = 0; t < ntf; ++t) {
            if (b.face_mesh_faces.row_size(FaceId(t)) == 0) bad.add("faces", "TF " + s(t) + " has no MF");
            for (MeshFaceId f : b.face_mesh_faces[FaceId(t)]) {
                if (f.value >= nf) { bad.add("faces", "TF " + s(t) + " lists MF " + s(f.value) + " of " + std::to_string(nf)); continue; }
                ++seen[f.value];
                if (b.mesh_face_face[f] != FaceId(t))
                    bad.add("faces", "TF " + s(t) + " lists MF " + s(f.value) + " classified on TF " + s(b.mesh_face_face[f].value));
            }
        }
        bool classified = true;
        for (std::uint32_t f = 0; f < nf; ++f) {
            if (seen[f] != 1) bad.add("faces", "MF " + s(f) + " is listed by " + s(seen[f]) + " TFs");
            if (b.mesh_face_face[MeshFaceId(f)].value >= ntf) {
                bad.add("faces", "MF " + s(f) + " is on no TF");
                classified = false;
            }
        }
        return classified;
    }

    void bounding_edges() {
        // Bounding MEs: exactly the MEs that do not join two compatible MFs of one TF; the TF has an MF on it.
        bounding.assign(ne, 0);
        for (std::uint32_t t = 0; t < ntf; ++t) {
            for (MeshEdgeId e : b.face_bounding_edges[FaceId(t)]) {
                if (e.value >= ne) { bad.add("faces", "TF " + s(t) + " is bounded by ME " + s(e.value) + " of " + std::to_string(ne)); continue; }
                bounding[e.value] = 1;
                const auto fs = E.faces[e];
                if (std::none_of(fs.begin(), fs.end(), [&](MeshFaceId f) { return b.mesh_face_face[f] == FaceId(t); }))
                    bad.add("faces", "TF " + s(t) + " is bounded by ME " + s(e.value) + " that none of its MFs has");
            }
        }
        for (std::uint32_t i = 0; i < ne; ++i) {
            const MeshEdgeId e(i);
            const auto fs = E.faces[e];
            const bool inner = agree ? inner_edge[i] != 0
                                     : fs.size() == 2 && b.mesh_face_face[fs[0]] == b.mesh_face_face[fs[1]] &&
                                           compatibly_oriented(mesh, E, e, fs[0], fs[1]);
            if (!bounding[i]) {
                if (!inner) bad.add("faces", "ME " + s(i) + " separates MFs of different TFs (or incompatible ones) but bounds no TF");
                continue;
            }
            // A bounding ME bounds every TF it touches.
            for (MeshFaceId f : fs) {
                const auto row = b.face_bounding_edges[b.mesh_face_face[f]];
                if (std::find(row.begin(), row.end(), e) == row.end())
                    bad.add("faces", "ME " + s(i) + " bounds TFs but not TF " + s(b.mesh_face_face[f].value) + " of its MF " + s(f.value));
            }
        }
    }

    void vertices() {
        // TVs.
        for (VertexId v : IdRange<VertexId>(ntv)) {
            const MeshVertexId mv = b.vertex_mesh_vertex[v];
            if (mv.value >= nv || b.mesh_vertex_vertex[mv] != v)
                bad.add("vertices", "TV " + s(v.value) + " and its MV " + s(mv.value) + " do not refer to each other");
        }
        std::size_t tv_count = 0;
        for (MeshVertexId v : IdRange<MeshVertexId>(nv)) tv_count += b.mesh_vertex_vertex[v].valid();
        if (tv_count != ntv) bad.add("vertices", std::to_string(tv_count) + " MVs are TVs, but there are " + std::to_string(ntv) + " TVs");
    }

    void edges() {
        // TEs: chains contiguous along their MEs, bounded by TVs at the ends only, every bounding ME on one TE.
        std::vector<std::uint32_t> on_te(ne, 0);
        std::vector<std::uint32_t> tv_used(ntv, 0);
        for (std::uint32_t t = 0; t < nte; ++t) {
            const EdgeId te(t);
            const auto chain = b.edge_chain[te];
            const auto mes = b.edge_mesh_edges[te];
            if (mes.empty() || chain.size() != mes.size() + 1) {
                bad.add("edges", "TE " + s(t) + " has " + std::to_string(chain.size()) + " MVs for " + std::to_string(mes.size()) + " MEs");
                continue;
            }
            const auto ends = b.edge_ends[te];
            if (!ends[0].valid() || !ends[1].valid() || ends[0].value >= ntv || ends[1].value >= ntv ||
                b.vertex_mesh_vertex[ends[0]] != chain.front() || b.vertex_mesh_vertex[ends[1]] != chain.back()) {
                bad.add("edges", "TE " + s(t) + " does not start and end at its TVs");
            } else {
                ++tv_used[ends[0].value], ++tv_used[ends[1].value];
            }
            for (std::size_t j = 0; j < mes.size(); ++j) {
                const MeshEdgeId e = mes[j];
                if (e.value >= ne) { bad.add("edges", "TE " + s(t) + " lists ME " + s(e.value)); continue; }
                ++on_te[e.value];
                if (b.mesh_edge_edge[e] != te) bad.add("edges", "TE " + s(t) + " lists ME " + s(e.value) + " classified on TE " + s(b.mesh_edge_edge[e].value));
                const auto& me = E.ends[e];
                const MeshVertexId p = chain[j], q = chain[j + 1];
                if (!((me[0] == p && me[1] == q) || (me[0] == q && me[1] == p)))
                    bad.add("edges", "TE " + s(t) + " is not contiguous at ME " + s(e.value) + " (position " + std::to_string(j) + ")");
                if (j > 0 && p.value < nv && b.mesh_vertex_vertex[p].valid())
                    bad.add("edges", "TE " + s(t) + " passes through TV " + s(b.mesh_vertex_vertex[p].value));
            }
        }
        for (std::uint32_t i = 0; i < ne; ++i) {
            if (bounding[i] && on_te[i] != 1) bad.add("edges", "bounding ME " + s(i) + " is on " + s(on_te[i]) + " TEs");
            if (!bounding[i] && (on_te[i] || b.mesh_edge_edge[MeshEdgeId(i)].valid())) bad.add("edges", "ME " + s(i) + " inside a TF is on a TE");
        }
        for (std::uint32_t v = 0; v < ntv; ++v)
            if (!tv_used[v]) bad.add("vertices", "TV " + s(v) + " bounds no TE");
    }

    void loops() {
        // Loops: on their face, head to tail, closed; face_loops agrees with loop_face.
        std::vector<std::uint32_t> loop_listed(ntl, 0);
        for (std::uint32_t t = 0; t < ntf; ++t)
            for (LoopId l : b.face_loops[FaceId(t)]) {
                if (l.value >= ntl) { bad.add("loops", "TF " + s(t) + " lists TL " + s(l.value)); continue; }
                ++loop_listed[l.value];
                if (b.loop_face[l] != FaceId(t)) bad.add("loops", "TF " + s(t) + " lists TL " + s(l.value) + " of TF " + s(b.loop_face[l].value));
            }
        auto use_tail = [&](EdgeUse u) { return b.edge_ends[u.edge][u.reversed ? 1 : 0]; };
        auto use_head = [&](EdgeUse u) { return b.edge_ends[u.edge][u.reversed ? 0 : 1]; };
        // Directed sides used by the loops, as keys (TF, ME, direction): direction 0 = from ends[0].
        auto key = [](std::uint32_t tf, std::uint32_t me, bool backward) {
            return (std::uint64_t{tf} << 33) | (std::uint64_t{me} << 1) | (backward ? 1u : 0u);
        };
        std::vector<std::uint64_t> loop_sides, mesh_sides;
        for (std::uint32_t l = 0; l < ntl; ++l) {
            const LoopId tl(l);
            if (loop_listed[l] != 1) bad.add("loops", "TL " + s(l) + " is listed by " + s(loop_listed[l]) + " TFs");
            const auto uses = b.loop_uses[tl];
            if (uses.empty()) { bad.add("loops", "TL " + s(l) + " has no TEU"); continue; }
            if (b.loop_face[tl].value >= ntf) { bad.add("loops", "TL " + s(l) + " is on no TF"); continue; }
            bool valid = true;
            for (EdgeUse u : uses) valid = valid && u.edge.value < nte && b.edge_ends[u.edge][0].value < ntv && b.edge_ends[u.edge][1].value < ntv;
            if (!valid) { bad.add("loops", "TL " + s(l) + " uses a TE that does not exist"); continue; }
            for (std::size_t j = 0; j < uses.size(); ++j) {
                const EdgeUse u = uses[j], n = uses[(j + 1) % uses.size()];
                if (use_head(u) != use_tail(n))
                    bad.add("loops", "TL " + s(l) + ": TEU " + std::to_string(j) + " (TE " + s(u.edge.value) + ") ends at TV " +
                                         s(use_head(u).value) + ", the next starts at TV " + s(use_tail(n).value));
                const auto chain = b.edge_chain[u.edge];
                const auto mes = b.edge_mesh_edges[u.edge];
                if (chain.size() != mes.size() + 1) continue;
                for (std::size_t i = 0; i < mes.size(); ++i) {
                    const MeshVertexId from = u.reversed ? chain[i + 1] : chain[i];
                    loop_sides.push_back(key(b.loop_face[tl].value, mes[i].value, from != E.ends[mes[i]][0]));
                }
            }
        }
        // Every TEU accounts for one side of one bounding ME of its TF, in that MF's corner order, and
        // every such side is used once.
        for (MeshFaceId f : IdRange<MeshFaceId>(nf)) {
            for (int k = 0; k < 3; ++k) {
                const MeshEdgeId e = E.face_edges[f][k];
                if (e.value >= ne || !bounding[e.value]) continue;
                const MeshVertexId from = mesh.triangles[f][k];
                mesh_sides.push_back(key(b.mesh_face_face[f].value, e.value, from != E.ends[e][0]));
            }
        }
        std::sort(loop_sides.begin(), loop_sides.end());
        std::sort(mesh_sides.begin(), mesh_sides.end());
        if (loop_sides != mesh_sides) {
            std::vector<std::uint64_t> extra, missing;
            std::set_difference(loop_sides.begin(), loop_sides.end(), mesh_sides.begin(), mesh_sides.end(), std::back_inserter(extra));
            std::set_difference(mesh_sides.begin(), mesh_sides.end(), loop_sides.begin(), loop_sides.end(), std::back_inserter(missing));
            for (auto k : extra) bad.add("loops", "TF " + s(k >> 33) + " uses ME " + s((k >> 1) & 0xffffffffu) + " in a direction no MF side of it has (or too often)");
            for (auto k : missing) bad.add("loops", "TF " + s(k >> 33) + ": a side of ME " + s((k >> 1) & 0xffffffffu) + " is used by no TEU");
        }
    }

    const Brep& b;
    Problems& bad;
    const SurfaceMesh& mesh;
    const MeshEdges& E;
    const std::size_t nf, ne, nv, ntf, nte, ntv, ntl;
    bool agree = false;                    // the MEs agree with the triangles
    std::vector<std::uint8_t> inner_edge;  // per ME, when they agree: inside a TF
    std::vector<std::uint8_t> bounding;    // per ME: bounds a TF
};

bool check_complex(const Brep& b, Problems& bad, bool with_shell_sizes) {
    return ComplexCheck(b, bad).run(with_shell_sizes);
}

// Shells and regions, when filled.
void check_shells_regions(const Brep& b, Problems& bad) {
    const std::size_t ntf = b.num_faces();
    const std::size_t nts = b.num_shells(), ntr = b.num_regions();
    if (nts || ntr) {
        std::vector<std::uint32_t> side_use(2 * ntf, 0);
        for (std::uint32_t sh = 0; sh < nts; ++sh) {
            const ShellId ts(sh);
            if (b.shell_uses.row_size(ts) == 0) bad.add("shells", "TS " + s(sh) + " uses no TF");
            for (FaceUse u : b.shell_uses[ts]) {
                if (u.face.value >= ntf) { bad.add("shells", "TS " + s(sh) + " uses TF " + s(u.face.value) + " that does not exist"); continue; }
                if (++side_use[2 * u.face.value + u.reversed] == 2)
                    bad.add("shells", "side " + std::string(u.reversed ? "back" : "front") + " of TF " + s(u.face.value) + " is used by two shells");
            }
            const RegionId r = b.shell_region[ts];
            if (r.valid()) {
                if (r.value >= ntr) { bad.add("shells", "TS " + s(sh) + " bounds TR " + s(r.value) + " that does not exist"); continue; }
                const auto row = b.region_shells[r];
                if (std::find(row.begin(), row.end(), ts) == row.end())
                    bad.add("shells", "TS " + s(sh) + " bounds TR " + s(r.value) + ", which does not list it");
            }
        }
        for (std::uint32_t ri = 0; ri < ntr; ++ri)
            for (ShellId ts : b.region_shells[RegionId(ri)]) {
                if (ts.value >= nts) bad.add("regions", "TR " + s(ri) + " lists TS " + s(ts.value) + " that does not exist");
                else if (b.shell_region[ts] != RegionId(ri))
                    bad.add("regions", "TR " + s(ri) + " lists TS " + s(ts.value) + " of TR " + s(b.shell_region[ts].value));
            }
        for (std::uint32_t t = 0; t < ntf; ++t) {
            const RegionPair p = b.face_regions[FaceId(t)];
            if ((p.front.valid() && p.front.value >= ntr) || (p.back.valid() && p.back.value >= ntr))
                bad.add("regions", "TF " + s(t) + " faces a TR that does not exist");
        }
    }
}

}  // namespace

VerifyReport verify(const Brep& brep) {
    VerifyReport report;
    Problems bad(report);
    if (check_complex(brep, bad, true)) check_shells_regions(brep, bad);
    bad.finish();
    return report;
}

struct SplitVerifier::State {
    VerifyReport report;
    Problems bad{report};
    bool complex_ok = false;
};

SplitVerifier::SplitVerifier() : state_(std::make_unique<State>()) {}
SplitVerifier::~SplitVerifier() = default;

void SplitVerifier::complex(const Brep& brep) { state_->complex_ok = check_complex(brep, state_->bad, false); }

VerifyReport SplitVerifier::finish(const Brep& brep) {
    if (state_->complex_ok && shell_table_sizes(brep, state_->bad)) check_shells_regions(brep, state_->bad);
    state_->bad.finish();
    return std::move(state_->report);
}

}  // namespace meshbrep
