// PLY reader (polygon model, paper §2): ascii, binary_little_endian, binary_big_endian 1.0; vertex
// x/y/z of any numeric type, faces from the `vertex_indices`/`vertex_index` list, an integer face
// property tag/region/material/label/face_tag as polygon tag; other elements and properties
// (lists too) skipped. Every count is bounded by the bytes left before allocating. O(bytes).
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "util/huge_pages.hpp"
#include "io/read/readers.hpp"
#include "io/read/scanner.hpp"
#include "meshbrep/errors.hpp"

namespace meshbrep::io {

namespace {

enum class Type : std::uint8_t { i8, u8, i16, u16, i32, u32, f32, f64 };

bool type_from_name(std::string_view s, Type& t) {
    static const std::pair<const char*, Type> names[] = {
        {"char", Type::i8},    {"int8", Type::i8},     {"uchar", Type::u8},  {"uint8", Type::u8},
        {"short", Type::i16},  {"int16", Type::i16},   {"ushort", Type::u16}, {"uint16", Type::u16},
        {"int", Type::i32},    {"int32", Type::i32},   {"uint", Type::u32},  {"uint32", Type::u32},
        {"float", Type::f32},  {"float32", Type::f32}, {"double", Type::f64}, {"float64", Type::f64}};
    for (const auto& [n, ty] : names)
        if (s == n) {
            t = ty;
            return true;
        }
    return false;
}

std::size_t size_of(Type t) {
    switch (t) {
        case Type::i8: case Type::u8: return 1;
        case Type::i16: case Type::u16: return 2;
        case Type::i32: case Type::u32: case Type::f32: return 4;
        case Type::f64: return 8;
    }
    return 1;
}

bool is_integer(Type t) { return t != Type::f32 && t != Type::f64; }

enum class Role : std::uint8_t { none, x, y, z, indices, tag };

struct Property {
    std::string name;
    Type type = Type::f32;
    bool list = false;
    Type count_type = Type::u8;
    Role role = Role::none;
};

struct Element {
    std::string name;
    std::uint64_t count = 0;
    std::uint64_t line = 0;  // header line, for errors
    std::vector<Property> props;
};

enum class Encoding { ascii, le, be };

// Reads one value of type T as double (coordinates) or int64 (counts, indices, tags).
class ValueReader {
public:
    ValueReader(Scanner& sc, BinaryCursor& bc, Encoding enc) : sc_(sc), bc_(bc), enc_(enc) {}

