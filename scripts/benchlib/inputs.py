"""The benchmark's inputs: generated deterministically and cached in OUT/inputs with a manifest
(OUT/inputs/manifest.json: per file the parameters it was made with, so a changed size or
generator makes it again).

  part        a CAD-like block (holes, bosses, fillets, countersinks) as a binary STL
  part-morton the part's triangle records sorted along a Morton curve of their centroids
  inclusions  a box with three overlapping inclusions as binary MSH 2.2 and 4.1

Generator "own" is the parametric one below; generator "occ" has Gmsh mesh OpenCASCADE models, in a
worker process under --gmsh-python (worker_gen_part, worker_gen_inclusions).
"""
import json
import math
import os
import struct
import time

from .runs import call_worker

GENERATOR_VERSION = 1  # bump when a generator changes: cached inputs are rebuilt

# size level -> (part triangles, inclusion tets)
LEVELS = {
    "tiny": ([("2k", 2_000)], [("5k", 5_000)]),
    "small": ([("10k", 10_000)], [("50k", 50_000)]),
    "mid": ([("100k", 100_000)], [("500k", 500_000)]),
    "large": ([("1M", 1_000_000), ("4M", 4_000_000)], [("2M", 2_000_000)]),
}
SIZE_SETS = {"all": ["small", "mid", "large"]}
# The part's layout (own generator): Kx x Ky square cells of side 2, block height H; per cell a kind:
# "hole" (through hole), "boss" (hole through a cylindrical boss with a fillet at its foot),
# "sink" (countersunk hole: a cone).
PART_CELLS = [["hole", "boss", "sink"], ["sink", "hole", "boss"]]  # rows j = 0, 1; columns i
PART_H = 1.0
# Inclusions (both generators): box [0,2]x[0,1]x[0,1]; later inclusions own their overlaps.
BOX = (2.0, 1.0, 1.0)
SPHERES = [((0.7, 0.5, 0.5), 0.33), ((1.1, 0.5, 0.5), 0.28)]
CYLINDER = ((1.45, 0.12, 0.5), (0.0, 0.76, 0.0), 0.14)  # base, axis (along y), radius
MATERIALS = {1: "matrix", 2: "sphere_a", 3: "sphere_b", 4: "cylinder"}


# ---------------------------------------------------------------- own generator: the part (STL)

