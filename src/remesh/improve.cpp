// Tet improvement after TetGen (improve.hpp). The quality of a tet is the smallest sine of its six
// dihedral angles: small both for a small angle and for one near 180 degrees, so slivers, caps,
// needles and wedges all score low (Klingner & Shewchuk 2007, section 2). Every operation is
// local and accepted only when it raises the smallest quality of the tets it replaces or moves, so
// the mesh's smallest quality never drops:
// - edge removal: the n = 3..7 tets around an inside edge replaced by the 2(n - 2) tets of the
//   best triangulation of the ring (dynamic programming over the ring polygon, Shewchuk 2002,
//   "Two discrete optimization algorithms for the topological improvement of tetrahedral
//   meshes"); n = 3 is the 3-2 flip;
// - face removal: the 2-3 flip of an inside face;
// - smoothing: an inside point moved along the gradient of its worst tet's quality (a line search
//   on the smallest quality of its star), or to the centroid of its neighbours, then a compass
//   search where the gradients of its worst tets pull against each other;
// - collapse: an inside point that the above leave bad moved onto a neighbour and removed;
// - insertion: an inside edge of a tet that the above leave bad split at its midpoint, the new
//   point smoothed (undone unless it pays).
// Each replacement is checked to keep the volume of what it replaces (to rounding), so a wrong
// ring can never turn into overlapping tets.
#include "remesh/improve.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <unordered_set>

#include "remesh/tet_quality.hpp"
#include "util/small_sort.hpp"
#include "util/vec3.hpp"

namespace meshbrep::detail {

double min_dihedral_sine(const Point& a, const Point& b, const Point& c, const Point& d) {
    const Point ab = sub(b, a), ac = sub(c, a), ad = sub(d, a), bc = sub(c, b), bd = sub(d, b), cd = sub(d, c);
    const double v6 = dot(ab, cross(ac, ad));
    if (!(v6 > 0)) return -1;
    // Twice the face areas, faces opposite a, b, c, d.
    const double fa = norm(cross(bc, bd)), fb = norm(cross(ac, ad)), fc = norm(cross(ab, ad)), fd = norm(cross(ab, ac));
    // sin of the dihedral angle at edge e = 3 V |e| / (2 A1 A2) = 6V |e| / (|2 A1| |2 A2|) with the
    // two faces on e (those opposite the edge's other two corners).
    const double s[6] = {norm(ab) / (fc * fd), norm(ac) / (fb * fd), norm(ad) / (fb * fc),
                         norm(bc) / (fa * fd), norm(bd) / (fa * fc), norm(cd) / (fa * fb)};
    return v6 * *std::min_element(s, s + 6);
}

namespace {

using Tet = std::array<std::uint32_t, 4>;

struct TriangleHash {
    std::size_t operator()(const std::array<std::uint32_t, 3>& t) const {
        return std::size_t((std::uint64_t(t[0]) * 0x9E3779B97F4A7C15ull) ^ (std::uint64_t(t[1]) * 0xC2B2AE3D27D4EB4Full) ^
                           (std::uint64_t(t[2]) * 0x165667B19E3779F9ull));
    }
};

double det4(const Point& a, const Point& b, const Point& c, const Point& d) {
    return dot(sub(b, a), cross(sub(c, a), sub(d, a)));
}

class Improver {
public:
    Improver(std::vector<Point>& p, std::vector<MeshVertexId>& nodes, std::vector<double>& region,
             const std::vector<MeshVertexId>& triangles, const ImproveOptions& o)
        : P_(p), region_(region), goal_(std::sin(o.min_dihedral * M_PI / 180)), goal_deg_(o.min_dihedral),
          max_radius_edge_(o.max_radius_edge), passes_(o.passes) {
        const std::size_t nt = nodes.size() / 4;
        T_.resize(nt);
        for (std::size_t t = 0; t < nt; ++t)
            for (int k = 0; k < 4; ++k) T_[t][k] = nodes[4 * t + k].value;
        if (region_.size() != nt) region_.assign(nt, 0.0);
        // The radius-edge limit holds where TetGen met it; where its kept boundary forced tets over
        // it, the dihedral bound alone rules (a ratio already broken is not worth a sliver).
        if (max_radius_edge_ > 0)
            for (const Tet& t : T_)
                if (tet_quality(P_[t[0]], P_[t[1]], P_[t[2]], P_[t[3]]).radius_edge > max_radius_edge_) {
                    max_radius_edge_ = 0;
                    break;
                }
        q_.resize(nt);
        for (std::size_t t = 0; t < nt; ++t) q_[t] = quality(T_[t]);
        fixed_.assign(P_.size(), 0);
        for (std::size_t i = 0; i + 2 < triangles.size(); i += 3) {
            const std::uint32_t a = triangles[i].value, b = triangles[i + 1].value, c = triangles[i + 2].value;
            fixed_[a] = fixed_[b] = fixed_[c] = 1;
            faces_.insert(sorted3(a, b, c));
            edges_.insert(edge_key(a, b));
            edges_.insert(edge_key(b, c));
            edges_.insert(edge_key(a, c));
        }
    }

