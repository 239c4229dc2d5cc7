// Abaqus .inp reader: *NODE, *ELEMENT (C3D4/5/6/8/10/15/20 and suffixed variants; S3/S4-like
// facets), *ELSET (lists, set names, GENERATE), *INCLUDE (read in place, relative to the file that
// names it); element sets become region tags. O(total size of the files).
#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <deque>
#include <filesystem>
#include <type_traits>
#include <map>
#include <string>
#include <vector>

#include "io/cell_kinds.hpp"
#include "io/read/file_bytes.hpp"
#include "io/read/readers.hpp"
#include "io/read/scanner.hpp"

namespace meshbrep::io {

namespace {

std::string upper(std::string_view s) {
    std::string out(s);
    for (auto& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return out;
}
std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
    return s;
}
// Comma-separated fields of a data line (empty fields dropped; trailing comma -> continued).
void split(std::string_view line, std::vector<std::string_view>& out, bool& continued) {
    out.clear();
    line = trim(line);
    continued = !line.empty() && line.back() == ',';
    std::size_t p = 0;
    while (p <= line.size()) {
        std::size_t q = line.find(',', p);
        if (q == std::string_view::npos) q = line.size();
        auto f = trim(line.substr(p, q - p));
        if (!f.empty()) out.push_back(f);
        p = q + 1;
    }
}

// Abaqus element type -> kind. Suffix letters (R, H, M, I, T, P, ...) do not change the nodes.
ElementKind abaqus_kind(const std::string& type) {
    auto digits_after = [&](std::string_view prefix) -> int {
        if (!std::string_view(type).starts_with(prefix)) return -1;
        std::size_t p = prefix.size();
        int n = 0, nd = 0;
        while (p < type.size() && std::isdigit(static_cast<unsigned char>(type[p])) && nd < 4) n = n * 10 + (type[p++] - '0'), ++nd;
        if (nd == 0) return -1;
        while (p < type.size() && std::isalpha(static_cast<unsigned char>(type[p]))) ++p;
        return p == type.size() ? n : -1;
    };
    int n = digits_after("C3D");
    if (n < 0) n = digits_after("DC3D");
    switch (n) {
        case 4: return cell_kind(CellType::tet, 4, "tet4");
        case 5: return cell_kind(CellType::pyramid, 5, "pyramid5");
        case 6: return cell_kind(CellType::wedge, 6, "wedge6");
        case 8: return cell_kind(CellType::hex, 8, "hex8");
        case 10: return cell_kind(CellType::tet, 10, "tet10");
        case 13: return cell_kind(CellType::pyramid, 13, "pyramid13");
        case 15: return cell_kind(CellType::wedge, 15, "wedge15");
        case 20: return cell_kind(CellType::hex, 20, "hex20");
        case 27: return cell_kind(CellType::hex, 27, "hex27");
        default: break;
    }
    for (const char* p : {"S", "M3D", "R3D", "SFM3D", "STRI", "SC", "DS"}) {
        int m = digits_after(p);
        if (m == 3) return facet_kind(3, 3, "tri3");
        if (m == 4) return facet_kind(4, 4, "quad4");
        if (m == 6) return facet_kind(3, 6, "tri6");
        if (m == 8 && std::string_view(p) != "SC") return facet_kind(4, 8, "quad8");
        if (m == 9) return facet_kind(4, 9, "quad9");
    }
    return {};
}

// Lines of the data block that starts at `pos` (up to the next line starting with '*'): an upper
// bound on its records, so the tables are reserved once instead of regrown (a memory-speed pass).
std::size_t lines_in_block(std::string_view data, std::size_t pos) {
    std::size_t end = pos;
    while ((end = data.find('*', end)) != std::string_view::npos && end > 0 && data[end - 1] != '\n') ++end;  // '*' is rare
    if (end == std::string_view::npos) end = data.size();
    return static_cast<std::size_t>(std::count(data.begin() + static_cast<std::ptrdiff_t>(pos), data.begin() + static_cast<std::ptrdiff_t>(end), '\n')) + 1;
}

// Fast path of a data line "id, v1, v2, ...": the id and up to max_rest values of type T
// (spaces around the commas allowed); false for anything else (a continued line, an empty field,
// a '+' sign, a bad number, too many fields), which the generic path then reads or reports.
template <class T>
bool fast_fields(std::string_view l, std::int64_t& id, T* rest, int max_rest, int& n_rest) {
    const char* p = l.data();
    const char* e = p + l.size();
    auto blanks = [&] {
        while (p < e && (*p == ' ' || *p == '\t')) ++p;
    };
    auto number = [&](auto& v) {
        blanks();
        auto [q, ec] = std::from_chars(p, e, v);
        if (ec != std::errc() || q == p) return false;
        p = q;
        blanks();
        return true;
    };
    if (!number(id)) return false;
    n_rest = 0;
    while (p < e) {
        if (*p != ',' || n_rest == max_rest) return false;
        ++p;
        if (!number(rest[n_rest])) return false;
        if constexpr (std::is_floating_point_v<T>)
            if (!std::isfinite(rest[n_rest])) return false;
        ++n_rest;
    }
    return true;
}

struct ElsetDef {
    std::size_t set;  // set number (order of first appearance)
    std::vector<std::int64_t> ids;
    std::vector<std::size_t> subsets;
    std::vector<std::array<std::int64_t, 3>> ranges;  // GENERATE start, end, step
};

struct Elem {  // 16 bytes: a million-element file keeps its tables small
    std::int64_t id;
    std::int32_t elset;  // set of its *ELEMENT line, or -1
    std::uint32_t kind;  // index into kinds; its corners follow the previous element's in node_refs
};

// One .inp file being read. A pass over the lines (read_lines) fills the node, element and set
// tables; then the sets become region tags and the elements, their nodes resolved, go into the
// mesh (read).
struct AbaqusReader {
    AbaqusReader(const std::string& file, std::string_view text) : sc(file, text), data(text), files{file} {}