def _square_offsets(m):
    """U[j] = tan(-pi/4 + j pi/(2m)), j = 0..m, exactly antisymmetric: U[m-j] == -U[j]."""
    u = [math.tan(-math.pi / 4 + j * math.pi / (2 * m)) for j in range(m + 1)]
    u[0], u[m // 2] = -1.0, 0.0
    for j in range(m // 2 + 1, m + 1):
        u[j] = -u[m - j]
    return u


def _square_point(u, m, i):
    """Point i (of 4m, counterclockwise from angle -45 deg) on the square |x|, |y| <= 1."""
    side, j = divmod(i, m)
    return [(1.0, u[j]), (-u[j], 1.0), (-1.0, -u[j]), (u[j], -1.0)][side]


def _cell_profile(kind, h):
    """The revolved part of a cell from the bottom hole rim to the top annulus, as (rho, z) points
    (first (r, 0), last (rho0, H)), and the radius rho0 where the mapped top annulus starts."""
    H = PART_H

    def seg(p, q):
        n = max(1, round(math.dist(p, q) / h))
        return [(p[0] + (q[0] - p[0]) * k / n, p[1] + (q[1] - p[1]) * k / n) for k in range(1, n + 1)]

    if kind == "hole":
        r = 0.45
        return [(r, 0.0)] + seg((r, 0.0), (r, H))
    if kind == "sink":
        r, c = 0.3, 0.2
        return [(r, 0.0)] + seg((r, 0.0), (r, H - c)) + seg((r, H - c), (r + c, H))
    r, R, b, f = 0.35, 0.7, 0.5, 0.15  # boss: hole r through a boss of radius R, height b, fillet f
    pts = [(r, 0.0)] + seg((r, 0.0), (r, H + b)) + seg((r, H + b), (R, H + b)) + seg((R, H + b), (R, H + f))
    n = max(2, round(0.5 * math.pi * f / h))
    pts += [(R + f + f * math.cos(math.pi + 0.5 * math.pi * k / n), H + f + f * math.sin(math.pi + 0.5 * math.pi * k / n))
            for k in range(1, n + 1)]
    pts[-1] = (R + f, H)
    return pts


def _part_layout(h):
    m = 2 * max(1, round(1.0 / h))  # segments per cell side (even)
    nz = max(1, round(PART_H / h))
    return m, nz


def own_part_triangles(h):
    """Triangles (3 points each) of the part at edge length about h, outward oriented."""
    m, nz = _part_layout(h)
    n = 4 * m
    u = _square_offsets(m)
    sq = [_square_point(u, m, i) for i in range(n)]
    ang = [-math.pi / 4 + i * 2 * math.pi / n for i in range(n)]
    cs = [(math.cos(a), math.sin(a)) for a in ang]
    tris = []

    def strip(r0, r1):  # quads between consecutive rings, reversed: outward normals (see the report)
        for i in range(n):
            a, b, c, d = r0[i], r0[(i + 1) % n], r1[(i + 1) % n], r1[i]
            tris.append((a, d, c))
            tris.append((a, c, b))

    for j, row in enumerate(PART_CELLS):
        for i, kind in enumerate(row):
            cx, cy = 2.0 * i + 1.0, 2.0 * j + 1.0
            prof = _cell_profile(kind, h)
            ring = lambda rho, z: [(cx + rho * c, cy + rho * s, z) for c, s in cs]
            square = lambda z: [(cx + p[0], cy + p[1], z) for p in sq]

            def mapped(rho0, z, outward):
                nr = max(1, round((1.15 - rho0) / h))
                ks = range(nr + 1) if outward else range(nr, -1, -1)
                out = []
                for k in ks:
                    s = k / nr
                    if k == nr:
                        out.append(square(z))
                    else:
                        out.append([(cx + (1 - s) * rho0 * c + s * p[0], cy + (1 - s) * rho0 * sn + s * p[1], z)
                                    for (c, sn), p in zip(cs, sq)])
                return out

            rings = mapped(prof[0][0], 0.0, outward=False)          # bottom: square -> hole rim
            rings[-1] = ring(prof[0][0], 0.0)
            rings += [ring(rho, z) for rho, z in prof[1:]]          # hole wall, boss, fillet, cone
            top = mapped(prof[-1][0], PART_H, outward=True)         # top: rim -> square
            rings += top[1:]
            for r0, r1 in zip(rings, rings[1:]):
                strip(r0, r1)
            # outer walls: the cell sides on the block's boundary, ccw tangent x up = outward
            outer = [i == len(row) - 1, j == len(PART_CELLS) - 1, i == 0, j == 0]
            for side in range(4):
                if not outer[side]:
                    continue
                col = [sq[side * m + k] if side * m + k < n else sq[0] for k in range(m + 1)]
                for k in range(m):
                    p, q = col[k], col[k + 1]
                    for l in range(nz):
                        z0 = 0.0 if l == 0 else PART_H * l / nz
                        z1 = PART_H if l + 1 == nz else PART_H * (l + 1) / nz
                        a, b = (cx + p[0], cy + p[1], z0), (cx + q[0], cy + q[1], z0)
                        c, d = (cx + q[0], cy + q[1], z1), (cx + p[0], cy + p[1], z1)
                        tris.append((a, b, c))
                        tris.append((a, c, d))
    return tris


def own_part_count(h):
    m, nz = _part_layout(h)
    n = 4 * m
    total = 0
    for row in PART_CELLS:
        for kind in row:
            prof = _cell_profile(kind, h)
            intervals = max(1, round((1.15 - prof[0][0]) / h)) + len(prof) - 1 + max(1, round((1.15 - prof[-1][0]) / h))
            total += 2 * n * intervals
    sides = 2 * (len(PART_CELLS) + len(PART_CELLS[0]))
    return total + sides * 2 * m * nz


def write_stl(path, tris, header=b"meshbrep scripts/bench part"):
    buf = bytearray(84 + 50 * len(tris))
    buf[0:80] = header.ljust(80, b" ")[:80]
    struct.pack_into("<I", buf, 80, len(tris))
    pack = struct.Struct("<12fH").pack_into
    off = 84
    for a, b, c in tris:
        pack(buf, off, 0.0, 0.0, 0.0, *a, *b, *c, 0)
        off += 50
    with open(path, "wb") as f:
        f.write(buf)


def _spread3(v):
    """The 21 low bits of V spread to every third bit (bit i -> bit 3i)."""
    out = 0
    for i in range(21):
        out |= ((v >> i) & 1) << (3 * i)
    return out


_SPREAD8 = [_spread3(b) for b in range(256)]


def morton_code(qx, qy, qz):
    """Interleaved bits of three 21-bit integers: x in bit 0, y in bit 1, z in bit 2 of each triple."""
    code = 0
    for shift in (0, 8, 16):
        code |= (_SPREAD8[(qx >> shift) & 255] | _SPREAD8[(qy >> shift) & 255] << 1
                 | _SPREAD8[(qz >> shift) & 255] << 2) << (3 * shift)
    return code


def morton_order(centroids):
    """Indices of CENTROIDS (x, y, z tuples) sorted by the Morton code of their position in their
    bounding box on a 2^21 grid per axis (the box's longest side sets the scale); ties keep input order."""
    if not centroids:
        return []
    lo = [min(c[a] for c in centroids) for a in range(3)]
    side = max(max(c[a] for c in centroids) - lo[a] for a in range(3)) or 1.0
    scale = (2 ** 21 - 1) / side
    codes = [morton_code(*(int((c[a] - lo[a]) * scale) for a in range(3))) for c in centroids]
    return sorted(range(len(codes)), key=codes.__getitem__)


def reuse_distances(path):
    """How local the binary STL at PATH is (stl_reuse)."""
    with open(path, "rb") as f:
        return stl_reuse(f.read())


def stl_reuse(data):
    """How local the binary STL DATA is: the median and 90th percentile, over every corner whose
    point (exact coordinates) an earlier triangle used too, of the number of triangles back to that use."""
    n = struct.unpack_from("<I", data, 80)[0]
    last, gaps = {}, []
    for t in range(n):
        off = 96 + 50 * t
        for k in range(3):
            key = data[off + 12 * k:off + 12 * k + 12]
            prev = last.get(key)
            if prev is not None and prev != t:
                gaps.append(t - prev)
            last[key] = t
    if not gaps:
        return {"median": 0, "p90": 0}
    gaps.sort()
    return {"median": gaps[len(gaps) // 2], "p90": gaps[(9 * len(gaps)) // 10]}


def write_morton_copy(src, dst):
    """DST: the binary STL SRC with its 50-byte triangle records in Morton order of their centroids
    (header and records unchanged)."""
    with open(src, "rb") as f:
        data = f.read()
    n = struct.unpack_from("<I", data, 80)[0]
    if len(data) != 84 + 50 * n:
        raise RuntimeError(f"{src}: not a binary STL of {n} triangles")
    cen = [((ax + bx + cx) / 3, (ay + by + cy) / 3, (az + bz + cz) / 3)
           for _, _, _, ax, ay, az, bx, by, bz, cx, cy, cz, _ in struct.iter_unpack("<12fH", memoryview(data)[84:])]
    order = morton_order(cen)
    del cen
    copy = data[:84] + b"".join(data[84 + 50 * i:134 + 50 * i] for i in order)
    with open(dst, "wb") as f:
        f.write(copy)
    return {"elements": n, "element": "triangles", "from": os.path.basename(src),
            "reuse": stl_reuse(copy), "from_reuse": stl_reuse(data)}


def gen_part_own(path, target):
    lo, hi = 1e-4, 2.0  # count(h) decreases with h: bisect in log h
    for _ in range(40):
        mid = math.sqrt(lo * hi)
        if own_part_count(mid) > target:
            lo = mid
        else:
            hi = mid
    h = hi if abs(own_part_count(hi) - target) < abs(own_part_count(lo) - target) else lo
    tris = own_part_triangles(h)
    write_stl(path, tris)
    return {"elements": len(tris), "element": "triangles", "edge_length": h}


# ------------------------------------------------------ own generator: the inclusions (MSH 2.2/4.1)

def material_of(p):
    tag = 1
    for k, (c, r) in enumerate(SPHERES):
        if math.dist(p, c) < r:
            tag = 2 + k
    (bx, by, bz), (_, ly, _), r = CYLINDER
    if by <= p[1] <= by + ly and math.hypot(p[0] - bx, p[2] - bz) < r:
        tag = 4
    return tag


def own_inclusions(n):
    """A (2n x n x n)-cube grid on BOX, each cube split into the 6 Kuhn tets (positive volume)."""
    nx, ny, nz = 2 * n, n, n
    sx, sy, sz = BOX[0] / nx, BOX[1] / ny, BOX[2] / nz
    nodes = [(i * sx, j * sy, k * sz) for k in range(nz + 1) for j in range(ny + 1) for i in range(nx + 1)]
    nid = lambda i, j, k: 1 + i + (nx + 1) * (j + (ny + 1) * k)
    perms = [(0, 1, 2), (0, 2, 1), (1, 0, 2), (1, 2, 0), (2, 0, 1), (2, 1, 0)]
    kuhn = []
    for p in perms:
        path, v = [(0, 0, 0)], [0, 0, 0]
        for axis in p:
            v[axis] += 1
            path.append(tuple(v))
        e = [[path[t][a] - path[0][a] for a in range(3)] for t in (1, 2, 3)]
        det = (e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) - e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0])
               + e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]))
        kuhn.append(path if det > 0 else [path[0], path[2], path[1], path[3]])
    tets, mats = [], []
    for k in range(nz):
        for j in range(ny):
            for i in range(nx):
                for t in kuhn:
                    ids = [nid(i + d[0], j + d[1], k + d[2]) for d in t]
                    cen = tuple(sum(nodes[x - 1][a] for x in ids) / 4 for a in range(3))
                    tets.append(ids)
                    mats.append(material_of(cen))
    return nodes, tets, mats