    ImproveStats run() {
        ImproveStats st;
        st.bound = goal_deg_;
        st.min_sine_before = min_quality();
        st.bad_before = count_bad();
        if (st.bad_before) {
            build_stars();
            for (int pass = 0; pass < passes_; ++pass) {
                std::vector<std::uint32_t> bad;
                for (std::uint32_t t = 0; t < T_.size(); ++t)
                    if (alive(t) && q_[t] < goal_) bad.push_back(t);
                std::sort(bad.begin(), bad.end(), [&](auto x, auto y) { return q_[x] < q_[y]; });
                std::size_t changed = 0;
                for (std::uint32_t t : bad)
                    if (alive(t) && q_[t] < goal_) changed += improve(t, st);
                ++st.passes;
                if (!changed) break;
            }
        }
        st.min_sine_after = min_quality();
        st.bad_after = count_bad();
        for (std::uint32_t t = 0; t < T_.size(); ++t)
            if (alive(t) && q_[t] < goal_ && std::all_of(T_[t].begin(), T_[t].end(), [&](auto v) { return fixed_[v]; }))
                ++st.bad_fixed_corners;
        if (st.bad_after) wedges(st);
        return st;
    }

    // The body's own angle at each edge of the triangles, per region: the sum of the dihedral angles
    // its tets there have. A tet on an edge whose angle is under the bound cannot meet it, whatever
    // the mesh: the smallest such angle, and the bad tets that have one (after the improvement).
    void wedges(ImproveStats& st) const {
        struct KeyHash {
            std::size_t operator()(const std::pair<std::uint64_t, double>& k) const {
                return std::hash<std::uint64_t>()(k.first) ^ std::hash<double>()(k.second);
            }
        };
        std::unordered_map<std::pair<std::uint64_t, double>, double, KeyHash> angle;
        static constexpr int kEdges[6][4] = {{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2}, {1, 2, 0, 3}, {1, 3, 0, 2}, {2, 3, 0, 1}};
        auto each_boundary_edge = [&](std::uint32_t t, auto&& f) {
            const Tet& x = T_[t];
            for (const auto& e : kEdges) {
                const std::uint64_t key = edge_key(x[e[0]], x[e[1]]);
                if (edges_.count(key)) f(std::make_pair(key, region_[t]), dihedral(x[e[0]], x[e[1]], x[e[2]], x[e[3]]));
            }
        };
        for (std::uint32_t t = 0; t < T_.size(); ++t)
            if (alive(t)) each_boundary_edge(t, [&](const auto& k, double a) { angle[k] += a; });
        st.smallest_wedge = 360;
        for (const auto& [k, a] : angle) st.smallest_wedge = std::min(st.smallest_wedge, a);
        for (std::uint32_t t = 0; t < T_.size(); ++t) {
            if (!alive(t) || q_[t] >= goal_) continue;
            bool at_wedge = false;
            each_boundary_edge(t, [&](const auto& k, double) { at_wedge |= angle[k] < goal_deg_; });
            st.bad_at_wedges += at_wedge;
        }
    }

