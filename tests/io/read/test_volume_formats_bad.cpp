// Malformed volume-mesh files (tests/data/bad/volume/): each must fail with IoError naming the
// file, the line and the defect, quickly and without a large allocation.
#include <catch2/catch.hpp>

#include <string>

#include "meshbrep/errors.hpp"
#include "meshbrep/read.hpp"
#include "util/stopwatch.hpp"

using namespace meshbrep;

namespace {

const std::string kBad = std::string(MESHBREP_TEST_DATA) + "/bad/volume/";

// Reads NAME, expects IoError at LINE whose message contains WHAT.
void expect_error(const std::string& name, std::uint64_t line, const std::string& what) {
    INFO(name);
    const Stopwatch watch;  // a malformed file must fail at once, never hang
    try {
        read_mesh(kBad + name);
        FAIL("no error for " << name);
    } catch (const IoError& e) {
        std::string msg = e.what();
        INFO(msg);
        CHECK(e.file() == kBad + name);
        CHECK(msg.find(kBad + name) == 0);
        CHECK(e.line() == line);
        CHECK(msg.find(what) != std::string::npos);
    }
    CHECK(watch.seconds() < 1.0);
}

// Reads INPUT, expects IoError in file ERRFILE (a TetGen sibling may be the one at fault).
void expect_error_in(const std::string& input, const std::string& errfile, std::uint64_t line, const std::string& what) {
    INFO(input);
    const Stopwatch watch;  // a malformed file must fail at once, never hang
    try {
        read_mesh(kBad + input);
        FAIL("no error for " << input);
    } catch (const IoError& e) {
        std::string msg = e.what();
        INFO(msg);
        CHECK(e.file() == kBad + errfile);
        CHECK(msg.find(kBad + errfile) == 0);
        CHECK(e.line() == line);
        CHECK(msg.find(what) != std::string::npos);
    }
    CHECK(watch.seconds() < 1.0);
}

}  // namespace

TEST_CASE("bad MSH files fail with file, line and defect", "[volume_formats][bad][msh]") {
    expect_error("msh_empty.msh", 1, "empty file");
    expect_error("msh_truncated.msh", 14, "unexpected end of file");
    expect_error("msh_garbage.msh", 1, "not a Gmsh MSH file");
    expect_error("msh_huge_count.msh", 5, "number of nodes 4000000000 is more than the remaining");
    expect_error("msh_undefined_node.msh", 13, "references undefined node 9");
    expect_error("msh_node_zero.msh", 13, "references undefined node 0");
    expect_error("msh_nan.msh", 7, "non-finite number 'nan'");
    expect_error("msh_inf.msh", 8, "non-finite number 'inf'");
    expect_error("msh_1e400.msh", 9, "number out of range: '1e400'");
    expect_error("msh_token.msh", 13, "expected a node number, found 'three'");
    expect_error("msh_version3.msh", 2, "unsupported MSH version '3.0'");
    expect_error("msh_version1.msh", 1, "MSH 1.0 is not supported");
    expect_error("msh_dup_node.msh", 4, "node 1 defined twice");
    expect_error("msh_no_end.msh", 7, "expected $EndNodes");
    expect_error("msh_bin_truncated.msh", 5, "number of nodes 4 is more than the remaining");
    expect_error("msh_bin_huge_blocks.msh", 5, "number of node blocks 1099511627776 is more than the remaining");
    expect_error("msh_bin_nan.msh", 5, "non-finite node coordinate");
    expect_error("msh_data_truncated.msh", 25, "unexpected end of file, expected a node tag");
    expect_error("msh_data_unknown_node.msh", 25, "$NodeData 'T': node 9 is not in $Nodes");
    expect_error("msh_data_nan_count.msh", 23, "expected number of entries, found 'nan'");
    expect_error("msh_data_huge_count.msh", 23, "number of entries 4000000000 is more than the remaining");
    expect_error("msh_data_components.msh", 34, "$NodeData 'T': 3 components, an earlier section of this name has 1");
    expect_error("msh_data_unknown_element.msh", 23, "$ElementData 'e': element 7 is not in $Elements");
    expect_error("msh_data_bin_truncated.msh", 13, "number of entries 4 is more than the remaining");
}

