#!/usr/bin/env python3
"""The .inp output of `meshbrep remesh` runs in CalculiX: a straight bar of two materials (a square
rod through a square sheath, both the full length, made here with Gmsh) is remeshed to a mesh deck,
which a main deck *INCLUDEs with two materials on the ELSETs, the end `fixed` held by its NSET and a
tension on the end `loaded` as a *DSLOAD on its element-face SURFACE. Rod and sheath work in
parallel: the mean end displacement is F L / (E1 A1 + E2 A2) within 2 %, and the reactions sum to
the load within 0.1 %. Poisson's ratio 0: the held end then constrains no lateral contraction, and
the uniform strain of the bar is linear, which C3D4 holds exactly. And --temperature with a
field the input lacks, or with another output than .inp, is one line of error, status 2, no output.

calculix_bar.py MESHBREP WORK_DIR
"""
import os, re, shutil, subprocess, sys

cli, work = sys.argv[1:3]
ccx = shutil.which("ccx")
if not ccx:
    print("ccx (CalculiX, Debian calculix-ccx; scripts/setup installs it) not installed: skipped")
    sys.exit(77)
os.makedirs(work, exist_ok=True)
import gmsh

L, W, R = 10.0, 1.0, 0.4  # length along x, sheath width, rod width
E_SHEATH, E_ROD, P = 1000.0, 3000.0, 2.0
A_ROD = R * R
A_SHEATH = W * W - A_ROD

# The bar: two volumes (1 sheath, 2 rod), physical surfaces on the two ends and the skin.
src = os.path.join(work, "bar.msh")
gmsh.initialize(["-noenv"])
gmsh.option.setNumber("General.Terminal", 0)
occ = gmsh.model.occ
outer = occ.addBox(0, 0, 0, L, W, W)
inner = occ.addBox(0, (W - R) / 2, (W - R) / 2, L, R, R)
occ.fragment([(3, outer)], [(3, inner)])
occ.synchronize()
vols = gmsh.model.getEntities(3)
rod = [t for d, t in vols if abs(occ.getMass(3, t) - L * A_ROD) < 1e-9]
sheath = [t for d, t in vols if t not in rod]
assert len(rod) == 1 and len(sheath) == 1, vols
gmsh.model.addPhysicalGroup(3, sheath, 1)
gmsh.model.setPhysicalName(3, 1, "sheath")
gmsh.model.addPhysicalGroup(3, rod, 2)
gmsh.model.setPhysicalName(3, 2, "rod")
fixed, loaded, skin = [], [], []
for d, t in gmsh.model.getEntities(2):
    x0, y0, z0, x1, y1, z1 = gmsh.model.getBoundingBox(2, t)
    if x1 < 1e-5:
        fixed.append(t)
    elif x0 > L - 1e-5:
        loaded.append(t)
    elif min(y0, z0) < 1e-5 or max(y1, z1) > W - 1e-5:
        skin.append(t)
gmsh.model.addPhysicalGroup(2, fixed, 1)
gmsh.model.setPhysicalName(2, 1, "fixed")
gmsh.model.addPhysicalGroup(2, loaded, 2)
gmsh.model.setPhysicalName(2, 2, "loaded")
gmsh.model.addPhysicalGroup(2, skin, 3)
gmsh.model.setPhysicalName(2, 3, "skin")
gmsh.option.setNumber("Mesh.MeshSizeMax", 0.5)
gmsh.model.mesh.generate(3)
gmsh.write(src)
gmsh.finalize()

deck = os.path.join(work, "bar_mesh.inp")
r = subprocess.run([cli, "remesh", src, "-o", deck, "--size", "0.2"], capture_output=True, text=True)
if r.returncode != 0:
    sys.exit("remesh failed:\n" + r.stdout + r.stderr)
text = open(deck).read()
for head in ("*ELEMENT, TYPE=C3D4, ELSET=sheath", "*ELEMENT, TYPE=C3D4, ELSET=rod", "*NSET, NSET=fixed",
             "*SURFACE, NAME=loaded, TYPE=ELEMENT", "*SURFACE, NAME=SURFACE_1_2, TYPE=ELEMENT",
             "*SURFACE, NAME=SURFACE_1_2_FRONT, TYPE=ELEMENT"):
    if head not in text:
        sys.exit(f"{deck}: no '{head}'")

# --temperature NAME of a field the input lacks: one line, status 2, nothing written.
bad = os.path.join(work, "bad.inp")
r = subprocess.run([cli, "remesh", src, "-o", bad, "--temperature", "T"], capture_output=True, text=True)
if r.returncode != 2 or len(r.stderr.strip().split("\n")) != 1 or "no node field 'T'" not in r.stderr or os.path.exists(bad):
    sys.exit(f"--temperature T: status {r.returncode}, stderr {r.stderr!r}")

r = subprocess.run([cli, "remesh", src, "-o", os.path.join(work, "bad.msh"), "--temperature", "T"], capture_output=True, text=True)
if r.returncode != 2 or "applies to an .inp output only" not in r.stderr:
    sys.exit(f"--temperature with .msh: status {r.returncode}, stderr {r.stderr!r}")

main = os.path.join(work, "bar.inp")
with open(main, "w") as f:
    f.write(f"""*HEADING
Two-material bar in tension
*INCLUDE, INPUT=bar_mesh.inp
*MATERIAL, NAME=SOFT
*ELASTIC
{E_SHEATH}, 0.0
*MATERIAL, NAME=STIFF
*ELASTIC
{E_ROD}, 0.0
*SOLID SECTION, ELSET=sheath, MATERIAL=SOFT
*SOLID SECTION, ELSET=rod, MATERIAL=STIFF
*BOUNDARY
fixed, 1, 3, 0.0
*STEP
*STATIC
*DSLOAD
loaded, P, {-P}
*NODE PRINT, NSET=loaded
U
*NODE PRINT, NSET=fixed, TOTALS=ONLY
RF
*END STEP
""")
r = subprocess.run([ccx, "-i", "bar"], cwd=work, capture_output=True, text=True)
if r.returncode != 0 or "ERROR" in r.stdout:
    sys.exit("ccx failed:\n" + r.stdout[-3000:] + r.stderr)

dat = open(os.path.join(work, "bar.dat")).read()
blocks = re.split(r"\n(?= \S)", dat)
ux, total = [], None
for b in blocks:
    lines = [l for l in b.strip().split("\n") if l.strip()]
    if not lines:
        continue
    if lines[0].startswith("displacements") and "LOADED" in lines[0]:
        ux = [float(l.split()[1]) for l in lines[1:]]
    if lines[0].startswith("total force") and "FIXED" in lines[0]:
        total = [float(v) for v in lines[1].split()]
if not ux or total is None:
    sys.exit("bar.dat: no displacements of LOADED or total force of FIXED:\n" + dat[:2000])

F = P * W * W
want = F * L / (E_SHEATH * A_SHEATH + E_ROD * A_ROD)
mean = sum(ux) / len(ux)
print(f"tip displacement {mean:.6g} (analytic {want:.6g}, {100 * (mean / want - 1):+.3f} %), "
      f"reaction {total[0]:.6g} (load {F:g}), {len(ux)} nodes on the loaded end")
ok = abs(mean / want - 1) < 0.02 and abs(-total[0] / F - 1) < 1e-3 and abs(total[1]) < 1e-6 * F and abs(total[2]) < 1e-6 * F
sys.exit(0 if ok else "out of tolerance")