    // The dihedral angle in degrees at edge (a, b) of a tet with the other corners c, d.
    double dihedral(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) const {
        const Point e = sub(P_[b], P_[a]);
        const double ee = dot(e, e);
        Point u = sub(P_[c], P_[a]), v = sub(P_[d], P_[a]);
        u = sub(u, mul(e, dot(u, e) / ee));
        v = sub(v, mul(e, dot(v, e) / ee));
        return std::acos(std::clamp(dot(u, v) / (norm(u) * norm(v)), -1.0, 1.0)) * 180 / M_PI;
    }

    // The live tets back into the caller's arrays, in their order (new tets at the end), and the
    // points without the collapsed ones (on no tet and no triangle), the others in their order.
    void write_back(std::vector<MeshVertexId>& nodes, std::vector<MeshVertexId>& triangles) {
        std::vector<char> used(fixed_.begin(), fixed_.end());
        for (std::uint32_t t = 0; t < T_.size(); ++t)
            if (alive(t))
                for (auto v : T_[t]) used[v] = 1;
        std::vector<std::uint32_t> renumber(P_.size());
        std::uint32_t next = 0;
        for (std::size_t v = 0; v < P_.size(); ++v) {
            renumber[v] = next;
            if (used[v]) P_[next++] = P_[v];
        }
        P_.resize(next);
        for (auto& v : triangles) v = MeshVertexId(renumber[v.value]);
        nodes.clear();
        std::vector<double> region;
        for (std::uint32_t t = 0; t < T_.size(); ++t) {
            if (!alive(t)) continue;
            for (auto v : T_[t]) nodes.push_back(MeshVertexId(renumber[v]));
            region.push_back(region_[t]);
        }
        region_.swap(region);
    }

private:
    static std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
        return a < b ? std::uint64_t(a) << 32 | b : std::uint64_t(b) << 32 | a;
    }
    bool alive(std::uint32_t t) const { return q_[t] != kDead; }
    // The smallest dihedral sine; a tet over the radius-edge limit scores as if flat, so that no
    // operation makes one.
    double quality(const Tet& t) const {
        const double q = min_dihedral_sine(P_[t[0]], P_[t[1]], P_[t[2]], P_[t[3]]);
        if (max_radius_edge_ > 0 && q > 0 &&
            tet_quality(P_[t[0]], P_[t[1]], P_[t[2]], P_[t[3]]).radius_edge > max_radius_edge_)
            return -0.5;
        return q;
    }
    double volume(const Tet& t) const { return det4(P_[t[0]], P_[t[1]], P_[t[2]], P_[t[3]]); }

    double min_quality() const {
        double m = 1;
        for (std::uint32_t t = 0; t < T_.size(); ++t)
            if (alive(t)) m = std::min(m, q_[t]);
        return m;
    }
    std::size_t count_bad() const {
        std::size_t n = 0;
        for (std::uint32_t t = 0; t < T_.size(); ++t) n += alive(t) && q_[t] < goal_;
        return n;
    }

    void build_stars() {
        star_.assign(P_.size(), {});
        for (std::uint32_t t = 0; t < T_.size(); ++t)
            for (auto v : T_[t]) star_[v].push_back(t);
    }

    void kill(std::uint32_t t) {
        for (auto v : T_[t]) {
            auto& s = star_[v];
            s.erase(std::find(s.begin(), s.end(), t));
        }
        q_[t] = kDead;
    }
    void insert(const Tet& t, double region, double q) {
        const auto id = std::uint32_t(T_.size());
        T_.push_back(t);
        q_.push_back(q);
        region_.push_back(region);
        for (auto v : t) star_[v].push_back(id);
    }

