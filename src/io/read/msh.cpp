// Gmsh MSH 2.2 and 4.1 reader, ASCII and binary (either endianness): nodes, cells and tagged
// surface elements, physical tags preferred over elementary ones, $PhysicalNames. O(file size).
#include <algorithm>
#include <array>
#include <bit>
#include <limits>
#include <cmath>
#include <cstring>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "io/cell_kinds.hpp"
#include "io/read/element_ids.hpp"
#include "io/read/parallel_lines.hpp"
#include "io/read/readers.hpp"
#include "io/read/scanner.hpp"

namespace meshbrep::io {

namespace {

// Gmsh element type numbers (corner nodes always come first in Gmsh's node order).
ElementKind msh_kind(std::int64_t type) {
    switch (type) {
        case 1: return skipped_kind(2, "line2");
        case 2: return facet_kind(3, 3, "tri3");
        case 3: return facet_kind(4, 4, "quad4");
        case 4: return cell_kind(CellType::tet, 4, "tet4");
        case 5: return cell_kind(CellType::hex, 8, "hex8");
        case 6: return cell_kind(CellType::wedge, 6, "wedge6");
        case 7: return cell_kind(CellType::pyramid, 5, "pyramid5");
        case 8: return skipped_kind(3, "line3");
        case 9: return facet_kind(3, 6, "tri6");
        case 10: return facet_kind(4, 9, "quad9");
        case 11: return cell_kind(CellType::tet, 10, "tet10");
        case 12: return cell_kind(CellType::hex, 27, "hex27");
        case 13: return cell_kind(CellType::wedge, 18, "wedge18");
        case 14: return cell_kind(CellType::pyramid, 14, "pyramid14");
        case 15: return skipped_kind(1, "point");
        case 16: return facet_kind(4, 8, "quad8");
        case 17: return cell_kind(CellType::hex, 20, "hex20");
        case 18: return cell_kind(CellType::wedge, 15, "wedge15");
        case 19: return cell_kind(CellType::pyramid, 13, "pyramid13");
        case 20: return facet_kind(3, 9, "tri9");
        case 21: return facet_kind(3, 10, "tri10");
        case 22: return facet_kind(3, 12, "tri12");
        case 23: return facet_kind(3, 15, "tri15");
        case 25: return facet_kind(3, 21, "tri21");
        case 26: return skipped_kind(4, "line4");
        case 27: return skipped_kind(5, "line5");
        case 28: return skipped_kind(6, "line6");
        case 29: return cell_kind(CellType::tet, 20, "tet20");
        case 30: return cell_kind(CellType::tet, 35, "tet35");
        case 31: return cell_kind(CellType::tet, 56, "tet56");
        case 92: return cell_kind(CellType::hex, 64, "hex64");
        case 93: return cell_kind(CellType::hex, 125, "hex125");
        default: return {};
    }
}

std::string type_name(std::int64_t type) { return "gmsh-type-" + std::to_string(type); }

class MshReader {
public:
    MshReader(const std::string& file, std::string_view data, unsigned threads)
        : file_(file), data_(data), sc_(file, data), threads_(threads) {}

    MeshInput read() {
        auto first = sc_.token();
        if (first.empty()) sc_.fail("empty file (expected $MeshFormat)");
        if (first == "$NOD" || first == "$NOE") sc_.fail("MSH 1.0 is not supported (save as MSH 2.2 or 4.1)");
        if (first != "$MeshFormat") sc_.fail("not a Gmsh MSH file (expected $MeshFormat, found '" + Scanner::clip(first) + "')");
        read_format();
        while (true) {
            auto tok = sc_.token();
            if (tok.empty()) break;
            if (tok.size() < 2 || tok[0] != '$') sc_.fail("expected a section name ($Name), found '" + Scanner::clip(tok) + "'");
            std::string name(tok.substr(1));
            section_line_ = sc_.line();
            if (name == "PhysicalNames") read_physical_names();
            else if (name == "Entities" && v4_) read_entities();
            else if (name == "Nodes") read_nodes();
            else if (name == "Elements") read_elements();
            else if (name == "NodeData") read_data(false);
            else if (name == "ElementData") read_data(true);
            else if (name.starts_with("End")) sc_.fail("unexpected '" + Scanner::clip(tok) + "' without its section");
            else skip_section(name);
        }
        if (!have_nodes_) sc_.fail("no $Nodes section");
        if (!have_elements_) sc_.fail("no $Elements section");
        std::string format = std::string("msh-") + (v4_ ? "4.1" : version_text_) + (binary_ ? "-binary" : "-ascii");
        if (!curve_nodes_.empty())
            notes_.push_back(std::to_string(curve_nodes_.size()) + " line elements on curve entities, read as feature curves");
        if (!point_nodes_.empty())
            notes_.push_back(std::to_string(point_nodes_.size()) + " point elements on point entities, read as feature vertices");
        field_notes();
        NodeFeatures features = entity_features();
        MeshInput in = b_.finish(format, std::move(notes_));
        if (auto* vm = std::get_if<VolumeMesh>(&in.mesh)) vm->features = std::move(features);
        return in;
    }

private:
    // ---- header -------------------------------------------------------------------------------
    void read_format() {
        auto v = sc_.require_token("the MSH version");
        if (v == "2.2" || v == "2" || v == "2.0" || v == "2.1") { v4_ = false; version_text_ = v == "2" ? "2.0" : std::string(v); }
        else if (v == "4.1") v4_ = true;
        else if (v == "4" || v == "4.0") sc_.fail("MSH 4.0 is not supported (save as MSH 4.1 or 2.2)");
        else sc_.fail("unsupported MSH version '" + Scanner::clip(v) + "' (supported: 2.2, 4.1)");
        auto ft = sc_.integer_in(0, 1, "MSH file type (0 ascii, 1 binary)");
        binary_ = ft == 1;
        auto ds = sc_.integer("MSH data size");
        if (ds != 8) sc_.fail("unsupported MSH data size " + std::to_string(ds) + " (expected 8)");
        if (!sc_.at_line_end()) sc_.fail("unexpected text after the MSH version line");
        sc_.skip_line();
        if (binary_) {
            std::size_t p = sc_.pos();
            if (data_.size() - p < 4) sc_.fail("truncated binary MSH header (missing the endianness int 1)");
            std::uint32_t one;
            std::memcpy(&one, data_.data() + p, 4);
            if (one == 1) swap_ = false;
            else if (one == 0x01000000u) swap_ = true;
            else sc_.fail("binary MSH header: expected the int 1 for the endianness check");
            sc_.seek(p + 4, sc_.line());
        }
        expect_end("MeshFormat");
    }