def write_msh22_binary(path, nodes, tets, mats):
    with open(path, "wb") as f:
        f.write(b"$MeshFormat\n2.2 1 8\n" + struct.pack("<i", 1) + b"\n$EndMeshFormat\n")
        used = sorted(set(mats))
        f.write(f"$PhysicalNames\n{len(used)}\n".encode())
        for t in used:
            f.write(f'3 {t} "{MATERIALS[t]}"\n'.encode())
        f.write(b"$EndPhysicalNames\n")
        f.write(f"$Nodes\n{len(nodes)}\n".encode())
        rec = struct.Struct("<i3d")
        f.write(b"".join(rec.pack(i + 1, *p) for i, p in enumerate(nodes)))
        f.write(f"\n$EndNodes\n$Elements\n{len(tets)}\n".encode())
        f.write(struct.pack("<3i", 4, len(tets), 2))
        rec = struct.Struct("<7i")
        f.write(b"".join(rec.pack(e + 1, m, m, *t) for e, (t, m) in enumerate(zip(tets, mats))))
        f.write(b"\n$EndElements\n")


def write_msh41_binary(path, nodes, tets, mats):
    """MSH 4.1 binary: one volume entity per material (tag = material = physical tag); every node
    in the block of volume 1 (the matrix)."""
    used = sorted(set(mats))
    lo = [min(p[a] for p in nodes) for a in range(3)]
    hi = [max(p[a] for p in nodes) for a in range(3)]
    with open(path, "wb") as f:
        f.write(b"$MeshFormat\n4.1 1 8\n" + struct.pack("<i", 1) + b"\n$EndMeshFormat\n")
        f.write(f"$PhysicalNames\n{len(used)}\n".encode())
        for t in used:
            f.write(f'3 {t} "{MATERIALS[t]}"\n'.encode())
        f.write(b"$EndPhysicalNames\n$Entities\n")
        f.write(struct.pack("<4Q", 0, 0, 0, len(used)))
        for t in used:
            f.write(struct.pack("<i6dQiQ", t, *lo, *hi, 1, t, 0))
        f.write(b"\n$EndEntities\n$Nodes\n")
        f.write(struct.pack("<4Q", 1, len(nodes), 1, len(nodes)))
        f.write(struct.pack("<3iQ", 3, 1, 0, len(nodes)))
        f.write(struct.pack(f"<{len(nodes)}Q", *range(1, len(nodes) + 1)))
        f.write(b"".join(struct.pack("<3d", *p) for p in nodes))
        f.write(b"\n$EndNodes\n$Elements\n")
        f.write(struct.pack("<4Q", len(used), len(tets), 1, len(tets)))
        for t in used:
            block = [(e, tet) for e, (tet, m) in enumerate(zip(tets, mats)) if m == t]
            f.write(struct.pack("<3iQ", 3, t, 4, len(block)))
            rec = struct.Struct("<5Q")
            f.write(b"".join(rec.pack(e + 1, *tet) for e, tet in block))
        f.write(b"\n$EndElements\n")