TEST_CASE("bad Medit files fail with file, line and defect", "[volume_formats][bad][medit]") {
    expect_error("medit_empty.mesh", 1, "empty file");
    expect_error("medit_garbage.mesh", 1, "not a Medit mesh");
    expect_error("medit_huge_count.mesh", 4, "number of vertices 4000000000 is more than the remaining");
    expect_error("medit_index_range.mesh", 11, "vertex index 5 out of range [1, 4]");
    expect_error("medit_index_zero.mesh", 11, "vertex index 0 out of range [1, 4]");
    expect_error("medit_nan.mesh", 6, "non-finite number 'NaN'");
    expect_error("medit_overlong_block.mesh", 12, "expected a Medit keyword, found the number");
    expect_error("medit_token.mesh", 11, "expected a vertex index, found 'x'");
    expect_error("medit_truncated.mesh", 12, "unexpected end of file");
    expect_error("medit_unknown_keyword.mesh", 9, "unknown Medit keyword 'FancyStuff'");
    expect_error("medit_version.mesh", 1, "Medit version (MeshVersionFormatted) 9 out of range");
}

TEST_CASE("bad MFEM files fail with file, line and defect", "[volume_formats][bad][mfem]") {
    expect_error("mfem_version.mesh", 1, "unsupported MFEM mesh version 'MFEM mesh v1.3'");
    expect_error("mfem_nc.mesh", 1, "unsupported MFEM mesh variant 'MFEM NC mesh v1.0'");
    expect_error("mfem_index_range.mesh", 8, "vertex index 4 out of range [0, 4)");
    expect_error("mfem_huge_count.mesh", 7, "number of elements 4000000000 is more than the remaining");
    expect_error("mfem_truncated.mesh", 12, "number of vertices 4 is more than the remaining");
    expect_error("mfem_geometry.mesh", 8, "unknown MFEM geometry type 9");
    expect_error("mfem_curved.mesh", 11, "curved MFEM mesh");
    expect_error("mfem_inf.mesh", 15, "non-finite number '-inf'");
}

TEST_CASE("bad VTK legacy files fail with file, line and defect", "[volume_formats][bad][vtk]") {
    expect_error_in("vtk_1e400.vtk", "vtk_1e400.vtk", 8, "number out of range: '1e400'");
    expect_error_in("vtk_bin_truncated.vtk", "vtk_bin_truncated.vtk", 5, "12 binary values of 8 bytes do not fit the remaining 24 byte");
    expect_error_in("vtk_cells_size.vtk", "vtk_cells_size.vtk", 10, "4000000000 values are more than the remaining 11 bytes can h");
    expect_error_in("vtk_empty.vtk", "vtk_empty.vtk", 1, "empty file");
    expect_error_in("vtk_garbage.vtk", "vtk_garbage.vtk", 3, "expected ASCII or BINARY, found '");
    expect_error_in("vtk_huge_count.vtk", "vtk_huge_count.vtk", 5, "12000000000 values are more than the remaining 7 bytes can h");
    expect_error_in("vtk_index_range.vtk", "vtk_index_range.vtk", 10, "cell 0: point index 7 out of range [0, 4)");
    expect_error_in("vtk_nan.vtk", "vtk_nan.vtk", 7, "non-finite number 'nan'");
    expect_error_in("vtk_structured.vtk", "vtk_structured.vtk", 4, "VTK dataset 'STRUCTURED_POINTS' is not supported");
    expect_error_in("vtk_token.vtk", "vtk_token.vtk", 11, "expected an integer value, found 'two'");
    expect_error_in("vtk_truncated.vtk", "vtk_truncated.vtk", 10, "5 values are more than the remaining 6 bytes can hold");
    expect_error_in("vtk_type_count.vtk", "vtk_type_count.vtk", 10, "cell 0 of VTK type 12 has 4 nodes, expected 8");
    expect_error_in("vtk_version.vtk", "vtk_version.vtk", 1, "unsupported VTK legacy version '9.9'");
}