    // The tets with both corners a and b.
    std::vector<std::uint32_t> around(std::uint32_t a, std::uint32_t b) const {
        std::vector<std::uint32_t> r;
        for (auto t : star_[a])
            if (std::find(T_[t].begin(), T_[t].end(), b) != T_[t].end()) r.push_back(t);
        return r;
    }

    // Replaces OLD by NEW (same region) when NEW is valid, keeps the volume, and its smallest
    // quality beats OLD's.
    bool replace(const std::vector<std::uint32_t>& old, const std::vector<Tet>& fresh) {
        double old_q = 1, old_v = 0, new_v = 0;
        for (auto t : old) old_q = std::min(old_q, q_[t]), old_v += volume(T_[t]);
        std::vector<double> fq(fresh.size());
        for (std::size_t i = 0; i < fresh.size(); ++i) {
            fq[i] = quality(fresh[i]);
            if (fq[i] <= old_q + 1e-12) return false;
            new_v += volume(fresh[i]);
        }
        if (!(std::abs(new_v - old_v) <= 1e-9 * old_v)) return false;
        const double region = region_[old.front()];
        for (auto t : old) kill(t);
        for (std::size_t i = 0; i < fresh.size(); ++i) insert(fresh[i], region, fq[i]);
        return true;
    }

    std::size_t improve(std::uint32_t t, ImproveStats& st) {
        const Tet tet = T_[t];
        static constexpr int kEdges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
        for (const auto& e : kEdges)
            if (remove_edge(tet[e[0]], tet[e[1]])) return ++st.edge_removals, 1;
        for (int k = 0; k < 4; ++k)
            if (flip_face(t, k)) return ++st.face_flips, 1;
        std::size_t moved = 0;
        for (auto v : tet)
            if (!fixed_[v] && smooth(v)) ++moved;
        st.smoothed += moved;
        if (q_[t] >= goal_) return moved;
        // The edges around the tet's corners: a better ring there changes the stars the corners
        // are smoothed in (only rings that hold a bad tet).
        for (auto v : tet) {
            std::vector<std::uint32_t> others;
            for (auto s : star_[v])
                for (auto u : T_[s])
                    if (u != v && std::find(others.begin(), others.end(), u) == others.end()) others.push_back(u);
            for (auto u : others)
                if (remove_edge(v, u, /*only_bad=*/true)) return ++st.edge_removals, 1;
        }
        for (auto v : tet)
            if (!fixed_[v] && collapse(v)) return ++st.collapsed, 1;
        // Insertion: the tet's inside edges split at their midpoint, longest first; the new point is
        // then smoothed. What a kept boundary leaves to a tet with all four corners on it.
        std::array<std::pair<double, int>, 6> by_length;
        for (int i = 0; i < 6; ++i)
            by_length[i] = {-norm(sub(P_[tet[kEdges[i][0]]], P_[tet[kEdges[i][1]]])), i};
        std::sort(by_length.begin(), by_length.end());
        for (const auto& [len, i] : by_length)
            if (split_edge(tet[kEdges[i][0]], tet[kEdges[i][1]])) return ++st.inserted, 1;
        return moved;
    }