    Scanner sc;
    std::string_view data;
    // The file being read (index into files) and the files *INCLUDE brought in, kept in memory to
    // the end (the fields of a pending element point into them).
    std::vector<std::string> files;
    std::size_t file = 0;
    std::deque<FileBytes> included;
    static constexpr int kMaxIncludeDepth = 16;
    int include_depth = 0;
    VolumeBuilder b;
    std::vector<std::string> notes;
    NodeMap nodes;
    std::vector<std::int64_t> node_refs;  // file node numbers of kept elements, resolved at the end
    std::vector<std::uint64_t> elem_line;
    std::vector<std::uint32_t> elem_file;  // index into files, per element
    std::vector<Elem> elems;
    std::vector<ElementKind> kinds;  // one per *ELEMENT block
    std::vector<std::string> set_names;
    std::map<std::string, std::size_t> set_index;
    std::vector<ElsetDef> elsets;
    std::map<std::string, std::uint64_t> ignored;

    // The block being read, set by its keyword line, and the fields of the line being read.
    enum class Mode { none, node, element, elset, skip } mode = Mode::none;
    ElementKind kind;
    std::string type_name;
    std::int64_t cur_elset = -1;
    bool generate = false;
    std::vector<std::string_view> fields;
    bool continued = false;
    std::vector<std::string_view> pending;  // element fields across continuation lines
    std::uint64_t pending_line = 0;
    std::uint32_t npoints = 0;
    bool any_keyword = false;

    // The line pass, the checks that need the whole file, then the mesh.
    MeshInput read() {
        if (data.find_first_not_of(" \t\r\n") == std::string_view::npos) sc.fail("empty file (expected *NODE, *ELEMENT)");
        read_lines();
        if (!pending.empty()) sc.fail_at(pending_line, "element continues past the end of the file");
        if (!any_keyword) sc.fail("not an Abaqus input file (no *KEYWORD lines)");
        std::int64_t dup = 0;
        if (!nodes.finalize(dup)) sc.fail_at(0, "node " + std::to_string(dup) + " defined twice");
        const std::vector<std::int32_t> region = element_regions(element_positions());
        const std::vector<Tag> set_tag = tag_region_sets(region);
        reserve_cells();
        add_elements(region, set_tag);
        for (const auto& [kw, n] : ignored) notes.push_back("ignored *" + kw + " (" + std::to_string(n) + "x)");
        return b.finish("abaqus", std::move(notes));
    }

