// Spatial order of a polygon soup: the polygons sorted along a Morton (Z-order) curve of
// their centroids, so that the uses of one point lie close together in every table the stages walk
// (in the order a mesher writes, they drift thousands of triangles apart as the mesh grows, and
// the stages' per-vertex and per-edge lookups fall out of the caches). Plain tables in and out.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "meshbrep/mesh.hpp"

namespace meshbrep {

// The order of the triangles the BRep is built on: the input's, or Morton order of the polygons'
// centroids (then MF and MV ids follow that order, and ExtractResult::triangle_polygon maps back).
// automatic, the default: Morton order for polygon input, whose file order is often scattered (a
// mesher's order puts the triangles around one point thousands apart at millions of triangles, and
// every stage's lookups then miss the caches), and the input's order for a surface or
// volume mesh given as such, without a note. Like Gmsh's Mesh.Renumber and TetGen's point sort,
// the fast order is the default; `input` keeps the file's.
enum class TriangleOrder : std::uint8_t { input, morton, automatic };

// The order polygon input is built in under ORDER: automatic is morton.
constexpr TriangleOrder polygon_order(TriangleOrder order) {
    return order == TriangleOrder::automatic ? TriangleOrder::morton : order;
}

// "input" / "morton" / "auto" (the CLI's --order, Python's order=; the JSON's options.order is the
// order the MFs are in, never auto); triangle_order throws InvalidInput for any other name.
const char* order_name(TriangleOrder order);
TriangleOrder triangle_order(std::string_view name);

// The Morton code of a point of the unit grid: the 21 low bits of QX, QY, QZ interleaved, x in bit
// 0, y in bit 1, z in bit 2 of each triple.
std::uint64_t morton_code(std::uint32_t qx, std::uint32_t qy, std::uint32_t qz);

// The bits per axis of the Morton grid for POLYGONS polygons: ceil(log2(POLYGONS) / 2) + 1, 2 to
// 10. A surface of n triangles crosses about n cells of a 2^b grid when 4^b is about n, so up to
// 262,144 polygons the grid has about 4 cells per triangle along the surface, and no finer one
// orders the triangles better for the caches; from there on a cell holds a few triangles, in
// their input order, which the caches do not mind (so a finer grid gains nothing on larger
// inputs either). 30-bit codes make a key of 8 bytes with its index, sorted in 3 radix passes.
int morton_grid_bits(std::size_t polygons);

// The polygons of SOUP in Morton order of their centroids (the mean of their corners) on a grid of
// 2^morton_grid_bits(n) cells per axis over the centroids' bounding box, whose longest side sets
// the scale; ties keep the input order. ORDER[i] = the input polygon at position i. Throws
// InvalidInput as validate_soup.
std::vector<PolygonId> morton_polygon_order(const PolygonSoup& soup);

// Throws InvalidInput, naming the position, unless ORDER is a permutation of 0 .. POLYGONS - 1.
void check_polygon_order(const std::vector<PolygonId>& order, std::size_t polygons);

// Whether SOUP has STL's layout: every polygon a triangle with its own three points, polygon p being
// points 3p, 3p + 1, 3p + 2.
bool has_stl_layout(const PolygonSoup& soup);

// SOUP with its polygons (and their tags) in ORDER, a permutation of them, and its points
// renumbered by first use in that order, the points no polygon uses after them in input order.
// FREE (SOUP itself, or null) has its points emptied once they are copied. Throws InvalidInput as
// validate_soup and check_polygon_order.
PolygonSoup reorder_polygons(const PolygonSoup& soup, const std::vector<PolygonId>& order,
                             IdVector<MeshVertexId, Point>* free = nullptr);

}  // namespace meshbrep
