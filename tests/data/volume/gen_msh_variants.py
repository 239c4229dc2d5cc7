# Writes two_boxes_{22a,22b,41a,41b}.msh: one small two-region tet mesh (two unit boxes side by side,
# physical volumes "left"=1 / "right"=2, physical surface "skin"=10 over the outer boundary) saved in
# MSH 2.2 ascii, 2.2 binary, 4.1 ascii and 4.1 binary. Run: /usr/bin/python3 gen_msh_variants.py
import gmsh
gmsh.initialize()
gmsh.option.setNumber("General.Terminal", 0)
gmsh.model.add("two_boxes")
a = gmsh.model.occ.addBox(0, 0, 0, 1, 1, 1)
b = gmsh.model.occ.addBox(1, 0, 0, 1, 1, 1)
gmsh.model.occ.fragment([(3, a)], [(3, b)])
gmsh.model.occ.synchronize()
gmsh.model.addPhysicalGroup(3, [a], 1)
gmsh.model.setPhysicalName(3, 1, "left")
gmsh.model.addPhysicalGroup(3, [b], 2)
gmsh.model.setPhysicalName(3, 2, "right")
skin = [t for (d, t) in gmsh.model.getBoundary([(3, a), (3, b)], combined=True, oriented=False)]
gmsh.model.addPhysicalGroup(2, skin, 10)
gmsh.model.setPhysicalName(2, 10, "skin")
gmsh.option.setNumber("Mesh.MeshSizeMax", 0.5)
gmsh.model.mesh.generate(3)
for name, ver, binary in [("22a", 2.2, 0), ("22b", 2.2, 1), ("41a", 4.1, 0), ("41b", 4.1, 1)]:
    gmsh.option.setNumber("Mesh.MshFileVersion", ver)
    gmsh.option.setNumber("Mesh.Binary", binary)
    gmsh.write("two_boxes_%s.msh" % name)
gmsh.finalize()