    // Number of a set (names are case-insensitive), new ones numbered in order of first appearance.
    std::size_t set_of(const std::string& name) {
        auto key = upper(name);
        auto it = set_index.find(key);
        if (it != set_index.end()) return it->second;
        set_index[key] = set_names.size();
        set_names.push_back(name);
        return set_names.size() - 1;
    }

    // Every line in turn: a keyword line starts a block, a data line is read by its block (the
    // plain node and element lines by a fast path, the others field by field).
    void read_lines() {
        std::uint64_t next_line = 1;
        while (sc.remaining() > 0) {
            sc.seek(sc.pos(), next_line);
            std::uint64_t line = next_line;
            std::string_view l = trim(sc.rest_of_line());
            next_line = sc.line();
            sc.seek(sc.pos(), line);  // numbers parsed below report this line
            if (l.empty() || l.starts_with("**")) continue;
            if (l[0] == '*') {
                keyword_line(l, line);
                continue;
            }
            if (!any_keyword) sc.fail_at(line, "not an Abaqus input file (data before the first *KEYWORD)");
            if (mode == Mode::node) {
                if (fast_node_line(l)) continue;
            } else if (mode == Mode::element && pending.empty() && kind.nodes != 0 && kind.nodes <= 27) {
                if (fast_element_line(l, line)) continue;
            }
            data_line(l, line);
        }
    }

    // "*KEYWORD, PARAM=value, FLAG, ...": ends the block being read and starts the next.
    void keyword_line(std::string_view l, std::uint64_t line) {
        if (mode == Mode::element) {
            if (!pending.empty()) sc.fail_at(pending_line, "element continues past the end of its *ELEMENT block");
        }
        any_keyword = true;
        split(l.substr(1), fields, continued);
        std::string kw = fields.empty() ? std::string() : upper(fields[0]);
        std::map<std::string, std::string> params;
        std::vector<std::string> flags;
        for (std::size_t i = 1; i < fields.size(); ++i) {
            auto eq = fields[i].find('=');
            if (eq == std::string_view::npos) flags.push_back(upper(fields[i]));
            else params[upper(trim(fields[i].substr(0, eq)))] = std::string(trim(fields[i].substr(eq + 1)));
        }
        if (kw == "NODE") {
            start_nodes();
        } else if (kw == "ELEMENT") {
            start_elements(params, line);
        } else if (kw == "ELSET") {
            start_elset(params, flags, line);
        } else if (kw == "INCLUDE") {
            include(params, line);
        } else {
            mode = Mode::skip;
            ignored[kw.empty() ? std::string("*") : kw]++;
        }
    }

    // *INCLUDE, INPUT=path: that file's lines read here, as if they stood in place of this line (the
    // block being read goes on into them). A relative path is taken from this file's folder.
    void include(std::map<std::string, std::string>& params, std::uint64_t line) {
        if (!params.count("INPUT")) sc.fail_at(line, "*INCLUDE without INPUT=");
        std::string name = params["INPUT"];
        if (name.size() >= 2 && (name.front() == '"' || name.front() == '\'') && name.back() == name.front())
            name = name.substr(1, name.size() - 2);
        std::filesystem::path path(name);
        if (path.is_relative()) path = std::filesystem::path(files[file]).parent_path() / path;
        if (include_depth == kMaxIncludeDepth)
            sc.fail_at(line, "*INCLUDE nested more than " + std::to_string(kMaxIncludeDepth) + " deep (does a file include itself?)");
        if (!std::filesystem::is_regular_file(path)) sc.fail_at(line, "*INCLUDE: no file " + path.string());
        included.push_back(load_file(path.string(), false));
        const std::string_view text = included.back().view();
        Scanner outer_sc = sc;
        const std::string_view outer_data = data;
        const std::size_t outer_file = file;
        files.push_back(path.string());
        file = files.size() - 1;
        sc = Scanner(files[file], text);
        data = text;
        ++include_depth;
        read_lines();
        if (!pending.empty()) sc.fail_at(pending_line, "element continues past the end of the included file");
        --include_depth;
        sc = outer_sc;
        data = outer_data;
        file = outer_file;
    }

    void start_nodes() {
        mode = Mode::node;
        const std::size_t n = lines_in_block(data, sc.pos());
        b.reserve_points(n);
        nodes.reserve(nodes.size() + n);
    }