TEST_CASE("bad VTU files fail with file, line and defect", "[volume_formats][bad][vtu]") {
    expect_error_in("vtu_base64.vtu", "vtu_base64.vtu", 6, "DataArray 'Points': invalid base64 data");
    expect_error_in("vtu_compressor.vtu", "vtu_compressor.vtu", 2, "unsupported compressor 'vtkLZ4DataCompressor'");
    expect_error_in("vtu_count.vtu", "vtu_count.vtu", 6, "Points hold 4 points, NumberOfPoints says 4000000000");
    expect_error_in("vtu_empty.vtu", "vtu_empty.vtu", 1, "empty file");
    expect_error_in("vtu_garbage.vtu", "vtu_garbage.vtu", 1, "malformed attribute in XML tag <VTKFile>");
    expect_error_in("vtu_header.vtu", "vtu_header.vtu", 6, "DataArray 'Points': header says 4294967295 bytes, only 4 pre");
    expect_error_in("vtu_index_range.vtu", "vtu_index_range.vtu", 11, "cell 0: point index 9 out of range [0, 4)");
    expect_error_in("vtu_nan.vtu", "vtu_nan.vtu", 7, "non-finite number 'NaN'");
    expect_error_in("vtu_token.vtu", "vtu_token.vtu", 12, "expected an integer, found 'x'");
    expect_error_in("vtu_truncated.vtu", "vtu_truncated.vtu", 14, "unterminated attribute value");
    expect_error_in("vtu_type.vtu", "vtu_type.vtu", 6, "unsupported DataArray type 'Float128'");
}

TEST_CASE("bad TetGen files fail with file, line and defect", "[volume_formats][bad][tg]") {
    expect_error_in("tg_empty.node", "tg_empty.node", 1, "empty .node file");
    expect_error_in("tg_face.face", "tg_face.face", 2, "face 0: point index 4 out of range [0, 3]");
    expect_error_in("tg_face.node", "tg_face.face", 2, "face 0: point index 4 out of range [0, 3]");
    expect_error_in("tg_huge.node", "tg_huge.node", 1, "number of points 4000000000 is more than the remaining 9 byt");
    expect_error_in("tg_nan.node", "tg_nan.node", 3, "non-finite number 'inf'");
    expect_error_in("tg_npt.ele", "tg_npt.ele", 1, "nodes per tetrahedron must be 4 or 10, found 7");
    expect_error_in("tg_npt.node", "tg_npt.ele", 1, "nodes per tetrahedron must be 4 or 10, found 7");
    expect_error_in("tg_orphan.ele", "tg_orphan.ele", 0, "TetGen mesh needs its .node file");
    expect_error_in("tg_range.ele", "tg_range.ele", 2, "tetrahedron 1: point index 5 out of range [1, 4]");
    expect_error_in("tg_range.node", "tg_range.ele", 2, "tetrahedron 1: point index 5 out of range [1, 4]");
    expect_error_in("tg_token.node", "tg_token.node", 3, "expected a coordinate, found 'zero'");
    expect_error_in("tg_zero.ele", "tg_zero.ele", 2, "tetrahedron 1: point index 0 out of range [1, 4]");
    expect_error_in("tg_zero.node", "tg_zero.ele", 2, "tetrahedron 1: point index 0 out of range [1, 4]");
}

TEST_CASE("bad Abaqus files fail with file, line and defect", "[volume_formats][bad][abq]") {
    expect_error_in("abq_1e400.inp", "abq_1e400.inp", 3, "number out of range: '1e400'");
    expect_error_in("abq_continued.inp", "abq_continued.inp", 7, "element continues past the end of the file");
    expect_error_in("abq_empty.inp", "abq_empty.inp", 1, "empty file");
    expect_error_in("abq_garbage.inp", "abq_garbage.inp", 1, "not an Abaqus input file");
    expect_error_in("abq_include.inp", "abq_include.inp", 6, "*INCLUDE: no file");
    expect_error_in("abq_nan.inp", "abq_nan.inp", 3, "non-finite number 'nan'");
    expect_error_in("abq_no_type.inp", "abq_no_type.inp", 6, "*ELEMENT without TYPE=");
    expect_error_in("abq_node_count.inp", "abq_node_count.inp", 7, "element of type C3D8 has 4 nodes, expected 8");
    expect_error_in("abq_token.inp", "abq_token.inp", 7, "expected a node number, found 'x'");
    expect_error_in("abq_undefined_node.inp", "abq_undefined_node.inp", 7, "element 1 references undefined node 9");
    expect_error_in("abq_unknown_set.inp", "abq_unknown_set.inp", 9, "*ELSET refers to undefined set 'NOSUCH'");
}