    void expect_end(std::string_view name) {
        auto t = sc_.token();
        if (t.size() != name.size() + 4 || t.substr(0, 4) != "$End" || t.substr(4) != name)
            sc_.fail("expected $End" + std::string(name) + ", found '" + (t.empty() ? std::string("end of file") : Scanner::clip(t)) + "'");
    }

    void skip_section(const std::string& name) {
        std::string end = "$End" + name;
        std::size_t p = sc_.pos();
        std::size_t q = data_.find(end, p);
        if (q == std::string_view::npos) sc_.fail("section $" + name + " has no " + end);
        std::uint64_t lines = static_cast<std::uint64_t>(std::count(data_.begin() + p, data_.begin() + q, '\n'));
        sc_.seek(q + end.size(), sc_.line() + lines);
        notes_.push_back("skipped section $" + name);
    }

    // ---- binary helpers -----------------------------------------------------------------------
    // Start of binary data: the byte after the current line's newline.
    void begin_binary() {
        if (!sc_.at_line_end()) sc_.fail("unexpected text before binary data");
        sc_.skip_line();
        bp_ = sc_.pos();
    }
    void end_binary() { sc_.seek(bp_, sc_.line()); }
    [[noreturn]] void bin_fail(const std::string& what) const { throw IoError(file_, section_line_, what); }
    void need(std::uint64_t n, const char* what) const {
        if (n > data_.size() - bp_)
            bin_fail(std::string("truncated binary data in ") + what + " at byte " + std::to_string(bp_) + " (need " +
                     std::to_string(n) + " bytes, " + std::to_string(data_.size() - bp_) + " left)");
    }
    std::int32_t i32() {
        std::uint32_t v;
        std::memcpy(&v, data_.data() + bp_, 4);
        bp_ += 4;
        if (swap_) v = __builtin_bswap32(v);
        return static_cast<std::int32_t>(v);
    }
    std::uint64_t u64() {
        std::uint64_t v;
        std::memcpy(&v, data_.data() + bp_, 8);
        bp_ += 8;
        if (swap_) v = __builtin_bswap64(v);
        return v;
    }
    double f64() { return std::bit_cast<double>(u64()); }
    std::int32_t ri32(const char* what) { need(4, what); return i32(); }
    std::uint64_t ru64(const char* what) { need(8, what); return u64(); }
    double coord(double v) const {
        if (!std::isfinite(v)) bin_fail("non-finite node coordinate in binary $Nodes");
        return v;
    }

    // A count that must fit the remaining bytes at min_bytes each.
    std::uint64_t checked_count(std::uint64_t n, std::uint64_t min_bytes, const char* what, bool binary) const {
        std::uint64_t left = binary ? data_.size() - bp_ : sc_.remaining();
        if (n > kMaxTableSize || (min_bytes && n > left / min_bytes + (binary ? 0 : 1)))
            throw IoError(file_, binary ? section_line_ : sc_.line(),
                          std::string(what) + " " + std::to_string(n) + " is more than the remaining " +
                              std::to_string(left) + " bytes can hold");
        return n;
    }

    // ---- $PhysicalNames (always ASCII) ---------------------------------------------------------
    void read_physical_names() {
        auto n = sc_.integer_in(0, kMaxTableSize, "number of physical names");
        checked_count(static_cast<std::uint64_t>(n), 6, "number of physical names", false);
        for (std::int64_t i = 0; i < n; ++i) {
            auto dim = sc_.integer_in(0, 3, "physical name dimension");
            auto tag = sc_.integer_in(std::numeric_limits<Tag>::min() + 1, std::numeric_limits<Tag>::max(), "physical tag");
            sc_.skip_blanks();
            auto rest = sc_.rest_of_line();
            std::string name(rest);
            while (!name.empty() && (name.back() == ' ' || name.back() == '\t')) name.pop_back();
            if (name.size() >= 2 && name.front() == '"' && name.back() == '"') name = name.substr(1, name.size() - 2);
            if (dim == 3) b_.mesh.region_names[static_cast<Tag>(tag)] = name;
            else if (dim == 2) b_.mesh.surface_names[static_cast<Tag>(tag)] = name;
        }
        expect_end("PhysicalNames");
    }