    // *ELEMENT, TYPE=...[, ELSET=...]: the kind and set of the block's elements, and room for them.
    void start_elements(std::map<std::string, std::string>& params, std::uint64_t line) {
        mode = Mode::element;
        if (!params.count("TYPE")) sc.fail_at(line, "*ELEMENT without TYPE=");
        type_name = upper(params["TYPE"]);
        kind = abaqus_kind(type_name);
        if (kind.nodes == 0) notes.push_back("skipped elements of unsupported type " + type_name);
        cur_elset = params.count("ELSET") ? static_cast<std::int64_t>(set_of(params["ELSET"])) : -1;
        if (kind.nodes != 0) {
            const std::size_t n = lines_in_block(data, sc.pos());
            VolumeBuilder::grow(elems, n);
            VolumeBuilder::grow(elem_line, n);
            VolumeBuilder::grow(elem_file, n);
            VolumeBuilder::grow(node_refs, n * static_cast<std::size_t>(kind.corners));
        }
    }

    // *ELSET, ELSET=name[, GENERATE]: a new definition of the set, which the block's lines fill.
    void start_elset(std::map<std::string, std::string>& params, const std::vector<std::string>& flags, std::uint64_t line) {
        if (!params.count("ELSET")) sc.fail_at(line, "*ELSET without ELSET=");
        mode = Mode::elset;
        generate = std::find(flags.begin(), flags.end(), "GENERATE") != flags.end();
        std::size_t s = set_of(params["ELSET"]);
        elsets.push_back(ElsetDef{s, {}, {}, {}});
    }
    // "id, x, y[, z]" in the plain form fast_fields reads; false leaves the line to node_line.
    bool fast_node_line(std::string_view l) {
        std::int64_t id;
        double xyz[3];
        int n = 0;
        if (fast_fields(l, id, xyz, 3, n) && n >= 2 && npoints < kMaxTableSize) {
            nodes.add(id, npoints++);
            b.add_point(xyz[0], xyz[1], n == 3 ? xyz[2] : 0.0);
            return true;
        }
        return false;
    }

    // A whole element "id, n1, ..., nk" on one line in the plain form; false leaves the line to
    // element_line.
    bool fast_element_line(std::string_view l, std::uint64_t line) {
        std::int64_t id, refs[27];
        int n = 0;
        if (fast_fields(l, id, refs, kind.nodes, n) && n == kind.nodes) {
            elems.push_back(Elem{id, static_cast<std::int32_t>(cur_elset), kind_index()});
            node_refs.insert(node_refs.end(), refs, refs + kind.corners);
            elem_line.push_back(line);
            elem_file.push_back(static_cast<std::uint32_t>(file));
            return true;
        }
        return false;
    }

    // Index of the current block's kind in kinds, appended unless it is the last one.
    std::uint32_t kind_index() {
        if (kinds.empty() || kinds.back().name != kind.name || kinds.back().nodes != kind.nodes) kinds.push_back(kind);
        return static_cast<std::uint32_t>(kinds.size() - 1);
    }

    // A data line the fast paths left: its fields, read (or reported) by the block's reader.
    void data_line(std::string_view l, std::uint64_t line) {
        split(l, fields, continued);
        switch (mode) {
            case Mode::node: node_line(line); break;
            case Mode::element: element_line(line); break;
            case Mode::elset: elset_line(line); break;
            case Mode::none:
                sc.fail_at(line, "data line before any keyword");
            case Mode::skip:
                break;
        }
    }

    void node_line(std::uint64_t line) {
        if (fields.size() < 3 || fields.size() > 4) sc.fail_at(line, "a *NODE line needs: number, x, y[, z]");
        auto id = sc.parse_integer(fields[0], "a node number");
        double x = sc.parse_real(fields[1], "a coordinate"), y = sc.parse_real(fields[2], "a coordinate");
        double z = fields.size() > 3 ? sc.parse_real(fields[3], "a coordinate") : 0.0;
        if (npoints == kMaxTableSize) sc.fail_at(line, "too many nodes");
        nodes.add(id, npoints++);
        b.add_point(x, y, z);
    }

