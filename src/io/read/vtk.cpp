// VTK legacy reader (ASCII and big-endian BINARY; cell lists in the classic layout and the 5.1
// OFFSETS/CONNECTIVITY one). UNSTRUCTURED_GRID: a volume mesh, region tags from a CELL_DATA array.
// POLYDATA: a polygon soup from POLYGONS and TRIANGLE_STRIPS (VERTICES and LINES counted and
// skipped), surface tags from an integer CELL_DATA array over its cells. O(file size).
#include <bit>
#include <cstring>
#include <string>
#include <vector>

#include "util/huge_pages.hpp"
#include "io/read/readers.hpp"
#include "io/read/scanner.hpp"
#include "io/read/vtk_cells.hpp"
#include "io/read/vtk_fields.hpp"

namespace meshbrep::io {

namespace {

struct VtkType {
    int bytes = 0;  // 0: unknown type name
    bool integer = false;
    bool is_signed = true;
};

VtkType vtk_type(std::string_view t) {
    // Classic names, and the fixed-width vtktype* names of VTK 5.1 files (meshio writes them).
    if (t == "float" || t == "vtktypefloat32") return {4, false};
    if (t == "double" || t == "vtktypefloat64") return {8, false};
    if (t == "int" || t == "vtktypeint32") return {4, true};
    if (t == "unsigned_int" || t == "vtktypeuint32") return {4, true, false};
    if (t == "long" || t == "vtktypeint64" || t == "vtkIdType") return {8, true};
    if (t == "unsigned_long" || t == "vtktypeuint64") return {8, true, false};
    if (t == "short" || t == "vtktypeint16") return {2, true};
    if (t == "unsigned_short" || t == "vtktypeuint16") return {2, true, false};
    if (t == "char" || t == "signed_char" || t == "vtktypeint8") return {1, true};
    if (t == "unsigned_char" || t == "vtktypeuint8") return {1, true, false};
    return {};
}

class VtkReader {
public:
    VtkReader(const std::string& file, std::string_view data, const ReadOptions& opt)
        : file_(file), data_(data), opt_(opt), sc_(file, data) {}