    // ---- $Entities (4.1) -----------------------------------------------------------------------
    void read_entities() {
        have_entities_ = true;
        std::uint64_t counts[4];
        if (binary_) {
            begin_binary();
            for (auto& c : counts) c = ru64("$Entities");
        } else {
            for (auto& c : counts) c = static_cast<std::uint64_t>(sc_.integer_in(0, kMaxTableSize, "number of entities"));
        }
        for (int dim = 0; dim < 4; ++dim) {
            checked_count(counts[dim], binary_ ? 20 : 8, "number of entities", binary_);
            for (std::uint64_t i = 0; i < counts[dim]; ++i) {
                std::int64_t tag;
                std::uint64_t nphys;
                std::vector<Tag> phys;
                if (binary_) {
                    tag = ri32("$Entities");
                    need(dim == 0 ? 24 : 48, "$Entities");
                    bp_ += dim == 0 ? 24 : 48;
                    nphys = checked_count(ru64("$Entities"), 4, "number of physical tags", true);
                    need(nphys * 4, "$Entities");
                    for (std::uint64_t k = 0; k < nphys; ++k) phys.push_back(i32());
                    if (dim > 0) {
                        auto nb = checked_count(ru64("$Entities"), 4, "number of bounding entities", true);
                        need(nb * 4, "$Entities");
                        bp_ += nb * 4;
                    }
                } else {
                    tag = sc_.integer_in(std::numeric_limits<Tag>::min() + 1, std::numeric_limits<Tag>::max(), "entity tag");
                    for (int k = 0; k < (dim == 0 ? 3 : 6); ++k) sc_.real("an entity bounding-box coordinate");
                    nphys = checked_count(static_cast<std::uint64_t>(sc_.integer_in(0, kMaxTableSize, "number of physical tags")), 2,
                                          "number of physical tags", false);
                    for (std::uint64_t k = 0; k < nphys; ++k)
                        phys.push_back(static_cast<Tag>(sc_.integer_in(std::numeric_limits<Tag>::min() + 1,
                                                                       std::numeric_limits<Tag>::max(), "physical tag")));
                    if (dim > 0) {
                        auto nb = checked_count(static_cast<std::uint64_t>(sc_.integer_in(0, kMaxTableSize, "number of bounding entities")),
                                                2, "number of bounding entities", false);
                        for (std::uint64_t k = 0; k < nb; ++k) sc_.integer("a bounding entity tag");
                    }
                }
                if (!phys.empty()) {
                    entity_phys_[{dim, static_cast<int>(tag)}] = phys[0];
                    if (phys.size() > 1) multi_phys_ = true;
                }
            }
        }
        if (binary_) end_binary();
        if (multi_phys_) notes_.push_back("some entities belong to several physical groups; the first group's tag is used");
        expect_end("Entities");
    }

    // ---- $Nodes --------------------------------------------------------------------------------
    void read_nodes() {
        if (have_nodes_) sc_.fail("second $Nodes section");
        have_nodes_ = true;
        if (v4_) read_nodes4(); else read_nodes2();
        std::int64_t dup = 0;
        if (!nodes_.finalize(dup)) throw IoError(file_, section_line_, "node " + std::to_string(dup) + " defined twice in $Nodes");
        expect_end("Nodes");
    }

    void read_nodes2() {
        auto n = static_cast<std::uint64_t>(sc_.integer_in(0, kMaxTableSize, "number of nodes"));
        if (binary_) {
            begin_binary();
            checked_count(n, 28, "number of nodes", true);
            need(n * 28, "$Nodes");
            b_.reserve_points(n);
            nodes_.reserve(n);
            for (std::uint64_t i = 0; i < n; ++i) {
                std::int32_t id = i32();
                double x = coord(f64()), y = coord(f64()), z = coord(f64());
                nodes_.add(id, static_cast<std::uint32_t>(i));
                b_.add_point(x, y, z);
            }
            end_binary();
        } else {
            checked_count(n, 8, "number of nodes", false);
            b_.reserve_points(n);
            nodes_.reserve(n);
            if (nodes2_in_parallel(n)) return;
            for (std::uint64_t i = 0; i < n; ++i) {
                Point x;
                nodes_.add(node2(sc_, x), static_cast<std::uint32_t>(i));
                b_.add_point(x[0], x[1], x[2]);
            }
        }
    }

    void read_nodes4() {
        std::uint64_t nblocks, nnodes;
        if (binary_) {
            begin_binary();
            nblocks = ru64("$Nodes");
            nnodes = ru64("$Nodes");
            ru64("$Nodes");
            ru64("$Nodes");
            checked_count(nblocks, 20, "number of node blocks", true);
            checked_count(nnodes, 32, "number of nodes", true);
        } else {
            nblocks = static_cast<std::uint64_t>(sc_.integer_in(0, kMaxTableSize, "number of node blocks"));
            nnodes = static_cast<std::uint64_t>(sc_.integer_in(0, kMaxTableSize, "number of nodes"));
            sc_.integer("minimum node tag");
            sc_.integer("maximum node tag");
            checked_count(nblocks, 8, "number of node blocks", false);
            checked_count(nnodes, 8, "number of nodes", false);
        }
        b_.reserve_points(nnodes);
        nodes_.reserve(nnodes);
        std::uint64_t total = 0;
        std::vector<std::int64_t> tags;
        for (std::uint64_t blk = 0; blk < nblocks; ++blk) {
            std::int64_t dim, parametric;
            std::uint64_t n;
            if (binary_) {
                dim = ri32("$Nodes");
                ri32("$Nodes");
                parametric = ri32("$Nodes");
                n = ru64("$Nodes");
                if (dim < 0 || dim > 3) bin_fail("node block entity dimension " + std::to_string(dim) + " out of range [0, 3]");
                if (parametric != 0 && parametric != 1) bin_fail("node block parametric flag must be 0 or 1");
            } else {
                dim = sc_.integer_in(0, 3, "node block entity dimension");
                sc_.integer("node block entity tag");
                parametric = sc_.integer_in(0, 1, "node block parametric flag");
                n = static_cast<std::uint64_t>(sc_.integer_in(0, kMaxTableSize, "number of nodes in block"));
            }
            std::uint64_t ncoord = 3 + (parametric ? static_cast<std::uint64_t>(dim) : 0);
            if (n > nnodes - total) throw IoError(file_, binary_ ? section_line_ : sc_.line(), "node blocks hold more nodes than the $Nodes header says");
            if (binary_) {
                checked_count(n, 8 + 8 * ncoord, "number of nodes in block", true);
                need(n * (8 + 8 * ncoord), "$Nodes");
                tags.resize(static_cast<std::size_t>(n));
                for (auto& t : tags) {
                    std::uint64_t v = u64();
                    if (v > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) bin_fail("node tag out of range");
                    t = static_cast<std::int64_t>(v);
                }
                for (std::uint64_t i = 0; i < n; ++i) {
                    double x = coord(f64()), y = coord(f64()), z = coord(f64());
                    bp_ += 8 * (ncoord - 3);
                    nodes_.add(tags[i], static_cast<std::uint32_t>(total + i));
                    b_.add_point(x, y, z);
                }
            } else {
                checked_count(n, 2 + 2 * ncoord, "number of nodes in block", false);
                if (nodes4_in_parallel(n, ncoord, total)) {
                    total += n;
                    continue;
                }
                tags.resize(static_cast<std::size_t>(n));
                for (auto& t : tags) t = sc_.integer("a node tag");
                for (std::uint64_t i = 0; i < n; ++i) {
                    const Point x = coordinates(sc_, ncoord);
                    nodes_.add(tags[i], static_cast<std::uint32_t>(total + i));
                    b_.add_point(x[0], x[1], x[2]);
                }
            }
            total += n;
        }
        if (binary_) end_binary();
        if (total != nnodes)
            throw IoError(file_, sc_.line(), "$Nodes header says " + std::to_string(nnodes) + " nodes, blocks hold " + std::to_string(total));
    }

