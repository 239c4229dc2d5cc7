// ASCII MSH tables parsed on threads (io/parallel_lines.hpp): the same tables and the same errors
// for 1, 2 and 3 threads, including tables the split cannot take (blank lines, records spread over
// lines), which fall back to the sequential parse.
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "io/read/parallel_lines.hpp"
#include "io/read/readers.hpp"
#include "meshbrep/errors.hpp"
#include "meshbrep/read.hpp"

using namespace meshbrep;

namespace {

constexpr int kNodes = 40'000, kTets = 50'000;  // both above two pieces of kParallelLinesMin

int node_of(int e, int j) { return 1 + (e * 7 + j * 1'301) % kNodes; }

// One node block and a block of tets (tag 5), plus a small triangle block.
std::string msh41(int bad_element = -1, int blank_after_node = -1) {
    std::string s = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 " + std::to_string(kNodes) + " 1 " +
                    std::to_string(kNodes) + "\n3 1 0 " + std::to_string(kNodes) + "\n";
    for (int i = 1; i <= kNodes; ++i) s += std::to_string(i) + "\n";
    for (int i = 1; i <= kNodes; ++i) {
        s += std::to_string(i * 0.5) + " " + std::to_string(i % 7) + " " + std::to_string(-i % 13) + "\n";
        if (i == blank_after_node) s += "\n";
    }
    s += "$EndNodes\n$Elements\n2 " + std::to_string(kTets + 1) + " 1 " + std::to_string(kTets + 1) + "\n";
    s += "2 1 2 1\n1 1 2 3\n";
    s += "3 5 4 " + std::to_string(kTets) + "\n";
    for (int e = 0; e < kTets; ++e) {
        s += std::to_string(e + 2);
        for (int j = 0; j < 4; ++j) {
            s += ' ';
            s += std::to_string(e == bad_element && j == 2 ? kNodes + 9 : node_of(e, j));
        }
        s += "\n";
    }
    return s + "$EndElements\n";
}

// MSH 2.2: nodes "id x y z" (one record spread over two lines when SPLIT_NODE is given).
std::string msh22(int split_node = -1) {
    std::string s = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n" + std::to_string(kNodes) + "\n";
    for (int i = 1; i <= kNodes; ++i)
        s += std::to_string(i) + " " + std::to_string(i * 0.25) + (i == split_node ? "\n" : " ") + std::to_string(i % 5) + " 1\n";
    s += "$EndNodes\n$Elements\n" + std::to_string(kTets) + "\n";
    for (int e = 0; e < kTets; ++e) {
        // now and then a line element (read and counted, not kept), a triangle (a facet) and an
        // element of a type the reader does not know (skipped with a note)
        if (e % 9'001 == 5) {
            s += std::to_string(e + 1) + " 1 2 3 3 " + std::to_string(node_of(e, 0)) + " " + std::to_string(node_of(e, 1)) + "\n";
            continue;
        }
        if (e % 7'919 == 11) {
            s += std::to_string(e + 1) + " 2 2 9 9 " + std::to_string(node_of(e, 0)) + " " + std::to_string(node_of(e, 1)) + " " +
                 std::to_string(node_of(e, 2)) + "\n";
            continue;
        }
        if (e % 12'007 == 3) {
            s += std::to_string(e + 1) + " 199 0 1 2 3\n";
            continue;
        }
        s += std::to_string(e + 1) + " 4 2 7 7";
        for (int j = 0; j < 4; ++j) {
            s += ' ';
            s += std::to_string(node_of(e, j));
        }
        s += "\n";
    }
    return s + "$EndElements\n";
}

MeshInput read_input(const std::string& text, unsigned threads) {
    ReadOptions o;
    o.threads = threads;
    return io::read_msh("t.msh", text, o);
}

VolumeMesh read(const std::string& text, unsigned threads) { return std::get<VolumeMesh>(read_input(text, threads).mesh); }

void check_same(const VolumeMesh& a, const VolumeMesh& b) {
    CHECK(a.points.raw() == b.points.raw());
    CHECK(a.cell_nodes.items() == b.cell_nodes.items());
    CHECK(a.cell_nodes.offsets() == b.cell_nodes.offsets());
    CHECK(a.cell_type.raw() == b.cell_type.raw());
    CHECK(a.cell_tag.raw() == b.cell_tag.raw());
    CHECK(a.facet_nodes.items() == b.facet_nodes.items());
    CHECK(a.facet_tag.raw() == b.facet_tag.raw());
}

std::string error_of(const std::string& text, unsigned threads) {
    try {
        read(text, threads);
    } catch (const IoError& e) {
        return e.what();
    }
    return "no error";
}

}  // namespace

TEST_CASE("ASCII MSH 4.1 and 2.2 read the same on 1, 2 and 3 threads", "[msh][threads]") {
    for (const std::string& text : {msh41(), msh41(-1, 20'000), msh22(), msh22(30'000)}) {
        const MeshInput in = read_input(text, 1);
        const VolumeMesh& one = std::get<VolumeMesh>(in.mesh);
        REQUIRE(one.num_cells() > 49'000);
        for (unsigned threads : {2u, 3u}) {
            const MeshInput many = read_input(text, threads);
            CHECK(many.report.elements == in.report.elements);
            CHECK(many.report.notes == in.report.notes);
        }
        CHECK(one.points.size() == kNodes);
        CHECK(one.cell_nodes.items()[4 * 1 + 2] == MeshVertexId(node_of(1, 2) - 1));  // node n is point n - 1
        for (unsigned threads : {2u, 3u}) check_same(read(text, threads), one);
    }
}

TEST_CASE("an error in a table parsed on threads names the same line as on one thread", "[msh][threads]") {
    const std::string text = msh41(41'000);  // a tet late in its block refers to an undefined node
    const std::string one = error_of(text, 1);
    CHECK(one.find("references undefined node " + std::to_string(kNodes + 9)) != std::string::npos);
    CHECK(one.find("t.msh:" + std::to_string(8 + 2 * kNodes + 5 + 41'000) + ":") == 0);
    CHECK(error_of(text, 2) == one);
    CHECK(error_of(text, 3) == one);
    // MSH 2.2: an element line with a node too many, late in the table
    std::string text22 = msh22();
    const std::string line = "\n45000 4 2 7 7 ";
    const auto at = text22.find(line);
    REQUIRE(at != std::string::npos);
    text22.insert(text22.find('\n', at + 1), " 1");
    const std::string one22 = error_of(text22, 1);
    CHECK(one22.find("element 45000: more nodes than its type 4 has") != std::string::npos);
    CHECK(error_of(text22, 2) == one22);
    CHECK(error_of(text22, 3) == one22);
}

TEST_CASE("parse_lines: the last record without a newline, and line numbers in the pieces", "[msh][threads]") {
    std::string text;
    for (int i = 0; i < 40'000; ++i) {
        if (i) text += '\n';
        text += std::to_string(i * 3);
    }
    io::Scanner sc("t.txt", text);
    std::vector<std::int64_t> v(40'000, -1);
    std::vector<std::uint64_t> first_line(2, 0);
    REQUIRE(io::parse_lines(sc, 40'000, 2, [&](unsigned, io::Scanner& piece, std::uint64_t first, std::uint64_t count) {
        first_line[first == 0 ? 0 : 1] = piece.line();
        for (std::uint64_t i = first; i < first + count; ++i) v[i] = piece.integer();
    }));
    CHECK(v[0] == 0);
    CHECK(v[39'999] == 3 * 39'999);
    CHECK(first_line[0] == 1);
    CHECK(first_line[1] == 20'001);
    CHECK(sc.at_end());
    CHECK(sc.line() == 40'000);
}
