// Malformed volume-mesh files (tests/data/bad/volume/): each must fail with IoError naming the
// file, the line and the defect, quickly and without a large allocation.
#include <catch2/catch.hpp>

#include <chrono>
#include <string>

#include "meshbrep/errors.hpp"
#include "meshbrep/read.hpp"

using namespace meshbrep;

namespace {

const std::string kBad = std::string(MESHBREP_TEST_DATA) + "/bad/volume/";

// Reads NAME, expects IoError at LINE whose message contains WHAT.
void expect_error(const std::string& name, std::uint64_t line, const std::string& what) {
    INFO(name);
    auto t0 = std::chrono::steady_clock::now();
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
    CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < 1.0);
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