    // ---- ASCII records, one parser each for the sequential loops and the pieces on threads.

    // MSH 2.2 node "id x y z": the id, and X.
    static std::int64_t node2(Scanner& sc, Point& x) {
        const auto id = sc.integer("a node number");
        x = coordinates(sc, 3);
        return id;
    }
    // x y z and NCOORD - 3 parametric coordinates (ignored).
    static Point coordinates(Scanner& sc, std::uint64_t ncoord) {
        Point x;
        for (double& c : x) c = sc.real("a node coordinate");
        for (std::uint64_t k = 3; k < ncoord; ++k) sc.real("a parametric coordinate");
        return x;
    }
    // MSH 4.1 element "id node..." of kind K: its corners' points into NODES (every node must exist).
    // Returns the element's tag.
    std::int64_t element4(Scanner& sc, const ElementKind& k, std::uint32_t* nodes) const {
        const auto id = sc.integer("an element tag");
        for (int j = 0; j < k.nodes; ++j) {
            const auto ix = node_ascii(sc, sc.integer("a node tag"), id);
            if (j < k.corners) nodes[j] = ix;
        }
        return id;
    }

    // ---- ASCII tables on threads (io/parallel_lines.hpp): the same records and errors as the
    // sequential loops, which run instead whenever these return false.

    // MSH 2.2 nodes "id x y z".
    bool nodes2_in_parallel(std::uint64_t n) {
        auto& pts = b_.mesh.points.raw();
        const std::size_t p0 = pts.size();
        auto* pairs = nodes_.append(static_cast<std::size_t>(n));
        pts.resize(p0 + static_cast<std::size_t>(n));
        const bool done = parse_lines(sc_, n, threads_, [&](unsigned, Scanner& piece, std::uint64_t first, std::uint64_t count) {
            for (std::uint64_t i = first; i < first + count; ++i) pairs[i] = {node2(piece, pts[p0 + i]), static_cast<std::uint32_t>(i)};
        });
        if (!done) {
            nodes_.drop_last(static_cast<std::size_t>(n));
            pts.resize(p0);
        }
        return done;
    }

    // An MSH 4.1 node block: N tag lines, then N lines of NCOORD coordinates; nodes from TOTAL on.
    bool nodes4_in_parallel(std::uint64_t n, std::uint64_t ncoord, std::uint64_t total) {
        auto& pts = b_.mesh.points.raw();
        const std::size_t p0 = pts.size();
        const std::size_t s0 = sc_.pos();
        const std::uint64_t l0 = sc_.line();
        auto* pairs = nodes_.append(static_cast<std::size_t>(n));
        bool done = parse_lines(sc_, n, threads_, [&](unsigned, Scanner& piece, std::uint64_t first, std::uint64_t count) {
            for (std::uint64_t i = first; i < first + count; ++i)
                pairs[i] = {piece.integer("a node tag"), static_cast<std::uint32_t>(total + i)};
        });
        if (done) {
            pts.resize(p0 + static_cast<std::size_t>(n));
            done = parse_lines(sc_, n, threads_, [&](unsigned, Scanner& piece, std::uint64_t first, std::uint64_t count) {
                for (std::uint64_t i = first; i < first + count; ++i) pts[p0 + i] = coordinates(piece, ncoord);
            });
        }
        if (!done) {
            nodes_.drop_last(static_cast<std::size_t>(n));
            pts.resize(p0);
            sc_.seek(s0, l0);
        }
        return done;
    }