def gen_inclusions_own(paths, target):
    n = max(2, round((target / 12) ** (1 / 3)))
    nodes, tets, mats = own_inclusions(n)
    write_msh22_binary(paths["2.2"], nodes, tets, mats)
    write_msh41_binary(paths["4.1"], nodes, tets, mats)
    return {"elements": len(tets), "element": "tets", "grid": [2 * n, n, n],
            "materials": {MATERIALS[t]: mats.count(t) for t in sorted(set(mats))}}


# ---------------------------------------------------- Gmsh workers (run under --gmsh-python)

def worker_gen_part(args):
    import gmsh
    gmsh.initialize(readConfigFiles=False)
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.option.setNumber("General.NumThreads", 1)
    occ = gmsh.model.occ
    box = occ.addBox(0, 0, 0, 6, 4, PART_H)
    occ.synchronize()
    vertical = [e for _, e in gmsh.model.getEntities(1)
                if abs(gmsh.model.getBoundingBox(1, e)[5] - gmsh.model.getBoundingBox(1, e)[2] - PART_H) < 1e-5]
    body = occ.fillet([box], vertical, [0.6])                       # rounded corners: curved faces
    boss1 = occ.addCylinder(3, 1, PART_H, 0, 0, 0.5, 0.75)
    boss2 = occ.addCylinder(5, 3, PART_H, 0, 0, 0.5, 0.75)
    body, _ = occ.fuse(body, [(3, boss1), (3, boss2)])
    occ.synchronize()
    foot = [e for _, e in gmsh.model.getEntities(1)                 # boss feet: circles at z = H
            if abs(gmsh.model.getBoundingBox(1, e)[2] - PART_H) < 1e-5 and abs(gmsh.model.getBoundingBox(1, e)[5] - PART_H) < 1e-5
            and abs(gmsh.model.getBoundingBox(1, e)[3] - gmsh.model.getBoundingBox(1, e)[0] - 1.5) < 1e-5]
    try:
        body = occ.fillet([t for _, t in body], foot, [0.15])
        filleted = len(foot)
    except Exception:
        filleted = 0  # no fillet at the boss feet with this OCC: the part keeps its sharp feet
    cutters = [(3, occ.addCylinder(x, y, -0.5, 0, 0, 2.5, r)) for x, y, r in
               ((1, 1, 0.45), (1, 3, 0.45), (3, 1, 0.35), (5, 3, 0.35), (3, 3, 0.3), (5, 1, 0.3))]
    cutters += [(3, occ.addCone(x, y, PART_H - 0.2, 0, 0, 0.2 + 1e-3, 0.3, 0.5)) for x, y in ((3, 3), (5, 1))]
    cutters.append((3, occ.addBox(0.6, 1.7, 0.5, 1.0, 0.6, 1.0)))  # a blind slot between the plain holes
    body, _ = occ.cut(body, cutters)
    occ.synchronize()
    area = sum(occ.getMass(2, s) for _, s in gmsh.model.getEntities(2))
    gmsh.option.setNumber("Mesh.MeshSizeFromCurvature", 0)
    gmsh.option.setNumber("Mesh.Algorithm", 6)

    def mesh(h):
        gmsh.model.mesh.clear()
        gmsh.option.setNumber("Mesh.MeshSizeMin", h)
        gmsh.option.setNumber("Mesh.MeshSizeMax", h)
        gmsh.model.mesh.generate(2)
        return len(gmsh.model.mesh.getElementsByType(2)[0])

    target = args["target"]
    h0 = math.sqrt(4 * area / (math.sqrt(3) * min(target, 4000)))
    n0 = mesh(h0)
    h = h0 * math.sqrt(n0 / target)
    n = mesh(h) if target > 4000 else n0
    if abs(n / target - 1) > 0.2 and target <= 1_000_000:
        h *= math.sqrt(n / target)
        n = mesh(h)
    gmsh.option.setNumber("Mesh.Binary", 1)
    gmsh.write(args["path"])
    faces = len(gmsh.model.getEntities(2))
    gmsh.finalize()
    return {"elements": n, "element": "triangles", "mesh_size": h, "area": area, "boss_feet_filleted": filleted,
            "cad_faces": faces}