    MeshInput read() {
        if (data_.empty()) sc_.fail("empty file (expected '# vtk DataFile Version')");
        auto header = sc_.rest_of_line();
        if (!header.starts_with("# vtk DataFile Version"))
            sc_.fail_at(1, "not a VTK legacy file (expected '# vtk DataFile Version')");
        std::string_view ver = header.substr(22);
        while (!ver.empty() && ver.front() == ' ') ver.remove_prefix(1);
        while (!ver.empty() && (ver.back() == ' ' || ver.back() == '\r')) ver.remove_suffix(1);
        if (ver == "5.1") v51_ = true;
        else if (!(ver == "1.0" || ver == "2.0" || ver == "3.0" || ver == "4.0" || ver == "4.1" || ver == "4.2" || ver == "5.0"))
            sc_.fail_at(1, "unsupported VTK legacy version '" + Scanner::clip(ver) + "'");
        sc_.rest_of_line();  // title
        auto enc = sc_.token();
        if (enc == "BINARY") binary_ = true;
        else if (enc != "ASCII") sc_.fail("expected ASCII or BINARY, found '" + Scanner::clip(enc) + "'");
        auto ds = sc_.token();
        if (ds != "DATASET") sc_.fail("expected DATASET, found '" + Scanner::clip(ds) + "'");
        auto kind = sc_.require_token("a dataset type");
        if (kind != "UNSTRUCTURED_GRID" && kind != "POLYDATA")
            sc_.fail("VTK dataset '" + Scanner::clip(kind) + "' is not supported (only UNSTRUCTURED_GRID and POLYDATA)");
        polydata_ = kind == "POLYDATA";

        std::vector<std::int64_t> conn, offsets, types;
        std::vector<VtkArray> arrays, point_arrays;  // CELL_DATA, POINT_DATA
        std::uint64_t cells_line = 0;
        int data_mode = 0;  // 0: none yet, 1: CELL_DATA, 2: POINT_DATA
        std::uint64_t data_count = 0;
        bool have_points = false, have_cells = false, have_types = false;
        while (true) {
            auto kw = sc_.token();
            if (kw.empty()) break;
            std::uint64_t kw_line = sc_.line();
            if (kw == "POINTS") {
                if (have_points) sc_.fail("second POINTS section");
                have_points = true;
                auto n = count("number of points");
                auto t = type_of(sc_.require_token("a data type"));
                std::vector<double> xyz;
                values(t, 3 * n, xyz, nullptr);
                for (std::uint64_t i = 0; i < 3 * n; ++i)
                    if (!std::isfinite(xyz[i])) sc_.fail_at(kw_line, "non-finite point coordinate (point " + std::to_string(i / 3) + ")");
                if (polydata_) {
                    soup_.points.reserve(n);
                    for (std::uint64_t i = 0; i < n; ++i) soup_.points.push_back({xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]});
                } else {
                    b_.reserve_points(n);
                    for (std::uint64_t i = 0; i < n; ++i) b_.add_point(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
                }
            } else if (polydata_ && (kw == "VERTICES" || kw == "LINES" || kw == "POLYGONS" || kw == "TRIANGLE_STRIPS")) {
                PolyList& l = poly_[kw == "VERTICES" ? 0 : kw == "LINES" ? 1 : kw == "POLYGONS" ? 2 : 3];
                if (l.line) sc_.fail("second " + std::string(kw) + " section");
                l.line = kw_line;
                auto a = count("number of cells");
                auto size = count("size of the cell list");
                if (v51_) read_cells51(a, size, l.conn, l.offsets);
                else read_cells_classic(a, size, l.conn, l.offsets);
            } else if (!polydata_ && kw == "CELLS") {
                if (have_cells) sc_.fail("second CELLS section");
                have_cells = true;
                cells_line = kw_line;
                auto a = count("number of cells");
                auto size = count("size of the cell list");
                if (v51_) read_cells51(a, size, conn, offsets);
                else read_cells_classic(a, size, conn, offsets);
            } else if (!polydata_ && kw == "CELL_TYPES") {
                if (have_types) sc_.fail("second CELL_TYPES section");
                have_types = true;
                auto n = count("number of cell types");
                VtkType t{4, true};
                std::vector<double> v;
                values(t, n, v, &types);
            } else if (kw == "CELL_DATA" || kw == "POINT_DATA") {
                data_mode = kw == "CELL_DATA" ? 1 : 2;
                data_count = count("number of data values");
            } else if (kw == "SCALARS" || kw == "FIELD" || kw == "VECTORS" || kw == "NORMALS" || kw == "TENSORS" ||
                       kw == "TEXTURE_COORDINATES" || kw == "COLOR_SCALARS" || kw == "LOOKUP_TABLE" ||
                       kw == "GLOBAL_IDS" || kw == "PEDIGREE_IDS") {
                if (data_mode == 0 && kw == "FIELD") read_attribute(kw, kw_line, 2, 0, nullptr);  // dataset field data
                else read_attribute(kw, kw_line, data_mode, data_count, data_mode == 1 ? &arrays : &point_arrays);
            } else if (kw == "METADATA") {
                skip_metadata();
            } else {
                sc_.fail("unknown VTK keyword '" + Scanner::clip(kw) + "'");
            }
        }
        if (!have_points) sc_.fail("no POINTS section");
        if (polydata_) return polygons(arrays, point_arrays);
        if (!have_cells) sc_.fail("no CELLS section");
        if (!have_types) sc_.fail("no CELL_TYPES section");
        add_vtk_cells(b_, file_, conn, offsets, types, arrays, opt_.region_array, cells_line, notes_);
        add_vtk_fields(b_.mesh, file_, point_arrays, arrays, types, notes_);
        return b_.finish(binary_ ? "vtk-legacy-binary" : "vtk-legacy-ascii", std::move(notes_));
    }

private:
    // One cell list of a POLYDATA: VERTICES, LINES, POLYGONS or TRIANGLE_STRIPS, in CELL_DATA order.
    struct PolyList {
        std::vector<std::int64_t> conn, offsets;
        std::uint64_t line = 0;  // of its keyword; 0: absent
        std::size_t size() const { return offsets.empty() ? 0 : offsets.size() - 1; }
    };

