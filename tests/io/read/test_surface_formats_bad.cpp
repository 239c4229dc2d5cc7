// Malformed surface files (tests/data/bad/surface, made by make_fixtures.py there): each must fail
// fast with an IoError that names the file, the line where there is one, and the defect.
#include <catch2/catch.hpp>


#include "surface_test_util.hpp"
#include "util/stopwatch.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {

struct Case {
    const char* file;
    const char* where;   // "FILE:LINE: " prefix expected after the path ("" = no line: "FILE: ")
    const char* defect;  // a phrase of the message naming the defect
};

const Case kCases[] = {
    {"empty.stl", "", "empty file"},
    {"empty.obj", "", "empty file"},
    {"empty.off", "", "empty file"},
    {"empty.ply", "", "empty file"},
    {"truncated_binary.stl", "", "declares 10 triangles (584 bytes) but the file has 234 bytes"},
    {"count_wraps_32bit.stl", "", "declares 85899346 triangles (4294967384 bytes)"},
    {"truncated_ascii.stl", ":5", "unexpected end of file"},
    {"garbage.stl", "", "binary STL size mismatch"},
    {"garbage.obj", ":1", "expected an OBJ statement"},
    {"garbage.off", ":1", "expected an OFF header"},
    {"garbage.ply", ":1", "not a PLY file"},
    {"nan.stl", ":5", "non-finite number 'nan'"},
    {"index_zero.obj", ":4", "vertex index 0"},
    {"relative_out_of_range.obj", ":4", "relative vertex index -5"},
    {"index_out_of_range.obj", ":4", "vertex index 9 out of range"},
    {"inf.obj", ":2", "non-finite number 'inf'"},
    {"non_numeric.obj", ":2", "expected a vertex coordinate, found 'O'"},
    {"huge_counts.off", ":2", "declares 4000000000 vertices"},
    {"index_out_of_range.off", ":6", "vertex index 7 out of range"},
    {"out_of_range_literal.off", ":4", "number out of range: '1e400'"},
    {"non_numeric.off", ":4", "found 'zero'"},
    {"truncated.off", ":2", "truncated file or wrong count"},
    {"index_out_of_range.ply", ":13", "vertex index 5 out of range"},
    {"nan.ply", ":11", "non-finite number 'NaN'"},
    {"unsupported_version.ply", ":2", "unsupported PLY version '2.0'"},
    {"unsupported_format.ply", ":2", "unsupported PLY format 'binary_middle_endian'"},
    {"huge_counts.ply", ":3", "declares 4000000000 items"},
    {"list_count_2pow32.ply", "", "declares 4294967295 items"},
    {"truncated_binary.ply", ":3", "truncated file or wrong count"},
};

}  // namespace

TEST_CASE("every malformed surface file fails fast naming file, line and defect", "[bad]") {
    for (const auto& c : kCases) {
        INFO(c.file);
        std::string path = test::data_path(std::string("bad/surface/") + c.file);
        const meshbrep::Stopwatch watch;  // a malformed file must fail at once, never hang
        std::string e = test::read_error(path);
        CHECK(watch.seconds() < 1.0);
        CHECK_THAT(e, StartsWith(path + c.where + ": "));
        CHECK_THAT(e, Contains(c.defect));
    }
}

TEST_CASE("a directory and a missing path are errors naming the path", "[bad]") {
    std::string dir = test::data_path("bad/surface");
    CHECK_THAT(test::read_error(dir), StartsWith(dir + ": ") && Contains("directory"));
    std::string missing = test::data_path("bad/surface/no_such_file.stl");
    CHECK_THAT(test::read_error(missing), StartsWith(missing + ": ") && Contains("no such file"));
}

TEST_CASE("a face with fewer than 3 corners and an unknown format are errors", "[bad]") {
    auto two = test::temp_file("two.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n");
    CHECK_THAT(test::read_error(two), Contains(two + ":3: ") && Contains("2 vertices"));
    auto odd = test::temp_file("odd.xyz", "hello world\n");
    CHECK_THAT(test::read_error(odd), Contains("unknown mesh format"));
}