def worker_gen_inclusions(args):
    import gmsh
    gmsh.initialize(readConfigFiles=False)
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.option.setNumber("General.NumThreads", 1)
    occ = gmsh.model.occ
    box = occ.addBox(0, 0, 0, *BOX)
    incl = [occ.addSphere(*c, r) for c, r in SPHERES] + [occ.addCylinder(*CYLINDER[0], *CYLINDER[1], CYLINDER[2])]
    out, out_map = occ.fragment([(3, box)], [(3, t) for t in incl])
    occ.synchronize()
    owner = {t: 1 for _, t in out}  # piece -> material: the last inclusion holding it, else the matrix
    for k in range(len(incl)):
        for _, t in out_map[1 + k]:
            owner[t] = 2 + k
    for mat in sorted(set(owner.values())):
        g = gmsh.model.addPhysicalGroup(3, [t for t, m in owner.items() if m == mat], mat)
        gmsh.model.setPhysicalName(3, g, MATERIALS[mat])
    gmsh.option.setNumber("Mesh.MeshSizeFromCurvature", 0)

    def mesh(h):
        gmsh.model.mesh.clear()
        gmsh.option.setNumber("Mesh.MeshSizeMin", h)
        gmsh.option.setNumber("Mesh.MeshSizeMax", h)
        gmsh.model.mesh.generate(3)
        return len(gmsh.model.mesh.getElementsByType(4)[0])

    target = args["target"]
    vol = BOX[0] * BOX[1] * BOX[2]
    h0 = (vol * 6 * math.sqrt(2) / min(target, 5000)) ** (1 / 3)
    n0 = mesh(h0)
    h = h0 * (n0 / target) ** (1 / 3)
    n = mesh(h) if target > 5000 else n0
    if abs(n / target - 1) > 0.2 and target <= 600_000:
        h *= (n / target) ** (1 / 3)
        n = mesh(h)
    gmsh.option.setNumber("Mesh.Binary", 1)
    for version, path in args["paths"].items():
        gmsh.option.setNumber("Mesh.MshFileVersion", float(version))
        gmsh.write(path)
    gmsh.finalize()
    return {"elements": n, "element": "tets", "mesh_size": h,
            "material_pieces": {MATERIALS[m]: sum(1 for x in owner.values() if x == m) for m in sorted(set(owner.values()))}}