    // An MSH 4.1 block of N cells of kind K, all with TAG: lines "id node...".
    bool cells4_in_parallel(const ElementKind& k, std::uint64_t n, Tag tag) {
        auto& m = b_.mesh;
        auto& items = m.cell_nodes.items();
        const std::size_t i0 = items.size();
        const auto corners = static_cast<std::size_t>(k.corners);
        items.resize(i0 + static_cast<std::size_t>(n) * corners);
        const auto c0 = static_cast<std::uint32_t>(m.num_cells());
        std::vector<ElementIds> local_ids(line_pieces(n, threads_));
        const bool done = parse_lines(sc_, n, threads_, [&](unsigned k_piece, Scanner& piece, std::uint64_t first, std::uint64_t count) {
            MeshVertexId* out = items.data() + i0 + first * corners;
            std::uint32_t nodes[125];
            for (std::uint64_t e = 0; e < count; ++e, out += corners) {
                local_ids[k_piece].add(element4(piece, k, nodes), static_cast<std::uint32_t>(first + e));
                for (std::size_t j = 0; j < corners; ++j) out[j] = MeshVertexId(nodes[j]);
            }
        });
        if (!done) {
            items.resize(i0);
            return false;
        }
        for (const ElementIds& ids : local_ids) element_ids_.append(ids, c0);
        auto& offsets = m.cell_nodes.offsets();
        for (std::uint64_t e = 1; e <= n; ++e) offsets.push_back(static_cast<std::uint32_t>(i0 + e * corners));
        m.cell_type.raw().insert(m.cell_type.raw().end(), static_cast<std::size_t>(n), k.cell);
        m.cell_tag.raw().insert(m.cell_tag.raw().end(), static_cast<std::size_t>(n), tag);
        b_.count(k, n);
        return true;
    }

    // ---- $Elements -----------------------------------------------------------------------------
    void read_elements() {
        if (!have_nodes_) sc_.fail("$Elements before $Nodes");
        if (have_elements_) sc_.fail("second $Elements section");
        have_elements_ = true;
        if (v4_) read_elements4(); else read_elements2();
        expect_end("Elements");
    }

    std::uint32_t node_ascii(const Scanner& sc, std::int64_t id, std::int64_t element) const {
        auto ix = nodes_.find(id);
        if (ix == kNone)
            sc.fail("element " + std::to_string(element) + " references undefined node " + std::to_string(id));
        return ix;
    }
    std::uint32_t node_binary(std::int64_t id, std::int64_t element) {
        auto ix = nodes_.find(id);
        if (ix == kNone)
            bin_fail("element " + std::to_string(element) + " references undefined node " + std::to_string(id));
        return ix;
    }
    static Tag clamp_tag(std::int64_t t, bool& bad) {
        if (t <= std::numeric_limits<Tag>::min() || t > std::numeric_limits<Tag>::max()) { bad = true; return kNoTag; }
        return static_cast<Tag>(t);
    }

    // One ASCII MSH 2.2 element line "id type ntags tag... node..." from SC into B.
    void element2(Scanner& sc, VolumeBuilder& b, ElementIds& ids) const {
        std::uint32_t nodes[125];
        auto id = sc.integer("an element number");
        auto type = sc.integer("an element type");
        auto ntags = sc.integer_in(0, 1000, "number of element tags");
        std::int64_t tags[2] = {0, 0};
        for (std::int64_t k = 0; k < ntags; ++k) {
            auto t = sc.integer("an element tag");
            if (k < 2) tags[k] = t;
        }
        ElementKind k = msh_kind(type);
        ids.add(id, k.cls == ElementClass::cell ? static_cast<std::uint32_t>(b.mesh.num_cells()) : ElementIds::kNotCell);
        if (k.nodes == 0) {
            sc.rest_of_line();
            b.skipped[type_name(type)]++;
            b.counts[type_name(type)]++;
            return;
        }
        for (int j = 0; j < k.nodes; ++j) {
            auto ix = node_ascii(sc, sc.integer("a node number"), id);  // every node must exist
            if (j < k.corners) nodes[j] = ix;
        }
        if (!sc.at_line_end()) sc.fail("element " + std::to_string(id) + ": more nodes than its type " + std::to_string(type) + " has");
        bool bad = false;
        Tag tag = ntags == 0 ? kNoTag : tags[0] != 0 || ntags < 2 ? clamp_tag(tags[0], bad) : clamp_tag(tags[1], bad);
        if (bad) sc.fail("element " + std::to_string(id) + ": tag out of the 32-bit range");
        b.add(k, nodes, tag);
    }

    // MSH 2.2 elements on threads: each piece into a builder of its own, appended in order.
    bool elements2_in_parallel(std::uint64_t n) {
        const unsigned pieces = line_pieces(n, threads_);
        if (pieces < 2) return false;
        std::vector<VolumeBuilder> local(pieces);
        std::vector<ElementIds> local_ids(pieces);
        const bool done = parse_lines(sc_, n, threads_, [&](unsigned k, Scanner& piece, std::uint64_t, std::uint64_t count) {
            local[k].reserve_cells(count);
            for (std::uint64_t e = 0; e < count; ++e) element2(piece, local[k], local_ids[k]);
        });
        if (!done) return false;
        for (unsigned k = 0; k < pieces; ++k) {
            element_ids_.append(local_ids[k], static_cast<std::uint32_t>(b_.mesh.num_cells()));
            b_.append(std::move(local[k]));
        }
        return true;
    }