    // Fields of an element, which a trailing comma continues on the next line; the element is
    // added once it has all its nodes or its last line ends.
    void element_line(std::uint64_t line) {
        if (pending.empty()) pending_line = line;
        pending.insert(pending.end(), fields.begin(), fields.end());
        bool full = kind.nodes != 0 && pending.size() >= static_cast<std::size_t>(kind.nodes) + 1;
        if (!continued || full) {
            if (pending.size() > static_cast<std::size_t>(kind.nodes) + 1 && kind.nodes != 0) fail_node_count();
            finish_element();
        }
    }

    // The element whose fields are pending: added with its corner node numbers (the other nodes
    // are checked to be numbers and dropped).
    void finish_element() {
        if (pending.empty()) return;
        std::uint64_t line = pending_line;
        if (kind.nodes == 0) {  // unsupported type: counted and skipped
            b.counts[type_name]++;
            b.skipped[type_name]++;
            pending.clear();
            return;
        }
        if (pending.size() != static_cast<std::size_t>(kind.nodes) + 1) fail_node_count();
        const std::uint32_t k = kind_index();
        Elem e{sc.parse_integer(pending[0], "an element number"), static_cast<std::int32_t>(cur_elset), k};
        for (int j = 0; j < kind.corners; ++j) node_refs.push_back(sc.parse_integer(pending[1 + static_cast<std::size_t>(j)], "a node number"));
        for (std::size_t j = static_cast<std::size_t>(kind.corners) + 1; j < pending.size(); ++j) sc.parse_integer(pending[j], "a node number");
        elems.push_back(e);
        elem_line.push_back(line);
        elem_file.push_back(static_cast<std::uint32_t>(file));
        pending.clear();
    }

    [[noreturn]] void fail_node_count() const {
        sc.fail_at(pending_line, "element of type " + type_name + " has " + std::to_string(pending.size() - 1) +
                                     " nodes, expected " + std::to_string(kind.nodes));
    }

    // A line of an *ELSET block: "first, last[, step]" with GENERATE, else element numbers and
    // names of sets defined before.
    void elset_line(std::uint64_t line) {
        auto& d = elsets.back();
        if (generate) {
            if (fields.size() < 2 || fields.size() > 3) sc.fail_at(line, "*ELSET, GENERATE needs: first, last[, step]");
            std::int64_t a = sc.parse_integer(fields[0], "a first element number"), e = sc.parse_integer(fields[1], "a last element number");
            std::int64_t st = fields.size() == 3 ? sc.parse_integer(fields[2], "a step") : 1;
            if (st <= 0 || e < a) sc.fail_at(line, "*ELSET, GENERATE: empty or invalid range");
            d.ranges.push_back({a, e, st});
        } else {
            for (auto t : fields) {
                if (std::isdigit(static_cast<unsigned char>(t[0])) || t[0] == '-' || t[0] == '+') d.ids.push_back(sc.parse_integer(t, "an element number"));
                else {
                    auto it = set_index.find(upper(t));
                    if (it == set_index.end()) sc.fail_at(line, "*ELSET refers to undefined set '" + Scanner::clip(t) + "'");
                    d.subsets.push_back(it->second);
                }
            }
        }
    }

    // Element numbers -> positions, for *ELSET.
    NodeMap element_positions() const {
        NodeMap elem_index;
        elem_index.reserve(elems.size());
        for (std::size_t i = 0; i < elems.size(); ++i) elem_index.add(elems[i].id, static_cast<std::uint32_t>(i));
        std::int64_t dup = 0;
        if (!elem_index.finalize(dup)) sc.fail_at(0, "element " + std::to_string(dup) + " defined twice");
        return elem_index;
    }

    // Region set of each element: its *ELEMENT ELSET, else the first *ELSET (in file order) holding it.
    std::vector<std::int32_t> element_regions(const NodeMap& elem_index) const {
        std::vector<std::int32_t> region(elems.size(), -1);
        for (std::size_t i = 0; i < elems.size(); ++i) region[i] = elems[i].elset;
        std::vector<std::vector<std::uint32_t>> members(set_names.size());  // explicit members per set
        for (std::size_t i = 0; i < elems.size(); ++i)
            if (elems[i].elset >= 0) members[static_cast<std::size_t>(elems[i].elset)].push_back(static_cast<std::uint32_t>(i));
        for (const auto& d : elsets) {
            add_members(d, elem_index, members);
            for (auto ix : members[d.set])
                if (region[ix] < 0) region[ix] = static_cast<std::int32_t>(d.set);
        }
        return region;
    }

