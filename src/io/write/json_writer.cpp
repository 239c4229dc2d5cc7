// Writes the BRep JSON of DESIGN.md by hand into a buffer flushed in blocks: numbers by
// std::to_chars (shortest representation that reads back to the same double). O(size of the BRep).
#include <charconv>
#include <cmath>
#include <fstream>
#include <span>
#include <string>
#include <type_traits>

#include "meshbrep/errors.hpp"
#include "meshbrep/json.hpp"

namespace meshbrep {

namespace {

class Writer {
public:
    explicit Writer(std::ostream& out) : out_(out) { buf_.reserve(kBlock + 256); }
    ~Writer() { flush(); }
    Writer& raw(std::string_view s) {
        buf_.append(s);
        if (buf_.size() > kBlock) flush();
        return *this;
    }
    Writer& num(double v) {
        if (!std::isfinite(v)) return raw("null");
        char tmp[32];
        auto r = std::to_chars(tmp, tmp + sizeof tmp, v);
        return raw({tmp, static_cast<std::size_t>(r.ptr - tmp)});
    }
    Writer& num(std::uint64_t v) {
        char tmp[24];
        auto r = std::to_chars(tmp, tmp + sizeof tmp, v);
        return raw({tmp, static_cast<std::size_t>(r.ptr - tmp)});
    }
    Writer& snum(long long v) {
        char tmp[24];
        auto r = std::to_chars(tmp, tmp + sizeof tmp, v);
        return raw({tmp, static_cast<std::size_t>(r.ptr - tmp)});
    }
    template <class I>
    Writer& id(I i) { return i.valid() ? num(std::uint64_t{i.value}) : raw("null"); }
    Writer& tag(Tag t) { return t == kNoTag ? raw("null") : snum(t); }
    Writer& boolean(bool b) { return raw(b ? "true" : "false"); }
    Writer& str(std::string_view s) {
        raw("\"");
        for (char c : s) {
            if (c == '"' || c == '\\') buf_.push_back('\\'), buf_.push_back(c);
            else if (static_cast<unsigned char>(c) < 0x20) {
                char tmp[8];
                std::snprintf(tmp, sizeof tmp, "\\u%04x", c);
                buf_.append(tmp);
            } else buf_.push_back(c);
        }
        return raw("\"");
    }
    template <class Range>
    Writer& ids(const Range& r) {
        raw("[");
        bool first = true;
        for (auto i : r) {
            if (!first) raw(",");
            first = false;
            id(i);
        }
        return raw("]");
    }
    void flush() {
        out_.write(buf_.data(), static_cast<std::streamsize>(buf_.size()));
        buf_.clear();
    }

private:
    static constexpr std::size_t kBlock = 1 << 20;
    std::ostream& out_;
    std::string buf_;
};

// [{"edge"|"face": id, "orientation": "same"|"reversed"}, ...] for TEUs and TFUs.
template <class Use>
Writer& uses(Writer& w, std::span<const Use> row, const char* what) {
    w.raw("[");
    for (std::size_t i = 0; i < row.size(); ++i) {
        w.raw(i ? ",{\"" : "{\"").raw(what).raw("\":");
        if constexpr (std::is_same_v<Use, EdgeUse>) w.id(row[i].edge); else w.id(row[i].face);
        w.raw(row[i].reversed ? ",\"orientation\":\"reversed\"}" : ",\"orientation\":\"same\"}");
    }
    return w.raw("]");
}

}  // namespace

void write_brep_json(std::ostream& out, const Brep& b, const JsonOptions& options) {
    Writer w(out);
    const Summary sm = summary(b);
    w.raw("{\"schema_version\":1,\"options\":{\"crease_deg\":").num(options.crease_deg);
    w.raw(",\"corner_deg\":").num(options.corner_deg);
    if (options.triangle_polygon) w.raw(",\"order\":").str(order_name(options.order));
    if (!options.features.empty() && options.features != "angles") w.raw(",\"features\":").str(options.features);
    w.raw("},\n");
    w.raw("\"summary\":{\"tv\":").num(std::uint64_t{sm.tv}).raw(",\"te\":").num(std::uint64_t{sm.te});
    w.raw(",\"tl\":").num(std::uint64_t{sm.tl}).raw(",\"tf\":").num(std::uint64_t{sm.tf});
    w.raw(",\"ts\":").num(std::uint64_t{sm.ts}).raw(",\"tr\":").num(std::uint64_t{sm.tr}).raw("},\n");
    w.raw("\"orientable\":").boolean(b.orientable).raw(",\n\"notes\":[");
    for (std::size_t i = 0; i < options.notes.size(); ++i) (i ? w.raw(",") : w).str(options.notes[i]);
    w.raw("],\n");

    w.raw("\"mesh\":{\"vertices\":[");
    for (std::size_t i = 0; i < b.mesh.points.size(); ++i) {
        const Point& p = b.mesh.points.raw()[i];
        w.raw(i ? ",\n[" : "\n[").num(p[0]).raw(",").num(p[1]).raw(",").num(p[2]).raw("]");
    }
    w.raw("],\n\"triangles\":[");
    for (std::size_t i = 0; i < b.mesh.triangles.size(); ++i) {
        const auto& t = b.mesh.triangles.raw()[i];
        w.raw(i ? ",\n[" : "\n[").id(t[0]).raw(",").id(t[1]).raw(",").id(t[2]).raw("]");
    }
    w.raw("],\n\"triangle_face\":").ids(b.mesh_face_face);
    if (options.triangle_polygon) w.raw(",\n\"triangle_polygon\":").ids(*options.triangle_polygon);
    w.raw("},\n");

    w.raw("\"vertices\":[");
    for (std::size_t i = 0; i < b.num_vertices(); ++i)
        w.raw(i ? ",\n{\"mesh_vertex\":" : "\n{\"mesh_vertex\":").id(b.vertex_mesh_vertex.raw()[i]).raw("}");
    w.raw("],\n\"edges\":[");
    for (std::uint32_t i = 0; i < b.num_edges(); ++i) {
        const auto ends = b.edge_ends[EdgeId(i)];
        w.raw(i ? ",\n{\"vertices\":[" : "\n{\"vertices\":[").id(ends[0]).raw(",").id(ends[1]);
        w.raw("],\"closed\":").boolean(ends[0] == ends[1]).raw(",\"mesh_vertices\":").ids(b.edge_chain[EdgeId(i)]).raw("}");
    }
    w.raw("],\n\"loops\":[");
    for (std::uint32_t i = 0; i < b.num_loops(); ++i) {
        w.raw(i ? ",\n{\"face\":" : "\n{\"face\":").id(b.loop_face[LoopId(i)]).raw(",\"uses\":");
        uses(w, b.loop_uses[LoopId(i)], "edge").raw("}");
    }
    w.raw("],\n\"faces\":[");
    for (std::uint32_t i = 0; i < b.num_faces(); ++i) {
        const FaceId f(i);
        w.raw(i ? ",\n{\"loops\":" : "\n{\"loops\":").ids(b.face_loops[f]);
        w.raw(",\"front_region\":").id(b.face_regions[f].front).raw(",\"back_region\":").id(b.face_regions[f].back);
        w.raw(",\"surface_tag\":").tag(i < b.face_surface_tag.size() ? b.face_surface_tag[f] : kNoTag);
        w.raw(",\"triangles\":").num(std::uint64_t{b.face_mesh_faces.row_size(f)}).raw("}");
    }
    w.raw("],\n\"shells\":[");
    for (std::uint32_t i = 0; i < b.num_shells(); ++i) {
        const ShellId s(i);
        const ShellCheck c = i < b.shell_checks.size() ? b.shell_checks[s] : ShellCheck{};
        w.raw(i ? ",\n{\"region\":" : "\n{\"region\":").id(b.shell_region[s]);
        w.raw(",\"closed\":").boolean(c.closed).raw(",\"orientable\":").boolean(c.orientable);
        w.raw(",\"components\":").snum(c.components).raw(",\"euler\":").snum(c.euler);
        w.raw(",\"boundary_loops\":").snum(c.boundary_loops).raw(",\"genus\":");
        if (c.genus) w.snum(*c.genus); else w.raw("null");
        w.raw(",\"uses\":");
        uses(w, b.shell_uses[s], "face").raw("}");
    }
    w.raw("],\n\"regions\":[");
    for (std::uint32_t i = 0; i < b.num_regions(); ++i) {
        const RegionId r(i);
        w.raw(i ? ",\n{\"tag\":" : "\n{\"tag\":").tag(b.region_tag[r]).raw(",\"shells\":").ids(b.region_shells[r]);
        w.raw(",\"volume\":").num(i < b.region_volume.size() ? b.region_volume[r] : NAN).raw("}");
    }
    w.raw("]}\n");
}

void write_brep_json(const std::string& path, const Brep& brep, const JsonOptions& options) {
    std::ofstream out(path, std::ios::binary);
    if (!out) throw IoError(path, 0, "cannot open for writing");
    write_brep_json(out, brep, options);
    out.flush();
    if (!out) throw IoError(path, 0, "write failed");
}

}  // namespace meshbrep
