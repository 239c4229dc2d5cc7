// The mesh type of one TF's patch during surface remeshing: a CGAL Surface_mesh over the
// exact-predicates kernel (what isotropic_remeshing works on), shared by the stages that edit it.
#pragma once

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

namespace meshbrep::patch {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P3 = K::Point_3;
using V3 = K::Vector_3;
using Mesh = CGAL::Surface_mesh<P3>;
using VD = Mesh::Vertex_index;
using HD = Mesh::Halfedge_index;
using ED = Mesh::Edge_index;
using FD = Mesh::Face_index;
using EdgeFlags = Mesh::Property_map<ED, bool>;

}  // namespace meshbrep::patch
