// VTU (VTK XML UnstructuredGrid) reader with a small tolerant tag scanner: DataArrays in ascii,
// inline base64 (UInt32/UInt64 headers, optional zlib blocks) or raw appended data. O(file size).
#include <zlib.h>

#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "io/cell_kinds.hpp"
#include "util/huge_pages.hpp"
#include "io/read/readers.hpp"
#include "io/read/scanner.hpp"
#include "io/read/vtk_cells.hpp"
#include "io/read/vtk_fields.hpp"

namespace meshbrep::io {

namespace {

struct XmlTag {
    std::string_view name;
    std::vector<std::pair<std::string_view, std::string_view>> attrs;
    bool closing = false, self_closing = false;
    std::size_t begin = 0, end = 0;  // '<' and one past '>'
    std::uint64_t line = 0;
    std::string_view attr(std::string_view key) const {
        for (const auto& [k, v] : attrs)
            if (k == key) return v;
        return {};
    }
};

class XmlScanner {
public:
    XmlScanner(const std::string& file, std::string_view data) : file_(file), data_(data) {}

    // The next element tag at or after pos (comments, <?...?> and <!...> skipped); false at end.
    bool next(XmlTag& t) {
        while (true) {
            std::size_t lt = data_.find('<', pos_);
            if (lt == std::string_view::npos) return false;
            if (data_.compare(lt, 4, "<!--") == 0) { pos_ = skip_to(lt, "-->"); continue; }
            if (data_.compare(lt, 2, "<?") == 0) { pos_ = skip_to(lt, "?>"); continue; }
            if (data_.compare(lt, 2, "<!") == 0) { pos_ = skip_to(lt, ">"); continue; }
            t = XmlTag{};
            t.begin = lt;
            t.line = line_at(lt);
            std::size_t p = lt + 1;
            if (p < data_.size() && data_[p] == '/') { t.closing = true; ++p; }
            std::size_t nb = p;
            while (p < data_.size() && !is_space(data_[p]) && data_[p] != '>' && data_[p] != '/') ++p;
            t.name = data_.substr(nb, p - nb);
            if (t.name.empty()) fail(t.line, "malformed XML tag");
            while (true) {
                while (p < data_.size() && is_space(data_[p])) ++p;
                if (p >= data_.size()) fail(t.line, "unterminated XML tag <" + Scanner::clip(t.name) + ">");
                if (data_[p] == '>') { ++p; break; }
                if (data_[p] == '/' && p + 1 < data_.size() && data_[p + 1] == '>') { t.self_closing = true; p += 2; break; }
                std::size_t kb = p;
                while (p < data_.size() && !is_space(data_[p]) && data_[p] != '=' && data_[p] != '>' && data_[p] != '/') ++p;
                std::string_view key = data_.substr(kb, p - kb);
                while (p < data_.size() && is_space(data_[p])) ++p;
                if (key.empty() || p >= data_.size() || data_[p] != '=')
                    fail(t.line, "malformed attribute in XML tag <" + Scanner::clip(t.name) + ">");
                ++p;
                while (p < data_.size() && is_space(data_[p])) ++p;
                if (p >= data_.size() || (data_[p] != '"' && data_[p] != '\''))
                    fail(t.line, "attribute '" + Scanner::clip(key) + "' has no quoted value");
                char q = data_[p++];
                std::size_t ve = data_.find(q, p);
                if (ve == std::string_view::npos) fail(t.line, "unterminated attribute value");
                t.attrs.emplace_back(key, data_.substr(p, ve - p));
                p = ve + 1;
            }
            t.end = p;
            pos_ = p;
            return true;
        }
    }
    std::uint64_t line_at(std::size_t p) {  // positions are asked for in increasing order
        if (p < counted_pos_) { counted_pos_ = 0; counted_lines_ = 1; }
        counted_lines_ += static_cast<std::uint64_t>(std::count(data_.begin() + counted_pos_, data_.begin() + p, '\n'));
        counted_pos_ = p;
        return counted_lines_;
    }
    std::size_t pos() const { return pos_; }
    void seek(std::size_t p) { pos_ = p; }
    [[noreturn]] void fail(std::uint64_t line, const std::string& what) const { throw IoError(file_, line, what); }

private:
    static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
    std::size_t skip_to(std::size_t from, std::string_view end) {
        std::size_t q = data_.find(end, from);
        if (q == std::string_view::npos) fail(line_at(from), "unterminated XML comment or declaration");
        return q + end.size();
    }
    std::string file_;
    std::string_view data_;
    std::size_t pos_ = 0;
    std::size_t counted_pos_ = 0;
    std::uint64_t counted_lines_ = 1;
};

// Base64 decoding that tolerates whitespace and padding between separately encoded chunks.
bool base64_decode(std::string_view in, std::string& out) {
    static const auto table = [] {
        std::array<signed char, 256> t{};
        t.fill(-1);
        const char* a = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
        for (int i = 0; i < 64; ++i) t[static_cast<unsigned char>(a[i])] = static_cast<signed char>(i);
        return t;
    }();
    out.clear();
    out.reserve(in.size() / 4 * 3 + 3);
    std::uint32_t acc = 0;
    int n = 0, pad = 0;
    for (char ch : in) {
        if (ch == ' ' || ch == '\n' || ch == '\r' || ch == '\t') continue;
        if (ch == '=') {
            ++pad;
            acc <<= 6;
            ++n;
        } else {
            if (pad) return false;
            int v = table[static_cast<unsigned char>(ch)];
            if (v < 0) return false;
            acc = (acc << 6) | static_cast<std::uint32_t>(v);
            ++n;
        }
        if (n == 4) {
            if (pad > 2) return false;
            out.push_back(static_cast<char>((acc >> 16) & 0xff));
            if (pad < 2) out.push_back(static_cast<char>((acc >> 8) & 0xff));
            if (pad < 1) out.push_back(static_cast<char>(acc & 0xff));
            acc = 0;
            n = 0;
            pad = 0;
        }
    }
    return n == 0;
}

struct VtuType {
    int bytes = 0;
    bool integer = false, is_signed = true;
};
VtuType vtu_type(std::string_view t) {
    if (t == "Float32") return {4, false};
    if (t == "Float64") return {8, false};
    if (t == "Int8") return {1, true};
    if (t == "UInt8") return {1, true, false};
    if (t == "Int16") return {2, true};
    if (t == "UInt16") return {2, true, false};
    if (t == "Int32") return {4, true};
    if (t == "UInt32") return {4, true, false};
    if (t == "Int64") return {8, true};
    if (t == "UInt64") return {8, true, false};
    return {};
}

struct ArrayRef {
    std::string section;  // Points, Cells, CellData, PointData
    std::string name;
    VtuType type;
    std::string format;
    std::uint64_t components = 1;
    std::uint64_t offset = 0;              // appended
    std::size_t content_begin = 0, content_end = 0;  // inline
    std::uint64_t line = 0;
    std::size_t piece = 0;
};

// One <Piece>: its counts and where it starts.
struct PieceInfo {
    std::uint64_t npoints = 0, ncells = 0, line = 0;
};

class VtuReader {
public:
    VtuReader(const std::string& file, std::string_view data, const ReadOptions& opt)
        : file_(file), data_(data), opt_(opt), xml_(file, data) {}

