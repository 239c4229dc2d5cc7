// Consumer of the installed package: builds two unit cubes of tets (materials 7 and 8, sharing the
// face x = 1) from 1-based arrays, remeshes them through the API and checks tags and volumes.
#include <cmath>
#include <cstdio>
#include <vector>

#include <meshbrep/meshbrep.hpp>

int main() {
    // Nodes (i, j, k), i in 0..2, j, k in 0..1; node id = 1 + i + 3 j + 6 k (1-based).
    std::vector<double> xyz;
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j < 2; ++j)
            for (int i = 0; i < 3; ++i) xyz.insert(xyz.end(), {double(i), double(j), double(k)});
    auto id = [](int i, int j, int k) { return 1 + i + 3 * j + 6 * k; };
    // Each cube: 6 tets around its diagonal (0,0,0)-(1,1,1), positively oriented.
    std::vector<int> tets;
    std::vector<int> tags;
    const int perms[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {1, 0, 2}, {2, 1, 0}};
    for (int cube = 0; cube < 2; ++cube)
        for (int p = 0; p < 6; ++p) {
            int c[3] = {cube, 0, 0}, v[4];
            v[0] = id(c[0], c[1], c[2]);
            for (int s = 0; s < 3; ++s) {
                ++c[perms[p][s]];
                v[s + 1] = id(c[0], c[1], c[2]);
            }
            if (p >= 3) std::swap(v[1], v[2]);
            tets.insert(tets.end(), v, v + 4);
            tags.push_back(7 + cube);
        }
    const meshbrep::CellBlock<int> cells[] = {{meshbrep::CellType::tet, tets, tags}};
    meshbrep::VolumeMesh mesh = meshbrep::volume_mesh_from_arrays<int>(xyz, cells, {}, 1);
    meshbrep::Options opt;
    opt.remesh.plc.max_volume = 0.01;
    meshbrep::RemeshOutput out = meshbrep::remesh_volume(mesh, opt);
    double vol[2] = {0, 0};
    for (const auto& [tag, v] : meshbrep::tag_volumes(out.mesh))
        if (tag == 7 || tag == 8) vol[tag - 7] = v;
    std::printf("sim: %zu tets, volumes %.12g %.12g, %zu TFs\n", out.mesh.num_cells(), vol[0], vol[1],
                out.brep.num_faces());
    const bool ok = std::abs(vol[0] - 1) < 1e-12 && std::abs(vol[1] - 1) < 1e-12 && out.mesh.num_cells() >= 12;
    return ok ? 0 : 1;
}