    // The POLYDATA's polygons and strips (each strip of n points as its n - 2 triangles, every
    // other one reversed so that all keep the strip's orientation) as a soup; the surface tag of
    // each from the cell-data array pick_region_array picks over all the cells.
    MeshInput polygons(const std::vector<VtkArray>& arrays, const std::vector<VtkArray>& point_arrays) {
        const std::uint64_t ncells = poly_[0].size() + poly_[1].size() + poly_[2].size() + poly_[3].size();
        const long ra = pick_region_array(arrays, opt_.region_array, ncells, file_);
        const VtkArray* tags = ra >= 0 ? &arrays[static_cast<std::size_t>(ra)] : nullptr;
        if (tags) notes_.push_back("surface tags from cell-data array '" + tags->name + "'");
        if (!point_arrays.empty() || arrays.size() > (tags ? 1u : 0u))
            notes_.push_back("POLYDATA: point and cell data other than the surface tag are not read");
        const std::uint64_t npoints = soup_.points.size();
        std::uint64_t cell = poly_[0].size() + poly_[1].size(), polygons = 0, strips = 0;
        auto node = [&](const PolyList& l, std::int64_t v) {
            if (v < 0 || static_cast<std::uint64_t>(v) >= npoints)
                sc_.fail_at(l.line, "cell " + std::to_string(cell) + ": point index " + std::to_string(v) + " out of range [0, " +
                            std::to_string(npoints) + ")");
            return MeshVertexId(static_cast<std::uint32_t>(v));
        };
        auto tag_of = [&]() { return tags ? Tag(tags->values[cell]) : kNoTag; };
        for (int which : {2, 3}) {
            const PolyList& l = poly_[which];
            for (std::size_t c = 0; c < l.size(); ++c, ++cell) {
                const std::int64_t b0 = l.offsets[c], e0 = l.offsets[c + 1];
                if (e0 - b0 < 3)
                    sc_.fail_at(l.line, "cell " + std::to_string(cell) + ": a " + (which == 2 ? "polygon" : "triangle strip") +
                                " of " + std::to_string(e0 - b0) + " points");
                if (which == 2) {
                    for (std::int64_t k = b0; k < e0; ++k) soup_.polygons.push_item(node(l, l.conn[static_cast<std::size_t>(k)]));
                    soup_.polygons.close_row();
                    soup_.polygon_tag.push_back(tag_of());
                    ++polygons;
                    continue;
                }
                for (std::int64_t k = b0; k + 2 < e0; ++k) {
                    const bool odd = (k - b0) % 2 == 1;
                    const std::int64_t a = l.conn[std::size_t(k)], bb = l.conn[std::size_t(k + 1)], c2 = l.conn[std::size_t(k + 2)];
                    for (std::int64_t v : {a, odd ? c2 : bb, odd ? bb : c2}) soup_.polygons.push_item(node(l, v));
                    soup_.polygons.close_row();
                    soup_.polygon_tag.push_back(tag_of());
                    ++strips;
                }
            }
        }
        if (!tags) soup_.polygon_tag = {};
        MeshInput in;
        in.report.format = binary_ ? "vtk-legacy-binary" : "vtk-legacy-ascii";
        in.report.elements["vertex"] = npoints;
        if (polygons) in.report.elements["polygon"] = polygons;
        if (strips) in.report.elements["strip triangle"] = strips;
        if (poly_[0].size()) in.report.elements["vertex cell (skipped)"] = poly_[0].size();
        if (poly_[1].size()) in.report.elements["line (skipped)"] = poly_[1].size();
        in.report.notes = std::move(notes_);
        in.mesh = std::move(soup_);
        return in;
    }

    std::uint64_t count(std::string_view what) {
        return static_cast<std::uint64_t>(sc_.integer_in(0, static_cast<std::int64_t>(kMaxTableSize), what));
    }
    VtkType type_of(std::string_view t) {
        auto vt = vtk_type(t);
        if (!vt.bytes) sc_.fail("unsupported VTK data type '" + Scanner::clip(t) + "'");
        return vt;
    }