    double real(Type t, std::string_view what) {
        if (enc_ == Encoding::ascii) {
            if (is_integer(t)) return static_cast<double>(sc_.integer(what));
            return sc_.real(what);
        }
        bool be = enc_ == Encoding::be;
        double v = 0;
        switch (t) {
            case Type::f32: v = bc_.read<float>(be); break;
            case Type::f64: v = bc_.read<double>(be); break;
            default: return static_cast<double>(integer(t, what));
        }
        if (!std::isfinite(v)) throw IoError(bc_.file(), 0, "non-finite " + std::string(what) + " at byte " + std::to_string(bc_.pos() - size_of(t)));
        return v;
    }
    std::int64_t integer(Type t, std::string_view what) {
        if (enc_ == Encoding::ascii) {
            if (!is_integer(t)) {  // a float-typed integer field: accept integral values only
                double d = sc_.real(what);
                if (d != std::floor(d) || std::abs(d) > 9e15) sc_.fail(std::string(what) + " is not an integer");
                return static_cast<std::int64_t>(d);
            }
            return sc_.integer(what);
        }
        bool be = enc_ == Encoding::be;
        switch (t) {
            case Type::i8: return bc_.read<std::int8_t>(be);
            case Type::u8: return bc_.read<std::uint8_t>(be);
            case Type::i16: return bc_.read<std::int16_t>(be);
            case Type::u16: return bc_.read<std::uint16_t>(be);
            case Type::i32: return bc_.read<std::int32_t>(be);
            case Type::u32: return bc_.read<std::uint32_t>(be);
            case Type::f32: case Type::f64: {
                double d = t == Type::f32 ? bc_.read<float>(be) : bc_.read<double>(be);
                if (!(d == std::floor(d)) || std::abs(d) > 9e15)
                    throw IoError(bc_.file(), 0, std::string(what) + " is not an integer at byte " + std::to_string(bc_.pos()));
                return static_cast<std::int64_t>(d);
            }
        }
        return 0;
    }
    // Skips one value (ascii: one token, still checked to be a number).
    void skip(Type t) {
        if (enc_ == Encoding::ascii) {
            auto tok = sc_.require_token("a property value");
            if (is_integer(t)) sc_.parse_integer(tok, "an integer property value");
            else sc_.parse_real(tok, "a property value");
        } else {
            bc_.skip(size_of(t));
        }
    }
    // A list count, bounded by what the remaining bytes can hold (each item >= item_bytes).
    std::uint64_t list_count(const Property& p) {
        std::int64_t n = integer(p.count_type, "a list count");
        std::uint64_t per_item = enc_ == Encoding::ascii ? 2 : size_of(p.type);
        std::uint64_t left = enc_ == Encoding::ascii ? sc_.remaining() + 1 : bc_.remaining();
        if (n < 0 || static_cast<std::uint64_t>(n) > left / per_item)
            fail("list '" + p.name + "' declares " + std::to_string(n) + " items, more than the " +
                 std::to_string(left) + " remaining bytes can hold");
        return static_cast<std::uint64_t>(n);
    }
    [[noreturn]] void fail(const std::string& what) {
        if (enc_ == Encoding::ascii) sc_.fail(what);
        throw IoError(bc_.file(), 0, what + " (at byte " + std::to_string(bc_.pos()) + ")");
    }

private:
    Scanner& sc_;
    BinaryCursor& bc_;
    Encoding enc_;
};

std::string encoding_name(Encoding e) {
    return e == Encoding::ascii ? "ply-ascii" : e == Encoding::le ? "ply-binary-le" : "ply-binary-be";
}

struct Header {
    Encoding enc = Encoding::ascii;
    std::vector<Element> elements;
};

// "format ENCODING VERSION" (the rest of the line in ls).
Encoding format_line(Scanner& ls) {
    auto f = ls.require_token("the format");
    auto v = ls.require_token("the format version");
    Encoding enc = Encoding::ascii;
    if (f == "ascii") enc = Encoding::ascii;
    else if (f == "binary_little_endian") enc = Encoding::le;
    else if (f == "binary_big_endian") enc = Encoding::be;
    else ls.fail("unsupported PLY format '" + Scanner::clip(f) + "'");
    if (v != "1.0" && v != "1") ls.fail("unsupported PLY version '" + Scanner::clip(v) + "' (1.0 expected)");
    return enc;
}

// "element NAME COUNT" (the rest of the line in ls).
Element element_line(Scanner& ls, std::uint64_t line) {
    Element e;
    e.name = std::string(ls.require_token("the element name"));
    std::int64_t n = ls.integer("the element count");
    if (n < 0) ls.fail("negative element count " + std::to_string(n));
    e.count = static_cast<std::uint64_t>(n);
    e.line = line;
    return e;
}

// "property TYPE NAME" or "property list COUNT_TYPE ITEM_TYPE NAME" (the rest of the line in ls).
Property property_line(Scanner& ls) {
    Property p;
    auto t = ls.require_token("the property type");
    if (t == "list") {
        p.list = true;
        auto ct = ls.require_token("the list count type");
        if (!type_from_name(ct, p.count_type)) ls.fail("unknown PLY type '" + Scanner::clip(ct) + "'");
        if (!is_integer(p.count_type)) ls.fail("list count type '" + Scanner::clip(ct) + "' is not an integer type");
        t = ls.require_token("the list item type");
    }
    if (!type_from_name(t, p.type)) ls.fail("unknown PLY type '" + Scanner::clip(t) + "'");
    p.name = std::string(ls.require_token("the property name"));
    return p;
}

// The header lines after "ply" up to "end_header", each read by a scanner of its own that reports
// its line; sc is left at the first byte of the body.
Header read_header(Scanner& sc) {
    Header h;
    bool have_format = false, ended = false;
    while (!ended) {
        if (sc.pos() >= sc.text().size()) sc.fail("unexpected end of file in the PLY header (no 'end_header')");
        std::uint64_t line = sc.line();
        std::string_view l = sc.rest_of_line();
        Scanner ls(sc.file(), l);
        ls.seek(0, line);
        std::string_view kw = ls.token();
        if (kw.empty() || kw == "comment" || kw == "obj_info") continue;
        if (kw == "format") {
            h.enc = format_line(ls);
            have_format = true;
        } else if (kw == "element") {
            h.elements.push_back(element_line(ls, line));
        } else if (kw == "property") {
            if (h.elements.empty()) ls.fail("'property' before any 'element'");
            h.elements.back().props.push_back(property_line(ls));
        } else if (kw == "end_header") {
            ended = true;
        } else {
            ls.fail("unknown PLY header line '" + Scanner::clip(kw) + "'");
        }
    }
    if (!have_format) sc.fail("PLY header without a 'format' line");
    return h;
}

// The elements the mesh is read from (the first 'vertex' and the first 'face').
struct Roles {
    Element* vertex = nullptr;
    Element* face = nullptr;
    bool has_tag = false;  // the face element has a tag property
};

void assign_vertex_roles(const Scanner& sc, Element& vertex) {
    int xyz = 0;
    for (auto& p : vertex.props) {
        if (p.list) continue;
        if (p.name == "x") p.role = Role::x, xyz |= 1;
        if (p.name == "y") p.role = Role::y, xyz |= 2;
        if (p.name == "z") p.role = Role::z, xyz |= 4;
    }
    if (xyz != 7) sc.fail_at(vertex.line, "PLY vertex element without x, y and z properties");
}

// The index list (required) and the tag (optional: the first integer property of a tag name);
// true when there is a tag.
bool assign_face_roles(const Scanner& sc, Element& face) {
    bool has_tag = false, has_list = false;
    for (auto& p : face.props) {
        if (p.list && !has_list && (p.name == "vertex_indices" || p.name == "vertex_index")) {
            if (!is_integer(p.type)) sc.fail_at(face.line, "face list '" + p.name + "' of a non-integer type");
            p.role = Role::indices, has_list = true;
        } else if (!p.list && !has_tag && is_integer(p.type) &&
                   (p.name == "tag" || p.name == "region" || p.name == "material" || p.name == "label" ||
                    p.name == "face_tag")) {
            p.role = Role::tag, has_tag = true;
        }
    }
    if (!has_list) sc.fail_at(face.line, "PLY face element without a 'vertex_indices' list");
    return has_tag;
}

// Roles: vertex x/y/z, face index list and tag.
Roles assign_roles(const Scanner& sc, std::vector<Element>& elements) {
    Roles r;
    for (auto& e : elements) {
        if (e.name == "vertex" && !r.vertex) r.vertex = &e;
        if (e.name == "face" && !r.face) r.face = &e;
    }
    if (!r.vertex) sc.fail("PLY without a 'vertex' element");
    assign_vertex_roles(sc, *r.vertex);
    if (r.face) r.has_tag = assign_face_roles(sc, *r.face);
    if (!r.face || r.face->count == 0) sc.fail("PLY without any face");
    return r;
}

// Bound every element count by the bytes left (ascii: >= 2 bytes per value, binary: fixed sizes).
void check_counts(const Scanner& sc, const std::vector<Element>& elements, const Element& vertex, Encoding enc,
                  std::uint64_t body_bytes) {
    // (ascii: +1 as the last value may end the file without a separator)
    std::uint64_t left = body_bytes + (enc == Encoding::ascii), need = 0;
    for (const auto& e : elements) {
        std::uint64_t per = 0;
        for (const auto& p : e.props) per += enc == Encoding::ascii ? 2 : size_of(p.list ? p.count_type : p.type);
        if (per == 0) continue;
        if (e.count > left / per || need + e.count * per > left)
            sc.fail_at(e.line, "element '" + Scanner::clip(e.name) + "' declares " + std::to_string(e.count) +
                                   " items, more than the " + std::to_string(left) +
                                   " bytes after the header can hold (truncated file or wrong count)");
        need += e.count * per;
    }
    if (vertex.count >= std::numeric_limits<std::uint32_t>::max())
        sc.fail_at(vertex.line, "too many vertices for 32-bit ids");
}

// The vertex element's items: x, y and z into the soup's points, the other properties skipped.
void read_vertices(ValueReader& rd, const Element& e, PolygonSoup& soup) {
    auto& pts = soup.points.raw();
    reserve_huge(pts, e.count);
    pts.resize(e.count);
    for (std::uint64_t i = 0; i < e.count; ++i)
        for (const auto& p : e.props) {
            if (p.list) {
                std::uint64_t n = rd.list_count(p);
                for (std::uint64_t k = 0; k < n; ++k) rd.skip(p.type);
            } else if (p.role == Role::none) {
                rd.skip(p.type);
            } else {
                pts[i][static_cast<int>(p.role) - static_cast<int>(Role::x)] = rd.real(p.type, "vertex coordinate");
            }
        }
}

struct FaceCounts {
    std::uint64_t triangles = 0, quads = 0;
};

// The face element's items: each index list a polygon of the soup (its indices checked against
// the vertex count), with the tag property as its tag; the other properties skipped.
FaceCounts read_faces(ValueReader& rd, const Element& e, std::uint64_t num_vertices, bool has_tag, PolygonSoup& soup) {
    reserve_huge(soup.polygons.offsets(), e.count + 1);
    reserve_huge(soup.polygons.items(), 3 * e.count);
    if (has_tag) reserve_huge(soup.polygon_tag.raw(), e.count);
    std::uint64_t triangles = 0, quads = 0;
    for (std::uint64_t f = 0; f < e.count; ++f) {
        Tag tag = kNoTag;
        for (const auto& p : e.props) {
            if (p.role == Role::indices) {
                std::uint64_t n = rd.list_count(p);
                if (n < 3) rd.fail("face " + std::to_string(f) + " with " + std::to_string(n) + " vertices (at least 3 needed)");
                for (std::uint64_t k = 0; k < n; ++k) {
                    std::int64_t v = rd.integer(p.type, "a vertex index");
                    if (v < 0 || static_cast<std::uint64_t>(v) >= num_vertices)
                        rd.fail("face " + std::to_string(f) + ": vertex index " + std::to_string(v) +
                                " out of range [0, " + std::to_string(num_vertices) + ")");
                    soup.polygons.push_item(MeshVertexId(static_cast<std::uint32_t>(v)));
                }
                triangles += n == 3;
                quads += n == 4;
            } else if (p.role == Role::tag) {
                std::int64_t t = rd.integer(p.type, "a face tag");
                if (t <= kNoTag || t > std::numeric_limits<Tag>::max())
                    rd.fail("face tag " + std::to_string(t) + " out of the 32-bit range");
                tag = static_cast<Tag>(t);
            } else if (p.list) {
                std::uint64_t n = rd.list_count(p);
                for (std::uint64_t k = 0; k < n; ++k) rd.skip(p.type);
            } else {
                rd.skip(p.type);
            }
        }
        soup.polygons.close_row();
        if (has_tag) soup.polygon_tag.push_back(tag);
    }
    return {triangles, quads};
}

// An element the mesh does not use: its items skipped (still checked in ascii), noted unless empty.
void skip_element(ValueReader& rd, const Element& e, std::vector<std::string>& notes) {
    if (e.props.empty() || e.count == 0) return;
    notes.push_back("element '" + Scanner::clip(e.name) + "' (" + std::to_string(e.count) + ") skipped");
    for (std::uint64_t i = 0; i < e.count; ++i)
        for (const auto& p : e.props) {
            if (p.list) {
                std::uint64_t n = rd.list_count(p);
                for (std::uint64_t k = 0; k < n; ++k) rd.skip(p.type);
            } else {
                rd.skip(p.type);
            }
        }
}

// The format, the element counts as read, and notes on the properties ignored or kept and on
// bytes after the last element.
void describe(ReadReport& report, Encoding enc, const Roles& r, const FaceCounts& faces, const BinaryCursor& bc) {
    const Element* vertex = r.vertex;
    const Element* face = r.face;
    report.format = encoding_name(enc);
    report.elements["vertex"] = vertex->count;
    if (faces.triangles) report.elements["triangle"] = faces.triangles;
    if (faces.quads) report.elements["quad"] = faces.quads;
    if (face->count - faces.triangles - faces.quads) report.elements["polygon"] = face->count - faces.triangles - faces.quads;
    for (const auto& p : vertex->props)
        if (p.role == Role::none) report.notes.push_back("vertex property '" + Scanner::clip(p.name) + "' ignored");
    for (const auto& p : face->props)
        if (p.role == Role::none) report.notes.push_back("face property '" + Scanner::clip(p.name) + "' ignored");
    if (r.has_tag) {
        for (const auto& p : face->props)
            if (p.role == Role::tag) report.notes.push_back("face property '" + p.name + "' kept as surface tag");
    }
    if (enc != Encoding::ascii && bc.remaining())
        report.notes.push_back(std::to_string(bc.remaining()) + " bytes after the last element ignored");
}

}  // namespace

MeshInput read_ply(const std::string& file, std::string_view data, const ReadOptions&) {
    if (data.empty()) throw IoError(file, 0, "empty file");
    Scanner sc(file, data);
    std::string_view magic = sc.rest_of_line();
    if (magic != "ply") sc.fail_at(1, "not a PLY file (first line must be 'ply')");
    Header h = read_header(sc);
    const std::size_t body = sc.pos();
    const Roles r = assign_roles(sc, h.elements);
    check_counts(sc, h.elements, *r.vertex, h.enc, data.size() - body);

    PolygonSoup soup;
    MeshInput in;
    BinaryCursor bc(file, data, body);
    ValueReader rd(sc, bc, h.enc);
    FaceCounts faces;
    for (const auto& e : h.elements) {
        if (&e == r.vertex) read_vertices(rd, e, soup);
        else if (&e == r.face) faces = read_faces(rd, e, r.vertex->count, r.has_tag, soup);
        else skip_element(rd, e, in.report.notes);
    }
    describe(in.report, h.enc, r, faces, bc);
    in.mesh = std::move(soup);
    return in;
}

}  // namespace meshbrep::io