    // Adds the elements an *ELSET definition lists (numbers, the members of other sets, GENERATE
    // ranges) to the members of its set.
    void add_members(const ElsetDef& d, const NodeMap& elem_index, std::vector<std::vector<std::uint32_t>>& members) const {
        auto& m = members[d.set];
        for (auto id : d.ids) {
            auto ix = elem_index.find(id);
            if (ix != kNone) m.push_back(ix);
        }
        for (auto s : d.subsets)
            if (s != d.set) { auto copy = members[s]; m.insert(m.end(), copy.begin(), copy.end()); }
        for (auto [a, e, st] : d.ranges) add_range_members(a, e, st, elem_index, m);
    }

    // The elements numbered a, a + st, ... up to e: looked up one by one, or, when the range holds
    // more numbers than there are elements, found by one scan of the elements.
    void add_range_members(std::int64_t a, std::int64_t e, std::int64_t st, const NodeMap& elem_index,
                           std::vector<std::uint32_t>& m) const {
        std::uint64_t count = static_cast<std::uint64_t>((e - a) / st) + 1;
        if (count <= elems.size()) {
            for (std::int64_t id = a; id <= e; id += st) {
                auto ix = elem_index.find(id);
                if (ix != kNone) m.push_back(ix);
            }
        } else {
            for (std::size_t i = 0; i < elems.size(); ++i)
                if (elems[i].id >= a && elems[i].id <= e && (elems[i].id - a) % st == 0) m.push_back(static_cast<std::uint32_t>(i));
        }
    }

    // Tags 1, 2, ... for the sets used as regions, in order of first appearance; a set's name
    // goes to the mesh as a region name (it holds cells) and a surface name (it holds facets).
    std::vector<Tag> tag_region_sets(const std::vector<std::int32_t>& region) {
        std::vector<Tag> set_tag(set_names.size(), kNoTag);
        std::vector<char> used(set_names.size(), 0);  // bit 1: by a cell, bit 2: by a facet
        for (std::size_t i = 0; i < elems.size(); ++i)
            if (region[i] >= 0) used[static_cast<std::size_t>(region[i])] |= kinds[elems[i].kind].cls == ElementClass::cell ? 1 : 2;
        Tag next = 1;
        for (std::size_t s = 0; s < set_names.size(); ++s)
            if (used[s]) {
                set_tag[s] = next++;
                if (used[s] & 1) b.mesh.region_names[set_tag[s]] = set_names[s];
                if (used[s] & 2) b.mesh.surface_names[set_tag[s]] = set_names[s];
            }
        return set_tag;
    }

    // Room for the cells, at their mean corner count.
    void reserve_cells() {
        std::size_t cells = 0, corners = 0;
        for (const Elem& e : elems)
            if (kinds[e.kind].cls == ElementClass::cell) ++cells, corners += static_cast<std::size_t>(kinds[e.kind].corners);
        b.reserve_cells(cells, cells ? static_cast<int>((corners + cells - 1) / cells) : 4);
    }

    // Every element into the mesh, its corners resolved from node numbers to points, its tag
    // that of its region set.
    void add_elements(const std::vector<std::int32_t>& region, const std::vector<Tag>& set_tag) {
        std::uint32_t nv[27];
        std::size_t first_ref = 0;
        for (std::size_t i = 0; i < elems.size(); ++i) {
            const Elem& e = elems[i];
            const ElementKind& kind_i = kinds[e.kind];
            for (int j = 0; j < kind_i.corners; ++j) {
                auto ref = node_refs[first_ref + static_cast<std::size_t>(j)];
                auto ix = nodes.find(ref);
                if (ix == kNone)
                    throw IoError(files[elem_file[i]], elem_line[i],
                                  "element " + std::to_string(e.id) + " references undefined node " + std::to_string(ref));
                nv[j] = ix;
            }
            Tag tag = region[i] >= 0 ? set_tag[static_cast<std::size_t>(region[i])] : kNoTag;
            first_ref += static_cast<std::size_t>(kind_i.corners);
            b.add(kind_i, nv, tag);
        }
    }
};

}  // namespace

MeshInput read_abaqus(const std::string& file, std::string_view data, const ReadOptions&) {
    return AbaqusReader(file, data).read();
}

}  // namespace meshbrep::io
