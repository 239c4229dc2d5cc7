// Test meshes built in code, scramblers and partition helpers (see test_support.hpp).
#include "test_support.hpp"
#include "util/vec3.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace meshbrep::test {

namespace {

constexpr double pi = std::numbers::pi;

using Tris = std::vector<std::array<std::uint32_t, 3>>;

// Quad a-b-c-d (in order around it) as triangles a-b-c and a-c-d.
void quad(Tris& t, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    t.push_back({a, b, c});
    t.push_back({a, c, d});
}

// Convex shapes: reverse every triangle whose normal points towards CENTER.
void orient_outward(const std::vector<Point>& p, Tris& tris, const Point& center) {
    for (auto& t : tris) {
        const Point n = cross(sub(p[t[1]], p[t[0]]), sub(p[t[2]], p[t[0]]));
        Point c{};
        for (int k = 0; k < 3; ++k)
            for (int a = 0; a < 3; ++a) c[a] += p[t[k]][a] / 3;
        if (dot(n, sub(c, center)) < 0) std::swap(t[1], t[2]);
    }
}

std::uint32_t random_below(std::mt19937& rng, std::uint32_t n) {  // portable: no std::uniform_int_distribution
    return static_cast<std::uint32_t>((static_cast<std::uint64_t>(rng()) * n) >> 32);
}

}  // namespace

SurfaceMesh make_mesh(const std::vector<Point>& points, const Tris& triangles) {
    SurfaceMesh m;
    for (const Point& p : points) m.points.push_back(p);
    for (const auto& t : triangles) m.triangles.push_back({MeshVertexId(t[0]), MeshVertexId(t[1]), MeshVertexId(t[2])});
    return m;
}

SurfaceMesh box(int nx, int ny, int nz, Point size) {
    const int n[3] = {nx, ny, nz};
    std::vector<Point> p;
    std::vector<std::int64_t> index((nx + 1) * (ny + 1) * (nz + 1), -1);
    auto vertex = [&](int i, int j, int k) {
        auto& id = index[(k * (ny + 1) + j) * (nx + 1) + i];
        if (id < 0) {
            id = static_cast<std::int64_t>(p.size());
            p.push_back({size[0] * i / nx, size[1] * j / ny, size[2] * k / nz});
        }
        return static_cast<std::uint32_t>(id);
    };
    Tris t;
    for (int a = 0; a < 3; ++a) {
        const int u = (a + 1) % 3, v = (a + 2) % 3;
        for (int s = 0; s < 2; ++s)
            for (int i = 0; i < n[u]; ++i)
                for (int j = 0; j < n[v]; ++j) {
                    auto at = [&](int di, int dj) {
                        int c[3];
                        c[a] = s * n[a], c[u] = i + di, c[v] = j + dj;
                        return vertex(c[0], c[1], c[2]);
                    };
                    quad(t, at(0, 0), at(1, 0), at(1, 1), at(0, 1));
                }
    }
    orient_outward(p, t, {size[0] / 2, size[1] / 2, size[2] / 2});
    return make_mesh(p, t);
}