    // Reads N values (ASCII tokens or big-endian binary) into reals, or into ints when non-null.
    void values(VtkType t, std::uint64_t n, std::vector<double>& reals, std::vector<std::int64_t>* ints) {
        if (binary_) {
            std::uint64_t line = sc_.line();
            sc_.skip_line();
            std::size_t p = sc_.pos();
            std::uint64_t left = data_.size() - p;
            if (n > left / static_cast<std::uint64_t>(t.bytes))
                sc_.fail_at(line, std::to_string(n) + " binary values of " + std::to_string(t.bytes) + " bytes do not fit the remaining " +
                         std::to_string(left) + " bytes");
            if (ints) ints->resize(static_cast<std::size_t>(n)); else reals.resize(static_cast<std::size_t>(n));
            const unsigned char* q = reinterpret_cast<const unsigned char*>(data_.data() + p);
            for (std::uint64_t i = 0; i < n; ++i, q += t.bytes) {
                std::uint64_t u = 0;
                for (int k = 0; k < t.bytes; ++k) u = (u << 8) | q[k];
                double d;
                std::int64_t iv = 0;
                if (!t.integer) {
                    d = t.bytes == 4 ? static_cast<double>(std::bit_cast<float>(static_cast<std::uint32_t>(u))) : std::bit_cast<double>(u);
                    iv = std::isfinite(d) && std::abs(d) < 9e18 ? static_cast<std::int64_t>(d) : 0;
                } else {
                    if (t.is_signed && t.bytes < 8 && (u >> (8 * t.bytes - 1))) u |= ~((std::uint64_t(1) << (8 * t.bytes)) - 1);
                    iv = static_cast<std::int64_t>(u);
                    d = static_cast<double>(iv);
                }
                if (ints) (*ints)[static_cast<std::size_t>(i)] = iv; else reals[static_cast<std::size_t>(i)] = d;
            }
            sc_.seek(p + static_cast<std::size_t>(n * static_cast<std::uint64_t>(t.bytes)), sc_.line());
            return;
        }
        if (n > sc_.remaining() / 2 + 1)
            sc_.fail(std::to_string(n) + " values are more than the remaining " + std::to_string(sc_.remaining()) + " bytes can hold");
        if (ints) {
            ints->clear();
            reserve_huge(*ints, static_cast<std::size_t>(n));
            for (std::uint64_t i = 0; i < n; ++i) ints->push_back(sc_.integer("an integer value"));
        } else {
            reals.clear();
            reserve_huge(reals, static_cast<std::size_t>(n));
            for (std::uint64_t i = 0; i < n; ++i) reals.push_back(t.integer ? static_cast<double>(sc_.integer("an integer value")) : sc_.real("a number"));
        }
    }

    void read_cells_classic(std::uint64_t ncells, std::uint64_t size, std::vector<std::int64_t>& conn,
                            std::vector<std::int64_t>& offsets) {
        std::vector<std::int64_t> raw;
        std::vector<double> unused;
        std::uint64_t line = sc_.line();
        if (ncells > size) sc_.fail("CELLS: more cells than list entries");
        values({4, true}, size, unused, &raw);
        offsets.reserve(static_cast<std::size_t>(ncells + 1));
        conn.reserve(static_cast<std::size_t>(size - ncells));
        offsets.push_back(0);
        std::uint64_t p = 0;
        for (std::uint64_t c = 0; c < ncells; ++c) {
            if (p >= size) sc_.fail_at(line, "CELLS list ends before cell " + std::to_string(c));
            std::int64_t n = raw[static_cast<std::size_t>(p++)];
            if (n < 0 || static_cast<std::uint64_t>(n) > size - p)
                sc_.fail_at(line, "CELLS: cell " + std::to_string(c) + " has a node count " + std::to_string(n) + " beyond the list");
            for (std::int64_t j = 0; j < n; ++j) conn.push_back(raw[static_cast<std::size_t>(p++)]);
            offsets.push_back(static_cast<std::int64_t>(conn.size()));
        }
        if (p != size) sc_.fail_at(line, "CELLS list size " + std::to_string(size) + " does not match its cells (" + std::to_string(p) + " entries used)");
    }

    void read_cells51(std::uint64_t noffsets, std::uint64_t nconn, std::vector<std::int64_t>& conn,
                      std::vector<std::int64_t>& offsets) {
        if (noffsets == 0) sc_.fail("CELLS: VTK 5.1 needs at least one offset");
        std::vector<double> unused;
        for (int part = 0; part < 2; ++part) {
            auto kw = sc_.token();
            std::string_view want = part == 0 ? "OFFSETS" : "CONNECTIVITY";
            if (kw != want) sc_.fail("expected " + std::string(want) + ", found '" + Scanner::clip(kw) + "'");
            auto t = type_of(sc_.require_token("a data type"));
            if (!t.integer) sc_.fail(std::string(want) + " must have an integer type");
            values(t, part == 0 ? noffsets : nconn, unused, part == 0 ? &offsets : &conn);
        }
        if (offsets.front() != 0 || static_cast<std::uint64_t>(offsets.back()) != nconn)
            sc_.fail("CELLS: OFFSETS must start at 0 and end at the CONNECTIVITY size");
    }