    MeshInput read() {
        if (data_.find_first_not_of(" \t\r\n") == std::string_view::npos) fail(1, "empty file (expected <VTKFile>)");
        XmlTag t;
        bool have_file = false, in_piece = false;
        std::string section;
        std::vector<PieceInfo> pieces;
        std::vector<ArrayRef> refs;
        std::size_t appended_base = std::string_view::npos;
        std::string appended_encoding;
        while (xml_.next(t)) {
            if (!have_file) {
                if (t.name != "VTKFile" || t.closing) fail(t.line, "not a VTU file (expected <VTKFile>, found <" + Scanner::clip(t.name) + ">)");
                have_file = true;
                if (t.attr("type") != "UnstructuredGrid")
                    fail(t.line, "VTK XML type '" + Scanner::clip(t.attr("type")) + "' is not supported (only UnstructuredGrid)");
                auto bo = t.attr("byte_order");
                big_endian_ = bo == "BigEndian";
                if (!bo.empty() && bo != "BigEndian" && bo != "LittleEndian") fail(t.line, "unknown byte_order '" + Scanner::clip(bo) + "'");
                auto ht = t.attr("header_type");
                if (ht.empty() || ht == "UInt32") header_bytes_ = 4;
                else if (ht == "UInt64") header_bytes_ = 8;
                else fail(t.line, "unsupported header_type '" + Scanner::clip(ht) + "'");
                auto comp = t.attr("compressor");
                if (comp == "vtkZLibDataCompressor") zlib_ = true;
                else if (!comp.empty()) fail(t.line, "unsupported compressor '" + Scanner::clip(comp) + "' (only vtkZLibDataCompressor)");
                continue;
            }
            if (t.name == "Piece") {
                if (t.closing) { in_piece = false; continue; }
                in_piece = true;
                pieces.push_back({attr_count(t, "NumberOfPoints"), attr_count(t, "NumberOfCells"), t.line});
                continue;
            }
            if (t.name == "Points" || t.name == "Cells" || t.name == "CellData" || t.name == "PointData" || t.name == "FieldData") {
                if (t.closing) section.clear();
                else if (!t.self_closing) section = std::string(t.name);
                continue;
            }
            if (t.name == "DataArray" && !t.closing) {
                if (section == "FieldData") {  // not needed: skip its content
                    if (!t.self_closing) {
                        std::size_t close = data_.find("</DataArray", t.end);
                        if (close == std::string_view::npos) fail(t.line, "<DataArray> without </DataArray>");
                        xml_.seek(close);
                    }
                    continue;
                }
                ArrayRef r;
                r.section = section;
                r.name = std::string(t.attr("Name"));
                if (r.name.empty()) r.name = section.empty() ? std::string("?") : section;
                r.line = t.line;
                r.piece = pieces.empty() ? 0 : pieces.size() - 1;
                r.type = vtu_type(t.attr("type"));
                if (!r.type.bytes) fail(t.line, "unsupported DataArray type '" + Scanner::clip(t.attr("type")) + "'");
                r.format = std::string(t.attr("format"));
                if (r.format.empty()) r.format = "ascii";
                if (r.format != "ascii" && r.format != "binary" && r.format != "appended")
                    fail(t.line, "unknown DataArray format '" + Scanner::clip(r.format) + "'");
                auto nc = t.attr("NumberOfComponents");
                if (!nc.empty()) r.components = parse_u64(nc, t.line, "NumberOfComponents");
                if (r.components == 0 || r.components > 1000) fail(t.line, "NumberOfComponents out of range");
                if (r.format == "appended") r.offset = parse_u64(t.attr("offset"), t.line, "offset");
                if (!t.self_closing) {
                    r.content_begin = t.end;
                    std::size_t close = data_.find("</DataArray", t.end);
                    if (close == std::string_view::npos) fail(t.line, "<DataArray> without </DataArray>");
                    r.content_end = close;
                    xml_.seek(close);
                }
                if (!in_piece) fail(t.line, "<DataArray> outside <Piece>");
                if (r.section.empty()) fail(t.line, "<DataArray> outside Points, Cells, CellData or PointData");
                refs.push_back(std::move(r));
                continue;
            }
            if (t.name == "AppendedData" && !t.closing) {
                appended_encoding = std::string(t.attr("encoding"));
                std::size_t u = data_.find('_', t.end);
                if (u == std::string_view::npos) fail(t.line, "<AppendedData> without its '_' marker");
                appended_base = u + 1;
                appended_line_ = t.line;
                break;  // raw bytes follow: no more tags to scan
            }
        }
        if (!have_file) fail(1, "not a VTU file (no <VTKFile>)");
        if (pieces.empty()) fail(0, "no <Piece> in the file");

        // Each piece decoded on its own, then appended: its connectivity shifted past the points
        // before it, its arrays after the same arrays of the pieces before it.
        std::vector<double> points;
        std::vector<std::int64_t> conn, offsets{0}, types;
        std::vector<VtkArray> arrays, point_arrays;  // CellData, PointData
        std::uint64_t cells_line = 0;
        std::vector<std::uint64_t> piece_first_point;
        for (std::size_t p = 0; p < pieces.size(); ++p) {
            const PieceInfo& piece = pieces[p];
            const std::uint64_t npoints = piece.npoints, ncells = piece.ncells;
            std::vector<double> pts;
            std::vector<std::int64_t> pconn, poffsets, ptypes;
            std::vector<VtkArray> parrays, ppoint_arrays;
            bool have_points = false;
            std::uint64_t pcells_line = 0, points_line = 0;
            for (const auto& r : refs) {
                if (r.piece != p) continue;
                if (r.format == "appended") {
                    if (appended_base == std::string_view::npos) fail(r.line, "appended DataArray but no <AppendedData>");
                    if (appended_encoding != "raw") fail(appended_line_, "AppendedData encoding '" + Scanner::clip(appended_encoding) + "' is not supported (only raw)");
                }
                if (r.section == "Points") {
                    if (r.components != 3) fail(r.line, "Points must have 3 components");
                    decode(r, appended_base, &pts, nullptr, 3 * npoints);
                    have_points = true;
                    points_line = r.line;
                } else if (r.section == "Cells") {
                    pcells_line = pcells_line ? pcells_line : r.line;
                    if (r.name == "connectivity") decode(r, appended_base, nullptr, &pconn, 4 * ncells);
                    else if (r.name == "offsets") decode(r, appended_base, nullptr, &poffsets, ncells + 1);
                    else if (r.name == "types") decode(r, appended_base, nullptr, &ptypes, ncells);
                    else notes_.push_back("ignored Cells array '" + r.name + "'");
                } else if (r.section == "CellData" || r.section == "PointData") {
                    const bool on_cells = r.section == "CellData";
                    VtkArray a;
                    a.name = r.name;
                    a.components = r.components;
                    a.integer = r.type.integer;
                    a.line = r.line;
                    decode(r, appended_base, &a.values, nullptr, (on_cells ? ncells : npoints) * r.components);
                    (on_cells ? parrays : ppoint_arrays).push_back(std::move(a));
                }
            }
            if (!have_points) fail(piece.line, "no Points DataArray in this <Piece>");
            if (pts.size() != 3 * npoints)
                fail(points_line, "Points hold " + std::to_string(pts.size() / 3) + " points, NumberOfPoints says " + std::to_string(npoints));
            if (ptypes.size() != ncells || poffsets.size() != ncells)
                fail(pcells_line ? pcells_line : piece.line, "Cells: " + std::to_string(ptypes.size()) + " types and " +
                                                                 std::to_string(poffsets.size()) + " offsets for NumberOfCells " + std::to_string(ncells));
            for (std::size_t c = 1; c < poffsets.size(); ++c)
                if (poffsets[c] < poffsets[c - 1]) fail(pcells_line, "Cells offsets decrease at cell " + std::to_string(c));
            if (!poffsets.empty() && (poffsets.front() < 0 || static_cast<std::uint64_t>(poffsets.back()) > pconn.size()))
                fail(pcells_line, "Cells offsets out of range of the connectivity");
            const std::uint64_t first_cell = types.size(), first_point = points.size() / 3;
            for (std::size_t c = 0; c < ncells; ++c)
                for (std::int64_t k = c ? poffsets[c - 1] : 0; k < poffsets[c]; ++k) {
                    std::int64_t& v = pconn[static_cast<std::size_t>(k)];
                    if (v < 0 || static_cast<std::uint64_t>(v) >= npoints)
                        fail(pcells_line, "cell " + std::to_string(first_cell + c) + ": point index " + std::to_string(v) +
                                              " out of range [0, " + std::to_string(npoints) + ")" +
                                              (pieces.size() > 1 ? " of its piece" : ""));
                    v += static_cast<std::int64_t>(first_point);
                }
            const std::int64_t conn_base = static_cast<std::int64_t>(conn.size());
            for (std::int64_t o : poffsets) offsets.push_back(conn_base + o);
            conn.insert(conn.end(), pconn.begin(), pconn.end());
            types.insert(types.end(), ptypes.begin(), ptypes.end());
            piece_first_point.push_back(points.size() / 3);
            points.insert(points.end(), pts.begin(), pts.end());
            append_arrays(p, parrays, arrays, "CellData");
            append_arrays(p, ppoint_arrays, point_arrays, "PointData");
            cells_line = cells_line ? cells_line : pcells_line;
        }
        const std::uint64_t npoints = points.size() / 3;
        b_.reserve_points(npoints);
        for (std::uint64_t i = 0; i < npoints; ++i) {
            for (int k = 0; k < 3; ++k)
                if (!std::isfinite(points[3 * i + k])) fail(0, "non-finite point coordinate (point " + std::to_string(i) + ")");
            b_.add_point(points[3 * i], points[3 * i + 1], points[3 * i + 2]);
        }
        if (pieces.size() > 1) join_pieces(piece_first_point, conn);
        add_vtk_cells(b_, file_, conn, offsets, types, arrays, opt_.region_array, cells_line, notes_);
        add_vtk_fields(b_.mesh, file_, point_arrays, arrays, types, notes_);
        std::string format = "vtu-ascii";
        for (const auto& r : refs) {
            if (r.format == "binary") format = zlib_ ? "vtu-base64-zlib" : "vtu-base64";
            if (r.format == "appended") format = zlib_ ? "vtu-appended-zlib" : "vtu-appended";
        }
        return b_.finish(format, std::move(notes_));
    }

private:
    [[noreturn]] void fail(std::uint64_t line, const std::string& what) const { throw IoError(file_, line, what); }