    void read_elements2() {
        auto n = static_cast<std::uint64_t>(sc_.integer_in(0, kMaxTableSize, "number of elements"));
        std::uint32_t nodes[125];
        if (!binary_) {
            checked_count(n, 8, "number of elements", false);
            if (elements2_in_parallel(n)) return;
            b_.reserve_cells(n);
            for (std::uint64_t i = 0; i < n; ++i) element2(sc_, b_, element_ids_);
            return;
        }
        begin_binary();
        checked_count(n, 16, "number of elements", true);
        b_.reserve_cells(n);  // bounded by the bytes left (16 per element at least)
        std::uint64_t done = 0;
        std::int32_t last_type = -1;
        ElementKind k;
        std::int32_t rec[1 + 1000 + 125];
        while (done < n) {
            need(12, "$Elements");
            std::int32_t type = i32(), count = i32(), ntags = i32();
            if (count <= 0 || static_cast<std::uint64_t>(count) > n - done)
                bin_fail("binary element block of " + std::to_string(count) + " elements does not fit the " + std::to_string(n) + " announced");
            if (ntags < 0 || ntags > 1000) bin_fail("binary element block: number of tags " + std::to_string(ntags) + " out of range");
            if (type != last_type) {
                k = msh_kind(type);
                if (k.nodes == 0) bin_fail("unsupported element type " + std::to_string(type) + " in binary $Elements (its node count is unknown)");
                last_type = type;
            }
            std::size_t per = 1 + static_cast<std::size_t>(ntags) + static_cast<std::size_t>(k.nodes);
            need(static_cast<std::uint64_t>(count) * per * 4, "$Elements");
            for (std::int32_t e = 0; e < count; ++e) {
                std::memcpy(rec, data_.data() + bp_, 4 * per);
                bp_ += 4 * per;
                if (swap_)
                    for (std::size_t j = 0; j < per; ++j) rec[j] = static_cast<std::int32_t>(__builtin_bswap32(static_cast<std::uint32_t>(rec[j])));
                const std::int32_t* refs = rec + 1 + ntags;
                for (int j = 0; j < k.nodes; ++j) {
                    auto ix = nodes_.find(refs[j]);
                    if (ix == kNone) bin_fail("element " + std::to_string(rec[0]) + " references undefined node " + std::to_string(refs[j]));
                    if (j < k.corners) nodes[j] = ix;
                }
                Tag tag = ntags == 0 ? kNoTag : (rec[1] != 0 || ntags < 2) ? rec[1] : rec[2];
                element_ids_.add(rec[0], k.cls == ElementClass::cell ? static_cast<std::uint32_t>(b_.mesh.num_cells()) : ElementIds::kNotCell);
                b_.add(k, nodes, tag);
            }
            done += static_cast<std::uint64_t>(count);
        }
        end_binary();
    }

    void feature_element(int dim, std::int64_t, const std::uint32_t* nodes) {
        if (dim == 0) point_nodes_.push_back(MeshVertexId(nodes[0]));
        else curve_nodes_.push_back({MeshVertexId(std::min(nodes[0], nodes[1])), MeshVertexId(std::max(nodes[0], nodes[1]))});
    }

    // The features the $Entities give (empty without them, or when no facet is on a surface
    // entity): each facet's triangles (a quad split along the diagonal from its smallest node, as
    // the boundary extraction splits it) on the dense index of its surface entity.
    NodeFeatures entity_features() {
        NodeFeatures f;
        if (!have_entities_ || facet_entity_.empty()) return f;
        std::vector<int> entities;
        for (int e : facet_entity_)
            if (e != kNoEntity) entities.push_back(e);
        if (entities.empty()) return f;
        std::sort(entities.begin(), entities.end());
        entities.erase(std::unique(entities.begin(), entities.end()), entities.end());
        const auto& rows = b_.mesh.facet_nodes;
        auto push = [&](MeshVertexId a, MeshVertexId b, MeshVertexId c, std::uint32_t face) {
            std::array<MeshVertexId, 3> t{a, b, c};
            std::sort(t.begin(), t.end());
            f.triangles.push_back(t);
            f.triangle_face.push_back(face);
        };
        for (FacetId i : rows.ids()) {
            const int e = facet_entity_[i.value];
            if (e == kNoEntity) continue;
            const auto face = static_cast<std::uint32_t>(std::lower_bound(entities.begin(), entities.end(), e) - entities.begin());
            const auto v = rows[i];
            if (v.size() == 3) {
                push(v[0], v[1], v[2], face);
            } else {
                const int s = int(std::min_element(v.begin(), v.end()) - v.begin());
                push(v[s], v[(s + 1) % 4], v[(s + 2) % 4], face);
                push(v[s], v[(s + 2) % 4], v[(s + 3) % 4], face);
            }
        }
        f.curve_edges = std::move(curve_nodes_);
        f.corners = std::move(point_nodes_);
        f.source = "the entities of " + file_;
        f.strict = false;
        return f;
    }

    Tag block_tag(int dim, std::int64_t entity) const {
        auto it = entity_phys_.find({dim, static_cast<int>(entity)});
        if (it != entity_phys_.end()) return it->second;
        return static_cast<Tag>(entity);
    }