    // Removes the inside point v by moving it onto a neighbour u: the tets on edge (v, u) go, the
    // rest of v's star takes u for v. Kept when every new tet is positive and the worst beats v's
    // star's; the best neighbour wins. v is left on no tet (dropped in write_back).
    bool collapse(std::uint32_t v) {
        const std::vector<std::uint32_t> star = star_[v];
        double old_q = 1;
        for (auto t : star) old_q = std::min(old_q, q_[t]);
        std::vector<std::uint32_t> link;
        for (auto t : star)
            for (auto u : T_[t])
                if (u != v && std::find(link.begin(), link.end(), u) == link.end()) link.push_back(u);
        double best = old_q + 1e-12;
        std::uint32_t best_u = UINT32_MAX;
        for (auto u : link) {
            double m = 1;
            for (auto t : star) {
                const Tet& x = T_[t];
                if (std::find(x.begin(), x.end(), u) != x.end()) continue;
                Tet y = x;
                *std::find(y.begin(), y.end(), v) = u;
                m = std::min(m, quality(y));
                if (m <= best) break;
            }
            if (m > best) best = m, best_u = u;
        }
        if (best_u == UINT32_MAX) return false;
        const double region = region_[star[0]];
        std::vector<Tet> fresh;
        for (auto t : star) {
            if (region_[t] != region) return false;
            Tet y = T_[t];
            if (std::find(y.begin(), y.end(), best_u) != y.end()) continue;
            *std::find(y.begin(), y.end(), v) = best_u;
            fresh.push_back(y);
        }
        for (auto t : star) kill(t);
        for (const Tet& y : fresh) insert(y, region, quality(y));
        return true;
    }

    // Splits the inside edge (a, b) at its midpoint m (each tet around it in two) and smooths m;
    // kept when m's star then beats the tets it replaced, else undone.
    bool split_edge(std::uint32_t a, std::uint32_t b) {
        if (edges_.count(edge_key(a, b))) return false;
        const auto ring = around(a, b);
        if (ring.size() < 3) return false;
        double old_q = 1;
        std::vector<Tet> old;
        for (auto t : ring) {
            if (region_[t] != region_[ring[0]]) return false;
            old_q = std::min(old_q, q_[t]);
            old.push_back(T_[t]);
        }
        const double region = region_[ring[0]];
        const auto m = std::uint32_t(P_.size());
        P_.push_back(mul(add(P_[a], P_[b]), 0.5));
        fixed_.push_back(0);
        star_.emplace_back();
        for (auto t : ring) kill(t);
        for (const Tet& t : old) {
            Tet x = t, y = t;
            for (int k = 0; k < 4; ++k) {
                if (x[k] == a) x[k] = m;
                if (y[k] == b) y[k] = m;
            }
            insert(x, region, quality(x));
            insert(y, region, quality(y));
        }
        smooth(m);
        if (star_quality(m, P_[m]) > old_q + 1e-12) return true;
        for (auto t : std::vector<std::uint32_t>(star_[m])) kill(t);
        for (const Tet& t : old) insert(t, region, quality(t));
        P_.pop_back();
        fixed_.pop_back();
        star_.pop_back();
        return false;
    }