# ------------------------------------------------------------------------------ sizes and cache

def parse_sizes(sizes):
    """The size levels of --sizes (a comma list of levels or of SIZE_SETS names), in order, each
    once; ValueError names an unknown one."""
    levels = []
    for s in sizes.split(","):
        for lv in SIZE_SETS.get(s, [s]):
            if lv not in LEVELS:
                raise ValueError(s)
            if lv not in levels:
                levels.append(lv)
    return levels


def remesh_options(inp):
    """The options `meshbrep remesh` gets on INP: radius-edge 1.5; for a volume also a largest tet
    about the input's density, its mean tet volume."""
    opts = ["--quality", "1.5"]
    if inp["kind"] == "volume":
        opts += ["--max-volume", f"{BOX[0] * BOX[1] * BOX[2] / inp['elements']:.3g}"]
    return opts


def prepare_inputs(levels, indir, generator, gmsh_py, timeout):
    """The inputs of LEVELS, in the order they are measured, as dicts: name, kind (surface or
    volume), level, path, format, elements, element; "args" for extract, "family" where it is more
    than the name's first word, "msh" for a volume, "reuse" for an STL, with_gmsh / with_remesh False
    where Gmsh or remesh are left out. A file is generated into INDIR (by GENERATOR: own, or occ
    through a Gmsh worker under GMSH_PY) unless the manifest lists it with the same parameters."""
    os.makedirs(indir, exist_ok=True)
    manifest_path = os.path.join(indir, "manifest.json")
    try:
        with open(manifest_path) as f:
            manifest = json.load(f)
    except (OSError, ValueError):
        manifest = {}
    inputs = []
    for level in levels:
        surfaces, volumes = LEVELS[level]
        for label, target in surfaces:
            path = os.path.join(indir, f"part_{generator}_{label}.stl")
            key = os.path.basename(path)
            want = {"version": GENERATOR_VERSION, "target": target}
            if not (os.path.exists(path) and manifest.get(key, {}).get("params") == want):
                print(f"bench: generating {key} ({generator}, ~{target} triangles)", flush=True)
                t0 = time.perf_counter()
                meta = (call_worker(gmsh_py, "gen-part", {"path": path, "target": target}, None) if generator == "occ"
                        else gen_part_own(path, target))
                meta.update(params=want, generator=generator, seconds=time.perf_counter() - t0)
                manifest[key] = meta
                with open(manifest_path, "w") as f:
                    json.dump(manifest, f, indent=1)
            mpath = path[:-len(".stl")] + "_morton.stl"
            mkey = os.path.basename(mpath)
            st = os.stat(path)  # a part generated again gets a new copy
            mwant = {"version": GENERATOR_VERSION, "from": key, "from_size": st.st_size, "from_mtime": int(st.st_mtime)}
            if not (os.path.exists(mpath) and manifest.get(mkey, {}).get("params") == mwant):
                print(f"bench: writing {mkey} (the triangles of {key} in Morton order)", flush=True)
                t0 = time.perf_counter()
                meta = write_morton_copy(path, mpath)
                meta.update(params=mwant, seconds=time.perf_counter() - t0)
                manifest[mkey] = meta
                with open(manifest_path, "w") as f:
                    json.dump(manifest, f, indent=1)
            inputs.append({"name": f"part {label}", "kind": "surface", "level": level, "path": path,
                           "format": "STL binary", "reuse": manifest[mkey]["from_reuse"],
                           **{k: manifest[key][k] for k in ("elements", "element")}})
            inputs.append({"name": f"part-morton {label}", "kind": "surface", "level": level, "path": mpath,
                           "format": "STL binary", "args": ["--order", "input"], "with_gmsh": False, "with_remesh": False,
                           **{k: manifest[mkey][k] for k in ("elements", "element", "reuse")}})
            inputs.append({"name": f"part --order input {label}", "family": "part --order input", "kind": "surface",
                           "level": level, "path": path, "format": "STL binary", "args": ["--order", "input"],
                           "with_gmsh": False, "with_remesh": False, "reuse": manifest[mkey]["from_reuse"],
                           **{k: manifest[key][k] for k in ("elements", "element")}})
        for label, target in volumes:
            paths = {v: os.path.join(indir, f"inclusions_{generator}_{label}_v{v.replace('.', '')}.msh") for v in ("2.2", "4.1")}
            key = os.path.basename(paths["4.1"])
            want = {"version": GENERATOR_VERSION, "target": target}
            if not (all(map(os.path.exists, paths.values())) and manifest.get(key, {}).get("params") == want):
                print(f"bench: generating {key} and MSH 2.2 ({generator}, ~{target} tets)", flush=True)
                t0 = time.perf_counter()
                meta = (call_worker(gmsh_py, "gen-inclusions", {"paths": paths, "target": target}, None)
                        if generator == "occ" else gen_inclusions_own(paths, target))
                meta.update(params=want, generator=generator, seconds=time.perf_counter() - t0)
                manifest[key] = meta
                with open(manifest_path, "w") as f:
                    json.dump(manifest, f, indent=1)
            for v, path in paths.items():
                inputs.append({"name": f"inclusions {label} msh{v}", "kind": "volume", "level": level, "path": path,
                               "format": f"MSH {v} binary", "msh": v,
                               **{k: manifest[key][k] for k in ("elements", "element")}})
    return inputs
