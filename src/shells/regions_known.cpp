// Shells and regions when the sides are known (paper §7.1, MAKE_TR / MAKE_TS): each TR's shells are
// the groups of its bounding TFs connected through shared MEs, each TF used `same` when its normal
// points out of the TR. O(#MF log #MF) (the MF edge keys are sorted once).
#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "meshbrep/errors.hpp"
#include "meshbrep/regions.hpp"
#include "meshbrep/shell_checks.hpp"

namespace meshbrep {
namespace {

// TF pairs that share an ME (each pair once, smaller TF first), as CSR adjacency. The MF sides are
// bucketed by their smaller vertex (a counting sort), each bucket sorted by the other vertex.
CsrList<FaceId, FaceId> face_neighbours(const Brep& brep) {
    const auto& mesh = brep.mesh;
    struct Side {
        std::uint32_t hi, face;
    };
    const std::size_t nv = mesh.num_vertices();
    std::vector<std::uint32_t> first(nv + 1, 0);
    for (MeshFaceId t : mesh.triangle_ids()) {
        const auto& tri = mesh.triangles[t];
        for (int k = 0; k < 3; ++k) ++first[std::min(tri[k].value, tri[(k + 1) % 3].value) + 1];
    }
    for (std::size_t v = 0; v < nv; ++v) first[v + 1] += first[v];
    std::vector<Side> sides(first[nv]);
    {
        std::vector<std::uint32_t> next(first.begin(), first.end() - 1);
        for (MeshFaceId t : mesh.triangle_ids()) {
            const auto& tri = mesh.triangles[t];
            const std::uint32_t f = brep.mesh_face_face[t].value;
            for (int k = 0; k < 3; ++k) {
                auto a = tri[k].value, b = tri[(k + 1) % 3].value;
                sides[next[std::min(a, b)]++] = {std::max(a, b), f};
            }
        }
    }
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
    for (std::size_t v = 0; v < nv; ++v) {
        const auto lo = sides.begin() + first[v], hi = sides.begin() + first[v + 1];
        std::sort(lo, hi, [](const Side& x, const Side& y) { return x.hi != y.hi ? x.hi < y.hi : x.face < y.face; });
        for (auto i = lo; i != hi;) {
            auto j = i + 1;
            while (j != hi && j->hi == i->hi) ++j;
            for (auto a = i; a != j; ++a)
                for (auto b = a + 1; b != j; ++b)
                    if (a->face != b->face) {
                        pairs.push_back({a->face, b->face});
                        pairs.push_back({b->face, a->face});
                    }
            i = j;
        }
    }
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    CsrList<FaceId, FaceId> adj;
    std::size_t p = 0;
    for (std::uint32_t f = 0; f < brep.num_faces(); ++f) {
        while (p < pairs.size() && pairs[p].first == f) adj.push_item(FaceId(pairs[p++].second));
        adj.close_row();
    }
    return adj;
}

bool bounds(const RegionPair& rp, RegionId r) { return rp.front == r || rp.back == r; }

}  // namespace

void make_regions_known(Brep& brep, const IdVector<RegionId, Tag>& region_tag,
                        const IdVector<RegionId, double>& region_volume) {
    const auto nr = static_cast<std::uint32_t>(region_tag.size());
    const auto nf = static_cast<std::uint32_t>(brep.num_faces());
    if (region_volume.size() != nr) throw InvalidInput("regions: volumes do not match the region count");
    if (brep.mesh_face_face.size() != brep.mesh.num_triangles())
        throw InvalidInput("regions: the mesh triangles are not all classified on TFs");

    // TFs bounding each TR, ascending (a TF with the same TR on both sides is listed once).
    std::vector<std::uint32_t> count(nr + 1, 0);
    for (std::uint32_t f = 0; f < nf; ++f) {
        const auto& rp = brep.face_regions[FaceId(f)];
        for (RegionId r : {rp.front, rp.back}) {
            if (r.valid() && r.value >= nr)
                throw InvalidInput("regions: TF " + std::to_string(f) + " names region " + std::to_string(r.value) +
                                   " of " + std::to_string(nr));
        }
        if (rp.back.valid()) ++count[rp.back.value + 1];
        if (rp.front.valid() && rp.front != rp.back) ++count[rp.front.value + 1];
    }
    for (std::uint32_t r = 0; r < nr; ++r) count[r + 1] += count[r];
    std::vector<std::uint32_t> region_faces(count[nr]);
    {
        auto fill = count;
        for (std::uint32_t f = 0; f < nf; ++f) {
            const auto& rp = brep.face_regions[FaceId(f)];
            if (rp.back.valid()) region_faces[fill[rp.back.value]++] = f;
            if (rp.front.valid() && rp.front != rp.back) region_faces[fill[rp.front.value]++] = f;
        }
    }

    const auto adj = face_neighbours(brep);
    // visited[f] bit 0: seen while collecting the shells of its back region, bit 1: of its front one
    std::vector<std::uint8_t> visited(nf, 0);
    auto slot = [&](std::uint32_t f, RegionId r) -> std::uint8_t {
        return brep.face_regions[FaceId(f)].back == r ? 1 : 2;
    };

    brep.shell_uses.clear();
    brep.shell_region.clear();
    brep.region_shells.clear();
    std::vector<std::uint32_t> stack, members;
    for (std::uint32_t r = 0; r < nr; ++r) {  // MAKE_TR
        const RegionId region(r);
        std::vector<ShellId> shells;
        for (std::uint32_t i = count[r]; i < count[r + 1]; ++i) {
            const std::uint32_t seed = region_faces[i];
            if (visited[seed] & slot(seed, region)) continue;
            // MAKE_TS: flood over TFs bounding this TR, through shared MEs
            members.clear();
            stack.assign(1, seed);
            visited[seed] |= slot(seed, region);
            while (!stack.empty()) {
                std::uint32_t f = stack.back();
                stack.pop_back();
                members.push_back(f);
                for (FaceId g : adj[FaceId(f)]) {
                    if (!bounds(brep.face_regions[g], region) || (visited[g.value] & slot(g.value, region))) continue;
                    visited[g.value] |= slot(g.value, region);
                    stack.push_back(g.value);
                }
            }
            std::sort(members.begin(), members.end());
            for (std::uint32_t f : members) {
                const auto& rp = brep.face_regions[FaceId(f)];
                if (rp.back == region) brep.shell_uses.push_item({FaceId(f), false});  // normal points out
                if (rp.front == region) brep.shell_uses.push_item({FaceId(f), true});
            }
            shells.push_back(brep.shell_uses.close_row());
            brep.shell_region.push_back(region);
        }
        // the outer shell (largest enclosed volume) first, the others in order of their smallest TF
        if (shells.size() > 1) {
            std::size_t outer = 0;
            double best = shell_volume(brep, shells[0]);
            for (std::size_t k = 1; k < shells.size(); ++k) {
                double v = shell_volume(brep, shells[k]);
                if (v > best) best = v, outer = k;
            }
            std::rotate(shells.begin(), shells.begin() + outer, shells.begin() + outer + 1);
        }
        brep.region_shells.push_row(shells);
    }
    // renumber the shells in region order, outer shell first
    CsrList<ShellId, FaceUse> uses;
    IdVector<ShellId, RegionId> owner;
    CsrList<RegionId, ShellId> rows;
    for (RegionId r : IdRange<RegionId>(nr)) {  // brep.region_tag is set below
        for (ShellId s : brep.region_shells[r]) {
            rows.push_item(uses.push_row(brep.shell_uses[s]));
            owner.push_back(r);
        }
        rows.close_row();
    }
    brep.shell_uses = std::move(uses);
    brep.shell_region = std::move(owner);
    brep.region_shells = std::move(rows);
    brep.region_tag = region_tag;
    brep.region_volume = region_volume;
    check_shells(brep);
}

}  // namespace meshbrep