    // Edge removal of the inside edge (a, b) with 3 to 7 tets around it.
    bool remove_edge(std::uint32_t a, std::uint32_t b, bool only_bad = false) {
        if (edges_.count(edge_key(a, b))) return false;
        const auto ring_tets = around(a, b);
        const std::size_t n = ring_tets.size();
        if (n < 3 || n > 7) return false;
        const double region = region_[ring_tets[0]];
        // Each tet (a, b, x, y) positively oriented gives the ring's step x -> y.
        std::vector<std::pair<std::uint32_t, std::uint32_t>> step;
        for (auto t : ring_tets) {
            if (region_[t] != region) return false;
            std::uint32_t o[2], k = 0;
            for (auto v : T_[t])
                if (v != a && v != b) o[k++] = v;
            if (det4(P_[a], P_[b], P_[o[0]], P_[o[1]]) > 0) step.push_back({o[0], o[1]});
            else step.push_back({o[1], o[0]});
        }
        std::vector<std::uint32_t> ring{step[0].first};
        for (std::size_t i = 0; i < n; ++i) {
            const auto it = std::find_if(step.begin(), step.end(), [&](auto& s) { return s.first == ring.back(); });
            if (it == step.end()) return false;
            ring.push_back(it->second);
        }
        if (ring.back() != ring.front()) return false;
        ring.pop_back();
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = i + 1; j < n; ++j)
                if (ring[i] == ring[j]) return false;
        // best[i][j]: the best smallest quality triangulating ring i..j; split[i][j]: its apex.
        double tq[7][7][7] = {}, best[7][7];
        int split[7][7] = {};
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = i + 1; j < n; ++j)
                for (std::size_t k = j + 1; k < n; ++k)
                    tq[i][j][k] = std::min(quality({a, ring[i], ring[j], ring[k]}), quality({b, ring[k], ring[j], ring[i]}));
        for (std::size_t len = 1; len < n; ++len)
            for (std::size_t i = 0; i + len < n; ++i) {
                const std::size_t j = i + len;
                if (len == 1) {
                    best[i][j] = 2;
                    continue;
                }
                best[i][j] = -2;
                for (std::size_t k = i + 1; k < j; ++k) {
                    const double v = std::min({best[i][k], best[k][j], tq[i][k][j]});
                    if (v > best[i][j]) best[i][j] = v, split[i][j] = int(k);
                }
            }
        double old_q = 1;
        for (auto t : ring_tets) old_q = std::min(old_q, q_[t]);
        if (only_bad && old_q >= goal_) return false;
        if (!(best[0][n - 1] > old_q + 1e-12)) return false;
        std::vector<Tet> fresh;
        std::vector<std::pair<std::size_t, std::size_t>> todo{{0, n - 1}};
        while (!todo.empty()) {
            const auto [i, j] = todo.back();
            todo.pop_back();
            if (j - i < 2) continue;
            const std::size_t k = std::size_t(split[i][j]);
            fresh.push_back({a, ring[i], ring[k], ring[j]});
            fresh.push_back({b, ring[j], ring[k], ring[i]});
            todo.push_back({i, k});
            todo.push_back({k, j});
        }
        return replace(ring_tets, fresh);
    }

    // 2-3 flip of the face of tet t opposite its corner k, when it is inside one region.
    bool flip_face(std::uint32_t t, int k) {
        const Tet tet = T_[t];
        const std::uint32_t d = tet[k];
        std::array<std::uint32_t, 3> f;
        for (int i = 0, j = 0; i < 4; ++i)
            if (i != k) f[j++] = tet[i];
        if (faces_.count(sorted3(f[0], f[1], f[2]))) return false;
        std::uint32_t other = UINT32_MAX;
        for (auto s : star_[f[0]]) {
            if (s == t) continue;
            const Tet& u = T_[s];
            if (std::find(u.begin(), u.end(), f[1]) != u.end() && std::find(u.begin(), u.end(), f[2]) != u.end()) {
                other = s;
                break;
            }
        }
        if (other == UINT32_MAX || region_[other] != region_[t]) return false;
        std::uint32_t e = UINT32_MAX;
        for (auto v : T_[other])
            if (v != f[0] && v != f[1] && v != f[2]) e = v;
        // The three tets around the new edge (d, e), the ring f ordered to make them positive.
        std::array<std::uint32_t, 3> r = f;
        if (!(det4(P_[d], P_[e], P_[r[0]], P_[r[1]]) > 0)) std::swap(r[1], r[2]);
        return replace({t, other}, {{d, e, r[0], r[1]}, {d, e, r[1], r[2]}, {d, e, r[2], r[0]}});
    }

    // The smallest quality of v's star with v at x.
    double star_quality(std::uint32_t v, const Point& x) {
        const Point keep = P_[v];
        P_[v] = x;
        double m = 1;
        for (auto t : star_[v]) m = std::min(m, quality(T_[t]));
        P_[v] = keep;
        return m;
    }

    // Moves the inside point v to raise its star's smallest quality: a few steps of a line search
    // along the gradient of the worst tet's quality, after trying the centroid of its neighbours.
    bool smooth(std::uint32_t v) {
        const auto& star = star_[v];
        if (star.empty()) return false;
        double f = star_quality(v, P_[v]);
        const double f0 = f;
        Point centroid{};
        double len = 0;
        std::size_t count = 0;
        for (auto t : star)
            for (auto u : T_[t])
                if (u != v) centroid = add(centroid, P_[u]), len += norm(sub(P_[u], P_[v])), ++count;
        centroid = mul(centroid, 1.0 / double(count));
        len /= double(count);
        if (const double fc = star_quality(v, centroid); fc > f) P_[v] = centroid, f = fc;
        for (int it = 0; it < 12; ++it) {
            // The gradients of the tets within a whisker of the worst (the active set): the
            // worst's own, and the sum of all of them normalized, which raises them together.
            const Point x = P_[v];
            const double h = 1e-6 * len;
            std::vector<Point> dirs;
            Point sum{};
            double worst_q = 2;
            Point worst_g{};
            for (auto t : star) {
                const double qt = quality(T_[t]);
                if (qt > f + 1e-3) continue;
                Point g{};
                for (int c = 0; c < 3; ++c) {
                    P_[v][c] = x[c] + h;
                    const double up = quality(T_[t]);
                    P_[v][c] = x[c] - h;
                    const double down = quality(T_[t]);
                    P_[v][c] = x[c];
                    g[c] = (up - down) / (2 * h);
                }
                const double gn = norm(g);
                if (!(gn > 0)) continue;
                sum = add(sum, mul(g, 1 / gn));
                if (qt < worst_q) worst_q = qt, worst_g = mul(g, 1 / gn);
            }
            if (worst_q > 1) break;
            dirs.push_back(worst_g);
            if (const double sn = norm(sum); sn > 0) dirs.push_back(mul(sum, 1 / sn));
            bool better = false;
            for (double step = 0.2 * len; step > 1e-4 * len && !better; step *= 0.5)
                for (const Point& d : dirs) {
                    const Point y = add(x, mul(d, step));
                    if (const double fy = star_quality(v, y); fy > f + 1e-12) {
                        P_[v] = y, f = fy, better = true;
                        break;
                    }
                }
            if (!better) break;
        }
        // Where the gradients pull against each other (a kink of the smallest quality), a compass
        // search: the 26 directions of a cube's faces, edges and corners, steps halving.
        for (double step = 0.1 * len; step > 1e-3 * len;) {
            Point best_x = P_[v];
            double best_f = f;
            for (int dx = -1; dx <= 1; ++dx)
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dz = -1; dz <= 1; ++dz) {
                        if (!dx && !dy && !dz) continue;
                        const Point d{double(dx), double(dy), double(dz)};
                        const Point y = add(P_[v], mul(d, step / norm(d)));
                        if (const double fy = star_quality(v, y); fy > best_f + 1e-12) best_f = fy, best_x = y;
                    }
            if (best_f > f) P_[v] = best_x, f = best_f;
            else step *= 0.5;
        }
        if (!(f > f0 + 1e-12)) return false;
        for (auto t : star) q_[t] = quality(T_[t]);
        return true;
    }

    static constexpr double kDead = -std::numeric_limits<double>::infinity();
    std::vector<Point>& P_;
    std::vector<double>& region_;
    std::vector<Tet> T_;
    std::vector<double> q_;  // quality per tet; kDead once replaced
    std::vector<char> fixed_;
    std::vector<std::vector<std::uint32_t>> star_;
    std::unordered_set<std::array<std::uint32_t, 3>, TriangleHash> faces_;
    std::unordered_set<std::uint64_t> edges_;
    double goal_, goal_deg_, max_radius_edge_;
    int passes_;
};

}  // namespace

ImproveStats improve_tets(std::vector<Point>& points, std::vector<MeshVertexId>& tet_nodes,
                          std::vector<double>& tet_region, std::vector<MeshVertexId>& triangle_nodes,
                          const ImproveOptions& options) {
    Improver im(points, tet_nodes, tet_region, triangle_nodes, options);
    const ImproveStats st = im.run();
    im.write_back(tet_nodes, triangle_nodes);
    return st;
}

}  // namespace meshbrep::detail
