#!/usr/bin/env python3
"""Generates examples/three_blocks.msh: the multi-material solid of Krysl & Ortiz §10.5.

Two large blocks side by side, both pierced by a third, smaller bar that passes through tunnels in
them and sticks out on both sides; meshed conformingly by Gmsh (OpenCASCADE fragments) as MSH 2.2
with one physical volume per block (tags 1, 2, 3). Each large block's shell has genus 1. Run with Debian's python3: /usr/bin/python3 make_three_blocks.py
"""
import sys
import gmsh

out = sys.argv[1] if len(sys.argv) > 1 else "three_blocks.msh"
gmsh.initialize()
gmsh.option.setNumber("General.Terminal", 0)
gmsh.model.add("three_blocks")
occ = gmsh.model.occ
lower = occ.addBox(0, 0, 0, 2, 2, 2)            # "lower" and "upper" are the left and right blocks
upper = occ.addBox(2, 0, 0, 2, 2, 2)
bar = occ.addBox(-0.5, 0.7, 0.7, 5, 0.6, 0.6)   # runs through both blocks, out on both ends
out_tags, out_map = occ.fragment([(3, lower), (3, upper)], [(3, bar)])
occ.synchronize()
# out_map[i] lists the pieces of input i; the bar's pieces are those of input 2.
bar_pieces = {t for _, t in out_map[2]}
lower_pieces = {t for _, t in out_map[0]} - bar_pieces
upper_pieces = {t for _, t in out_map[1]} - bar_pieces
for tag, pieces, name in ((1, lower_pieces, "left"), (2, upper_pieces, "right"), (3, bar_pieces, "bar")):
    gmsh.model.addPhysicalGroup(3, sorted(pieces), tag)
    gmsh.model.setPhysicalName(3, tag, name)
gmsh.option.setNumber("Mesh.MeshSizeMax", 0.3)
gmsh.option.setNumber("Mesh.MshFileVersion", 2.2)
gmsh.model.mesh.generate(3)
gmsh.write(out)
gmsh.finalize()