    // The arrays of piece P after those of the pieces before it: every piece must have the same
    // arrays (names and components), in any order.
    void append_arrays(std::size_t p, std::vector<VtkArray>& piece, std::vector<VtkArray>& all, const char* section) const {
        if (p == 0) {
            all = std::move(piece);
            return;
        }
        if (piece.size() != all.size())
            fail(piece.empty() ? 0 : piece.front().line, std::string(section) + ": piece " + std::to_string(p) + " has " +
                                                            std::to_string(piece.size()) + " arrays, piece 0 has " + std::to_string(all.size()));
        for (VtkArray& a : all) {
            const auto it = std::find_if(piece.begin(), piece.end(), [&](const VtkArray& b) { return b.name == a.name; });
            if (it == piece.end() || it->components != a.components)
                fail(it == piece.end() ? 0 : it->line, std::string(section) + " array '" + a.name + "': missing or of other components in piece " +
                                                           std::to_string(p));
            a.values.insert(a.values.end(), it->values.begin(), it->values.end());
        }
    }

    // Pieces written separately repeat the points on their common boundary: a point of a later
    // piece at exactly the coordinates of a point of an earlier piece is that point (the cells are
    // renumbered onto it and the copy is left unused; its point data is the earlier piece's). Within
    // one piece nothing is merged.
    void join_pieces(const std::vector<std::uint64_t>& first, std::vector<std::int64_t>& conn) {
        const auto& pts = b_.mesh.points;
        const std::uint64_t n = pts.size();
        std::vector<std::uint64_t> piece_of(n);
        for (std::size_t p = 0; p < first.size(); ++p)
            for (std::uint64_t i = first[p]; i < (p + 1 < first.size() ? first[p + 1] : n); ++i) piece_of[i] = p;
        std::vector<std::uint64_t> order(n);
        for (std::uint64_t i = 0; i < n; ++i) order[i] = i;
        auto at = [&](std::uint64_t i) { return pts[MeshVertexId(static_cast<std::uint32_t>(i))]; };
        std::sort(order.begin(), order.end(), [&](std::uint64_t a, std::uint64_t b) {
            return at(a) != at(b) ? at(a) < at(b) : a < b;
        });
        std::vector<std::int64_t> to(n);
        std::uint64_t joined = 0;
        for (std::uint64_t k = 0; k < n; ++k) {
            const std::uint64_t i = order[k];
            to[i] = static_cast<std::int64_t>(i);
            if (k > 0 && at(order[k - 1]) == at(i)) {
                const std::uint64_t j = static_cast<std::uint64_t>(to[order[k - 1]]);  // the earliest copy
                if (piece_of[j] != piece_of[i]) to[i] = static_cast<std::int64_t>(j), ++joined;
            }
        }
        for (std::int64_t& v : conn) v = to[static_cast<std::size_t>(v)];
        if (joined)
            notes_.push_back(std::to_string(first.size()) + " pieces: " + std::to_string(joined) +
                             " points repeated on their common boundaries joined");
    }