SurfaceMesh cylinder(int n, int m, double r, double h) {
    std::vector<Point> p;
    for (int j = 0; j <= m; ++j)
        for (int i = 0; i < n; ++i) p.push_back({r * std::cos(2 * pi * i / n), r * std::sin(2 * pi * i / n), h * j / m});
    const std::uint32_t bottom = static_cast<std::uint32_t>(p.size()), top = bottom + 1;
    p.push_back({0, 0, 0});
    p.push_back({0, 0, h});
    auto at = [&](int i, int j) { return static_cast<std::uint32_t>(j * n + (i % n)); };
    Tris t;
    for (int j = 0; j < m; ++j)
        for (int i = 0; i < n; ++i) quad(t, at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
    for (int i = 0; i < n; ++i) {
        t.push_back({bottom, at(i, 0), at(i + 1, 0)});
        t.push_back({top, at(i, m), at(i + 1, m)});
    }
    orient_outward(p, t, {0, 0, h / 2});
    return make_mesh(p, t);
}

SurfaceMesh sphere(int n_lat, int n_lon, double r) {
    std::vector<Point> p;
    for (int j = 1; j < n_lat; ++j)
        for (int i = 0; i < n_lon; ++i) {
            const double th = pi * j / n_lat, ph = 2 * pi * i / n_lon;
            p.push_back({r * std::sin(th) * std::cos(ph), r * std::sin(th) * std::sin(ph), r * std::cos(th)});
        }
    const std::uint32_t north = static_cast<std::uint32_t>(p.size()), south = north + 1;
    p.push_back({0, 0, r});
    p.push_back({0, 0, -r});
    auto at = [&](int i, int j) { return static_cast<std::uint32_t>((j - 1) * n_lon + (i % n_lon)); };
    Tris t;
    for (int j = 1; j + 1 < n_lat; ++j)
        for (int i = 0; i < n_lon; ++i) quad(t, at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
    for (int i = 0; i < n_lon; ++i) {
        t.push_back({north, at(i, 1), at(i + 1, 1)});
        t.push_back({south, at(i, n_lat - 1), at(i + 1, n_lat - 1)});
    }
    orient_outward(p, t, {0, 0, 0});
    return make_mesh(p, t);
}

SurfaceMesh torus(int n_major, int n_minor, double R, double r) {
    std::vector<Point> p;
    for (int i = 0; i < n_major; ++i)
        for (int j = 0; j < n_minor; ++j) {
            const double u = 2 * pi * i / n_major, v = 2 * pi * j / n_minor;
            p.push_back({(R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v)});
        }
    auto at = [&](int i, int j) { return static_cast<std::uint32_t>((i % n_major) * n_minor + (j % n_minor)); };
    Tris t;
    for (int i = 0; i < n_major; ++i)
        for (int j = 0; j < n_minor; ++j) quad(t, at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
    return make_mesh(p, t);
}

SurfaceMesh moebius(int n, int m, double R, double width) {
    std::vector<Point> p;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j <= m; ++j) {
            const double u = 2 * pi * i / n, w = width * (-0.5 + double(j) / m);
            p.push_back({(R + w * std::cos(u / 2)) * std::cos(u), (R + w * std::cos(u / 2)) * std::sin(u), w * std::sin(u / 2)});
        }
    // Row n is row 0 turned over: across position j becomes m - j.
    auto at = [&](int i, int j) { return static_cast<std::uint32_t>(i < n ? i * (m + 1) + j : (m - j)); };
    Tris t;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < m; ++j) quad(t, at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
    return make_mesh(p, t);
}

SurfaceMesh twisted_ring(int n, double R, double half_width) {
    std::vector<Point> p;
    for (int i = 0; i < n; ++i)
        for (int k = 0; k < 4; ++k) {
            const double phi = 2 * pi * i / n, th = pi / 4 + k * pi / 2 + (pi / 2) * i / n;
            const double rho = std::sqrt(2.0) * half_width * std::cos(th), z = std::sqrt(2.0) * half_width * std::sin(th);
            p.push_back({(R + rho) * std::cos(phi), (R + rho) * std::sin(phi), z});
        }
    // Section n = section 0 turned by 90 degrees: its corner k is corner k + 1 of section 0.
    auto at = [&](int i, int k) { return static_cast<std::uint32_t>(i < n ? 4 * i + k % 4 : (k + 1) % 4); };
    Tris t;
    for (int i = 0; i < n; ++i)
        for (int k = 0; k < 4; ++k) quad(t, at(i, k), at(i, k + 1), at(i + 1, k + 1), at(i + 1, k));
    return make_mesh(p, t);
}

SurfaceMesh spiral(int turns, int n, int m) {
    std::vector<Point> p;
    for (int h = 0; h <= n; ++h) p.push_back({0, 0, 2.0 * h / n});  // C: vertices 0..n, P = 0, Q = n
    auto c_index = [&](int i) {  // the C vertex string i ends at: up, down, up, ...
        const int turn = i / n, r = i % n;
        if (i == turns * n) return turns % 2 ? n : 0;
        return turn % 2 ? n - r : r;
    };
    const int strings = turns * n + 1;
    std::vector<std::uint32_t> grid(strings * (m + 1));
    for (int i = 0; i < strings; ++i) {
        const double t = double(i) / n;
        const Point s = {(2 + t) * std::cos(2 * pi * t), (2 + t) * std::sin(2 * pi * t), 0};
        const Point c = p[c_index(i)];
        for (int j = 0; j < m; ++j) {
            const double w = double(j) / m;
            grid[i * (m + 1) + j] = static_cast<std::uint32_t>(p.size());
            p.push_back({(1 - w) * s[0] + w * c[0], (1 - w) * s[1] + w * c[1], (1 - w) * s[2] + w * c[2]});
        }
        grid[i * (m + 1) + m] = static_cast<std::uint32_t>(c_index(i));
    }
    Tris t;
    for (int i = 0; i + 1 < strings; ++i)
        for (int j = 0; j < m; ++j)
            quad(t, grid[i * (m + 1) + j], grid[(i + 1) * (m + 1) + j], grid[(i + 1) * (m + 1) + j + 1], grid[i * (m + 1) + j + 1]);
    return make_mesh(p, t);
}

Scrambled scramble(const SurfaceMesh& mesh, unsigned seed, bool shuffle, bool flip, bool move) {
    std::mt19937 rng(seed);
    const std::uint32_t nv = static_cast<std::uint32_t>(mesh.num_vertices()), nf = static_cast<std::uint32_t>(mesh.num_triangles());
    std::vector<std::uint32_t> vperm(nv), fperm(nf);
    for (std::uint32_t i = 0; i < nv; ++i) vperm[i] = i;
    for (std::uint32_t i = 0; i < nf; ++i) fperm[i] = i;
    if (shuffle) {
        for (std::uint32_t i = nv; i > 1; --i) std::swap(vperm[i - 1], vperm[random_below(rng, i)]);
        for (std::uint32_t i = nf; i > 1; --i) std::swap(fperm[i - 1], fperm[random_below(rng, i)]);
    }
    // Rotation from a random unit quaternion, translation in [-10, 10)^3.
    double q[4];
    double len = 0;
    for (double& x : q) x = double(rng()) / 4294967296.0 - 0.5, len += x * x;
    for (double& x : q) x /= std::sqrt(len);
    const double w = q[0], x = q[1], y = q[2], z = q[3];
    const double rot[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
                              {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
                              {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}};
    const Point shift = {double(rng()) / 214748364.8 - 10, double(rng()) / 214748364.8 - 10, double(rng()) / 214748364.8 - 10};

    Scrambled out;
    out.mesh.points.resize(nv);
    out.original.resize(nv);
    std::vector<std::uint32_t> new_id(nv);
    for (std::uint32_t i = 0; i < nv; ++i) {
        const Point& a = mesh.points[MeshVertexId(vperm[i])];
        new_id[vperm[i]] = i;
        out.original[i] = a;
        Point b = a;
        if (move)
            for (int r = 0; r < 3; ++r) b[r] = rot[r][0] * a[0] + rot[r][1] * a[1] + rot[r][2] * a[2] + shift[r];
        out.mesh.points[MeshVertexId(i)] = b;
    }
    for (std::uint32_t i = 0; i < nf; ++i) {
        const auto& t = mesh.triangles[MeshFaceId(fperm[i])];
        std::array<MeshVertexId, 3> u = {MeshVertexId(new_id[t[0].value]), MeshVertexId(new_id[t[1].value]), MeshVertexId(new_id[t[2].value])};
        if (shuffle) std::rotate(u.begin(), u.begin() + random_below(rng, 3), u.end());
        if (flip && (rng() & 1)) std::swap(u[1], u[2]);
        out.mesh.triangles.push_back(u);
        if (mesh.has_surface_tags()) out.mesh.surface_tag.push_back(mesh.surface_tag[MeshFaceId(fperm[i])]);
        if (mesh.has_triangle_regions()) out.mesh.triangle_regions.push_back(mesh.triangle_regions[MeshFaceId(fperm[i])]);
    }
    out.mesh.tag_names = mesh.tag_names;
    return out;
}

Partition partition(const Brep& brep, const std::vector<Point>* label) {
    const auto& pos = label ? *label : brep.mesh.points.raw();
    Partition out;
    for (std::uint32_t f = 0; f < brep.num_faces(); ++f) {
        std::set<Triangle> face;
        for (MeshFaceId mf : brep.face_mesh_faces[FaceId(f)]) {
            const auto& t = brep.mesh.triangles[mf];
            Triangle tri = {pos[t[0].value], pos[t[1].value], pos[t[2].value]};
            std::sort(tri.begin(), tri.end());
            face.insert(tri);
        }
        out.insert(face);
    }
    return out;
}

std::set<std::set<Segment>> edge_partition(const Brep& brep, const std::vector<Point>* label) {
    const auto& pos = label ? *label : brep.mesh.points.raw();
    std::set<std::set<Segment>> out;
    for (std::uint32_t e = 0; e < brep.num_edges(); ++e) {
        std::set<Segment> te;
        for (MeshEdgeId me : brep.edge_mesh_edges[EdgeId(e)]) {
            Segment s = {pos[brep.mesh_edges.ends[me][0].value], pos[brep.mesh_edges.ends[me][1].value]};
            std::sort(s.begin(), s.end());
            te.insert(s);
        }
        out.insert(te);
    }
    return out;
}

std::array<int, 2> uses_of(const Brep& brep, LoopId l, EdgeId te) {
    std::array<int, 2> n = {0, 0};
    for (EdgeUse u : brep.loop_uses[l])
        if (u.edge == te) ++n[u.reversed ? 1 : 0];
    return n;
}

std::string data_path(const std::string& relative) { return std::string(MESHBREP_TEST_DATA) + "/" + relative; }

}  // namespace meshbrep::test