    // Reads one attribute; SCALARS, VECTORS, NORMALS, TENSORS and FIELD arrays of N tuples go to
    // OUT (when not null), the others are read past.
    void read_attribute(std::string_view kw, std::uint64_t line, int mode, std::uint64_t n, std::vector<VtkArray>* out) {
        if (mode == 0) sc_.fail(std::string(kw) + " before CELL_DATA or POINT_DATA");
        std::vector<double> v;
        if (kw == "FIELD") {
            sc_.require_token("a field name");
            auto narrays = sc_.integer_in(0, 100000, "number of field arrays");
            for (std::int64_t i = 0; i < narrays; ++i) {
                VtkArray a;
                a.name = std::string(sc_.require_token("an array name"));
                a.line = sc_.line();
                a.components = count("number of components");
                auto tuples = count("number of tuples");
                auto t = type_of(sc_.require_token("a data type"));
                a.integer = t.integer;
                if (a.components > 0 && tuples > kMaxTableSize / a.components) sc_.fail("field array too large");
                values(t, a.components * tuples, a.values, nullptr);
                if (out && tuples == n) out->push_back(std::move(a));
            }
            return;
        }
        if (kw == "SCALARS") {
            VtkArray a;
            a.name = std::string(sc_.require_token("an array name"));
            a.line = line;
            auto t = type_of(sc_.require_token("a data type"));
            a.integer = t.integer;
            if (!sc_.at_line_end()) a.components = static_cast<std::uint64_t>(sc_.integer_in(1, 4, "number of components"));
            auto lt = sc_.token();
            if (lt != "LOOKUP_TABLE") sc_.fail("expected LOOKUP_TABLE after SCALARS, found '" + Scanner::clip(lt) + "'");
            sc_.require_token("a lookup table name");
            values(t, a.components * n, a.values, nullptr);
            if (out) out->push_back(std::move(a));
            return;
        }
        if (kw == "LOOKUP_TABLE") {  // a table of its own: name size, then size RGBA floats
            sc_.require_token("a lookup table name");
            auto size = count("lookup table size");
            values(binary_ ? VtkType{1, true, false} : VtkType{4, false}, 4 * size, v, nullptr);
            return;
        }
        if (kw == "COLOR_SCALARS") {
            sc_.require_token("an array name");
            auto nv = count("number of color values");
            values(binary_ ? VtkType{1, true, false} : VtkType{4, false}, nv * n, v, nullptr);
            return;
        }
        VtkArray a;
        a.name = std::string(sc_.require_token("an array name"));
        a.line = line;
        std::uint64_t width = kw == "TENSORS" ? 9 : kw == "GLOBAL_IDS" || kw == "PEDIGREE_IDS" ? 1 : 3;
        if (kw == "TEXTURE_COORDINATES") width = static_cast<std::uint64_t>(sc_.integer_in(1, 3, "texture dimension"));
        auto t = type_of(sc_.require_token("a data type"));
        a.components = width;
        a.integer = t.integer;
        values(t, width * n, a.values, nullptr);
        if (out && (kw == "VECTORS" || kw == "NORMALS" || kw == "TENSORS")) out->push_back(std::move(a));
    }

    // METADATA blocks end at an empty line.
    void skip_metadata() {
        sc_.skip_line();
        while (sc_.remaining() > 0) {
            auto l = sc_.rest_of_line();
            bool blank = true;
            for (char c : l) blank = blank && (c == ' ' || c == '\t' || c == '\r');
            if (blank) break;
        }
    }

    std::string file_;
    std::string_view data_;
    const ReadOptions& opt_;
    Scanner sc_;
    bool binary_ = false, v51_ = false, polydata_ = false;
    VolumeBuilder b_;
    PolygonSoup soup_;   // POLYDATA
    PolyList poly_[4];   // POLYDATA: VERTICES, LINES, POLYGONS, TRIANGLE_STRIPS
    std::vector<std::string> notes_;
};

}  // namespace

MeshInput read_vtk(const std::string& file, std::string_view data, const ReadOptions& options) {
    return VtkReader(file, data, options).read();
}

}  // namespace meshbrep::io