    void read_elements4() {
        std::uint64_t nblocks, nelem;
        if (binary_) {
            begin_binary();
            nblocks = ru64("$Elements");
            nelem = ru64("$Elements");
            ru64("$Elements");
            ru64("$Elements");
            checked_count(nblocks, 20, "number of element blocks", true);
            checked_count(nelem, 16, "number of elements", true);
        } else {
            nblocks = static_cast<std::uint64_t>(sc_.integer_in(0, kMaxTableSize, "number of element blocks"));
            nelem = static_cast<std::uint64_t>(sc_.integer_in(0, kMaxTableSize, "number of elements"));
            sc_.integer("minimum element tag");
            sc_.integer("maximum element tag");
            checked_count(nblocks, 8, "number of element blocks", false);
            checked_count(nelem, 4, "number of elements", false);
        }
        std::uint64_t total = 0;
        std::uint32_t nodes[125];
        for (std::uint64_t blk = 0; blk < nblocks; ++blk) {
            std::int64_t dim, entity, type;
            std::uint64_t n;
            if (binary_) {
                dim = ri32("$Elements");
                entity = ri32("$Elements");
                type = ri32("$Elements");
                n = ru64("$Elements");
                if (dim < 0 || dim > 3) bin_fail("element block entity dimension " + std::to_string(dim) + " out of range [0, 3]");
            } else {
                dim = sc_.integer_in(0, 3, "element block entity dimension");
                entity = sc_.integer_in(std::numeric_limits<Tag>::min() + 1, std::numeric_limits<Tag>::max(), "element block entity tag");
                type = sc_.integer("an element type");
                n = static_cast<std::uint64_t>(sc_.integer_in(0, kMaxTableSize, "number of elements in block"));
            }
            if (n > nelem - total)
                throw IoError(file_, binary_ ? section_line_ : sc_.line(), "element blocks hold more elements than the $Elements header says");
            ElementKind k = msh_kind(type);
            Tag tag = block_tag(static_cast<int>(dim), entity);
            // With $Entities, line elements on curves and point elements on points are the BRep's
            // TEs and TVs (features.hpp): their corner nodes are kept, and they count as read.
            const bool feature_elements = have_entities_ && k.cls == ElementClass::skipped && k.nodes > 0 &&
                                          ((dim == 1 && k.nodes >= 2 && type != 15) || (dim == 0 && type == 15));
            if (feature_elements) k.corners = type == 15 ? 1 : 2;
            if (binary_) {
                if (k.nodes == 0) bin_fail("unsupported element type " + std::to_string(type) + " in binary $Elements (its node count is unknown)");
                std::uint64_t per = 1 + static_cast<std::uint64_t>(k.nodes);
                checked_count(n, per * 8, "number of elements in block", true);
                if (k.cls == ElementClass::cell) b_.reserve_cells(n, k.corners);
                for (std::uint64_t e = 0; e < n; ++e) {
                    auto id = static_cast<std::int64_t>(u64());
                    for (int j = 0; j < k.nodes; ++j) {
                        auto ref = u64();
                        auto ix = ref > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())
                                      ? kNone
                                      : nodes_.find(static_cast<std::int64_t>(ref));
                        if (ix == kNone)
                            bin_fail("element " + std::to_string(id) + " references undefined node " + std::to_string(ref));
                        if (j < k.corners) nodes[j] = ix;
                    }
                    element_ids_.add(id, k.cls == ElementClass::cell && !feature_elements
                                             ? static_cast<std::uint32_t>(b_.mesh.num_cells()) : ElementIds::kNotCell);
                    if (feature_elements) feature_element(static_cast<int>(dim), entity, nodes);
                    else b_.add(k, nodes, tag);
                }
            } else if (k.nodes == 0) {
                sc_.rest_of_line();
                checked_count(n, 2, "number of elements in block", false);
                for (std::uint64_t e = 0; e < n; ++e) {
                    if (sc_.at_end()) sc_.fail("unexpected end of file in an element block");
                    element_ids_.add(sc_.integer("an element tag"), ElementIds::kNotCell);
                    sc_.rest_of_line();
                }
                b_.skipped[type_name(type)] += n;
                b_.counts[type_name(type)] += n;
            } else {
                checked_count(n, 2 * (1 + static_cast<std::uint64_t>(k.nodes)), "number of elements in block", false);
                if (k.cls == ElementClass::cell) b_.reserve_cells(n, k.corners);
                if (k.cls == ElementClass::cell && cells4_in_parallel(k, n, tag)) {
                    total += n;
                    continue;
                }
                for (std::uint64_t e = 0; e < n; ++e) {
                    const auto id = element4(sc_, k, nodes);
                    element_ids_.add(id, k.cls == ElementClass::cell && !feature_elements
                                             ? static_cast<std::uint32_t>(b_.mesh.num_cells()) : ElementIds::kNotCell);
                    if (feature_elements) feature_element(static_cast<int>(dim), entity, nodes);
                    else b_.add(k, nodes, tag);
                }
            }
            if (feature_elements) b_.count(ElementKind{ElementClass::facet, CellType::tet, k.corners, k.nodes, k.name}, n);
            if (have_entities_ && dim == 2)
                facet_entity_.resize(b_.mesh.facet_tag.size(), static_cast<int>(entity));
            else
                facet_entity_.resize(b_.mesh.facet_tag.size(), kNoEntity);
            total += n;
        }
        if (binary_) end_binary();
        if (total != nelem)
            throw IoError(file_, sc_.line(), "$Elements header says " + std::to_string(nelem) + " elements, blocks hold " + std::to_string(total));
    }