    std::uint64_t parse_u64(std::string_view s, std::uint64_t line, const char* what) const {
        std::uint64_t v = 0;
        auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        if (ec != std::errc() || p != s.data() + s.size() || s.empty())
            fail(line, std::string(what) + " '" + Scanner::clip(s) + "' is not a non-negative integer");
        return v;
    }
    std::uint64_t attr_count(const XmlTag& t, const char* key) const {
        auto v = parse_u64(t.attr(key), t.line, key);
        if (v > kMaxTableSize) fail(t.line, std::string(key) + " " + std::to_string(v) + " is more than the file can hold");
        return v;
    }

    std::uint64_t uint_at(const char* p, int bytes) const {
        std::uint64_t u = 0;
        for (int k = 0; k < bytes; ++k) {
            auto byte = static_cast<std::uint64_t>(static_cast<unsigned char>(p[big_endian_ ? k : bytes - 1 - k]));
            u = (u << 8) | byte;
        }
        return u;
    }

    // Binary payload of an array (header stripped, zlib inflated) into bytes.
    void payload(const ArrayRef& r, std::string_view block, std::string& out) const {
        std::size_t hb = static_cast<std::size_t>(header_bytes_);
        if (!zlib_) {
            if (block.size() < hb) fail(r.line, "DataArray '" + r.name + "': truncated binary header");
            std::uint64_t n = uint_at(block.data(), header_bytes_);
            if (n > block.size() - hb)
                fail(r.line, "DataArray '" + r.name + "': header says " + std::to_string(n) + " bytes, only " +
                                 std::to_string(block.size() - hb) + " present");
            out.assign(block.data() + hb, static_cast<std::size_t>(n));
            return;
        }
        if (block.size() < 3 * hb) fail(r.line, "DataArray '" + r.name + "': truncated compression header");
        std::uint64_t nblocks = uint_at(block.data(), header_bytes_);
        std::uint64_t bsize = uint_at(block.data() + hb, header_bytes_);
        std::uint64_t last = uint_at(block.data() + 2 * hb, header_bytes_);
        if (nblocks > (block.size() - 3 * hb) / hb) fail(r.line, "DataArray '" + r.name + "': compression header counts more blocks than the data holds");
        std::size_t p = 3 * hb + static_cast<std::size_t>(nblocks) * hb;
        if (last > bsize) fail(r.line, "DataArray '" + r.name + "': last compressed block larger than the block size");
        std::uint64_t total_packed = 0;  // summed with a bound per step: UInt64 sizes must not wrap
        for (std::uint64_t i = 0; i < nblocks; ++i) {
            std::uint64_t packed = uint_at(block.data() + 3 * hb + i * hb, header_bytes_);
            if (packed > block.size() - p - total_packed)
                fail(r.line, "DataArray '" + r.name + "': compressed blocks run past the data");
            total_packed += packed;
        }
        std::uint64_t total = nblocks == 0 ? 0 : (nblocks - 1) * bsize + (last ? last : bsize);
        if (bsize > (std::uint64_t(1) << 32) || total > 1100 * total_packed + 4096)
            fail(r.line, "DataArray '" + r.name + "': implausible uncompressed size " + std::to_string(total));
        out.resize(static_cast<std::size_t>(total));
        std::size_t o = 0;
        for (std::uint64_t i = 0; i < nblocks; ++i) {
            std::uint64_t packed = uint_at(block.data() + 3 * hb + i * hb, header_bytes_);
            uLongf want = static_cast<uLongf>(i + 1 == nblocks && last ? last : bsize);
            uLongf got = want;
            if (uncompress(reinterpret_cast<Bytef*>(out.data() + o), &got, reinterpret_cast<const Bytef*>(block.data() + p),
                           static_cast<uLong>(packed)) != Z_OK ||
                got != want)
                fail(r.line, "DataArray '" + r.name + "': corrupt zlib block " + std::to_string(i));
            o += static_cast<std::size_t>(want);
            p += static_cast<std::size_t>(packed);
        }
    }