    // ---- $NodeData, $ElementData ---------------------------------------------------------------
    // String tags (the first is the name), real tags (the first is the time), integer tags (time
    // step, components, entries, [partition]), then per entry a node or element tag and its
    // components (binary: an int and doubles). Of several sections of one name the one of the
    // latest time step is kept (the later on a tie); values go to the cell of each element, and
    // those on elements that are not volume cells are dropped (counted for a note).
    void read_data(bool on_elements) {
        const std::string section = on_elements ? "ElementData" : "NodeData";
        if (!have_nodes_) sc_.fail("$" + section + " before $Nodes");
        if (on_elements && !have_elements_) sc_.fail("$ElementData before $Elements");
        if (on_elements && !element_ids_.finalized()) element_ids_.finalize();
        auto nstrings = sc_.integer_in(0, 1000, "number of string tags");
        std::string name;
        for (std::int64_t i = 0; i < nstrings; ++i) {
            sc_.skip_space();
            if (sc_.at_end()) sc_.fail("unexpected end of file in the string tags of $" + section);
            std::string s(sc_.rest_of_line());
            while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.pop_back();
            if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = s.substr(1, s.size() - 2);
            if (i == 0) name = std::move(s);
        }
        if (nstrings == 0 || name.empty()) sc_.fail("$" + section + " without a name (its first string tag)");
        auto nreals = sc_.integer_in(0, 1000, "number of real tags");
        for (std::int64_t i = 0; i < nreals; ++i) sc_.real("a real tag");
        auto nints = sc_.integer_in(3, 1000, "number of integer tags");
        const auto step = sc_.integer("the time step");
        const auto components = static_cast<int>(sc_.integer_in(1, 9, "number of components"));
        const auto entries = static_cast<std::uint64_t>(sc_.integer_in(0, kMaxTableSize, "number of entries"));
        for (std::int64_t i = 3; i < nints; ++i) sc_.integer("an integer tag");
        const std::uint64_t line = sc_.line();
        auto fail = [&](const std::string& what) -> void {
            throw IoError(file_, binary_ ? section_line_ : sc_.line(), "$" + section + " '" + Scanner::clip(name) + "': " + what);
        };

        FieldSections& seen = field_sections_[on_elements][name];
        if (seen.sections && seen.components != components)
            throw IoError(file_, line, "$" + section + " '" + Scanner::clip(name) + "': " + std::to_string(components) +
                                           " components, an earlier section of this name has " + std::to_string(seen.components));
        const bool keep = seen.sections == 0 || step >= seen.step;
        ++seen.sections;
        seen.components = components;
        std::uint64_t not_cells = 0;
        MeshField* field = nullptr;
        if (keep) {
            seen.step = step;
            auto& fields = on_elements ? b_.mesh.cell_fields : b_.mesh.node_fields;
            field = &fields[name];
            field->components = components;
            const std::size_t targets = on_elements ? b_.mesh.num_cells() : b_.mesh.points.size();
            field->values.assign(targets * static_cast<std::size_t>(components), std::numeric_limits<double>::quiet_NaN());
        }
        // The slot of the entry of file tag TAG: a value index, kNotCell (dropped) or a failure.
        auto slot = [&](std::int64_t tag) -> std::uint32_t {
            const std::uint32_t ix = on_elements ? element_ids_.find(tag) : nodes_.find(tag);
            if (ix == kNone) fail((on_elements ? "element " : "node ") + std::to_string(tag) + " is not in $" +
                                  (on_elements ? "Elements" : "Nodes"));
            if (ix == ElementIds::kNotCell) ++not_cells;
            return ix;
        };
        auto store = [&](std::uint32_t ix, int c, double v) {
            if (std::isinf(v)) fail("infinite value");  // NaN: no value there, as the mesh holds it
            if (field && ix != ElementIds::kNotCell) field->values[static_cast<std::size_t>(ix) * components + c] = v;
        };
        const auto per = static_cast<std::uint64_t>(components);
        if (binary_) {
            begin_binary();
            checked_count(entries, 4 + 8 * per, "number of entries", true);
            need(entries * (4 + 8 * per), section.c_str());
            for (std::uint64_t e = 0; e < entries; ++e) {
                const std::uint32_t ix = slot(i32());
                for (int c = 0; c < components; ++c) store(ix, c, f64());
            }
            end_binary();
        } else {
            checked_count(entries, 2 * (1 + per), "number of entries", false);
            for (std::uint64_t e = 0; e < entries; ++e) {
                const std::uint32_t ix = slot(sc_.integer(on_elements ? "an element tag" : "a node tag"));
                for (int c = 0; c < components; ++c) store(ix, c, field_value());
            }
        }
        if (keep) seen.not_cells = not_cells;
        expect_end(section);
    }

    // A value of an ASCII $NodeData / $ElementData entry: a number, or nan (as meshbrep and
    // printf write a missing component).
    double field_value() {
        const std::string_view t = sc_.peek_token();
        if (t.size() <= 4 && (t.ends_with("nan") || t.ends_with("NaN") || t.ends_with("NAN")) &&
            (t.size() == 3 || t[0] == '-' || t[0] == '+')) {
            sc_.token();
            return std::numeric_limits<double>::quiet_NaN();
        }
        return sc_.real("a value");
    }

    // Notes on the fields: names with several sections, values on elements that are not cells.
    void field_notes() {
        for (int on_elements = 0; on_elements < 2; ++on_elements) {
            const char* section = on_elements ? "$ElementData" : "$NodeData";
            for (const auto& [name, seen] : field_sections_[on_elements]) {
                if (seen.sections > 1)
                    notes_.push_back(std::string(section) + " '" + name + "': " + std::to_string(seen.sections) +
                                     " sections, the one of the last time step (" + std::to_string(seen.step) + ") kept");
                if (seen.not_cells)
                    notes_.push_back(std::string(section) + " '" + name + "': " + std::to_string(seen.not_cells) +
                                     " values on elements that are not volume cells dropped");
            }
        }
    }

    std::string file_;
    std::string_view data_;
    Scanner sc_;
    unsigned threads_ = 1;  // for the ASCII tables (parse_lines)
    bool v4_ = false, binary_ = false, swap_ = false;
    bool have_nodes_ = false, have_elements_ = false, have_entities_ = false, multi_phys_ = false;
    std::string version_text_ = "2.2";
    std::size_t bp_ = 0;              // binary read position
    std::uint64_t section_line_ = 0;  // line of the current section's header (binary errors)
    std::map<std::pair<int, int>, Tag> entity_phys_;
    // The classification by $Entities: the surface entity of each facet (kNoEntity: not on a
    // surface entity), the corner nodes of the line elements and the point elements.
    static constexpr int kNoEntity = std::numeric_limits<int>::min();
    std::vector<int> facet_entity_;
    std::vector<std::array<MeshVertexId, 2>> curve_nodes_;
    std::vector<MeshVertexId> point_nodes_;
    NodeMap nodes_;
    ElementIds element_ids_;  // element tag -> cell, for $ElementData
    // Per $NodeData (0) / $ElementData (1) name: the sections read, the kept one's time step and
    // components, the values dropped on elements that are not cells.
    struct FieldSections {
        std::uint64_t sections = 0;
        std::int64_t step = 0;  // of the section kept
        int components = 0;
        std::uint64_t not_cells = 0;
    };
    std::map<std::string, FieldSections> field_sections_[2];
    VolumeBuilder b_;
    std::vector<std::string> notes_;
};

}  // namespace

MeshInput read_msh(const std::string& file, std::string_view data, const ReadOptions& options) {
    return MshReader(file, data, detail::thread_count(options.threads)).read();
}

}  // namespace meshbrep::io