    // `expect`: the values the array should hold (from the piece's counts; 0 when unknown).
    void decode(const ArrayRef& r, std::size_t appended_base, std::vector<double>* reals, std::vector<std::int64_t>* ints,
                std::uint64_t expect = 0) {
        if (r.format == "ascii") {
            Scanner sc(file_, data_.substr(0, r.content_end));
            sc.seek(r.content_begin, r.line);
            // ASCII numbers take 2 bytes at least: the reserve is bounded by the text.
            const std::size_t n = static_cast<std::size_t>(bound_count(expect, r.content_end - r.content_begin, 2));
            if (ints || r.type.integer) {
                std::vector<std::int64_t> local;
                std::vector<std::int64_t>& out = ints ? *ints : local;
                reserve_huge(out, n);
                sc.number_run(r.content_end, out, "an integer");
                if (!ints) reals->assign(local.begin(), local.end());
            } else {
                reserve_huge(*reals, n);
                sc.number_run(r.content_end, *reals, "a number");
            }
            return;
        }
        std::string bytes;
        if (r.format == "binary") {
            std::string raw;
            if (!base64_decode(data_.substr(r.content_begin, r.content_end - r.content_begin), raw))
                fail(r.line, "DataArray '" + r.name + "': invalid base64 data");
            payload(r, raw, bytes);
        } else {
            if (r.offset > data_.size() - appended_base) fail(r.line, "DataArray '" + r.name + "': appended offset beyond the file");
            payload(r, data_.substr(appended_base + static_cast<std::size_t>(r.offset)), bytes);
        }
        std::size_t w = static_cast<std::size_t>(r.type.bytes);
        if (bytes.size() % w) fail(r.line, "DataArray '" + r.name + "': byte count is not a multiple of the value size");
        std::size_t n = bytes.size() / w;
        if (ints) ints->resize(n); else reals->resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            std::uint64_t u = uint_at(bytes.data() + i * w, r.type.bytes);
            double d;
            std::int64_t iv;
            if (!r.type.integer) {
                d = w == 4 ? static_cast<double>(std::bit_cast<float>(static_cast<std::uint32_t>(u))) : std::bit_cast<double>(u);
                iv = std::isfinite(d) && std::abs(d) < 9e18 ? static_cast<std::int64_t>(d) : -1;
            } else {
                if (r.type.is_signed && w < 8 && (u >> (8 * w - 1))) u |= ~((std::uint64_t(1) << (8 * w)) - 1);
                iv = static_cast<std::int64_t>(u);
                d = static_cast<double>(iv);
            }
            if (ints) (*ints)[i] = iv; else (*reals)[i] = d;
        }
    }

    std::string file_;
    std::string_view data_;
    const ReadOptions& opt_;
    XmlScanner xml_;
    bool big_endian_ = false, zlib_ = false;
    int header_bytes_ = 4;
    std::uint64_t appended_line_ = 0;
    VolumeBuilder b_;
    std::vector<std::string> notes_;
};

}  // namespace

MeshInput read_vtu(const std::string& file, std::string_view data, const ReadOptions& options) {
    return VtuReader(file, data, options).read();
}

}  // namespace meshbrep::io
