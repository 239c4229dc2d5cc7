// Medit binary `.meshb` reader (the GMF format of libMeshb): a word 1 (the byte order), the version,
// then keywords, each its code (4 bytes), the position of the next keyword, and its data. Version
// 1: 4-byte reals, ints and positions; 2: 8-byte reals; 3: 8-byte positions; 4: 8-byte ints and
// counts too. Dimension's value is 4 bytes in every version (as libMeshb and meshio write it). The
// blocks of medit_blocks.hpp are read, Vertices with their coordinates (refs dropped), any other
// keyword is skipped by its position and noted. O(file size).
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <string>

#include "io/cell_kinds.hpp"
#include "io/read/medit_blocks.hpp"
#include "io/read/readers.hpp"
#include "meshbrep/errors.hpp"

namespace meshbrep::io {

namespace {

constexpr int kDimension = 3, kVertices = 4, kEnd = 54;

class MeshbReader {
public:
    MeshbReader(const std::string& file, std::string_view data) : file_(file), data_(data) {}

    MeshInput read() {
        if (data_.size() < 8) fail(0, "not a Medit binary mesh (" + std::to_string(data_.size()) + " bytes, expected a header of 8)");
        const std::uint32_t code = u32(0);
        if (code == 0x01000000u) swap_ = true;
        else if (code != 1) fail(0, "not a Medit binary mesh (first word " + std::to_string(code) + ", expected 1)");
        version_ = static_cast<int>(u32(4));
        if (version_ < 1 || version_ > 4) fail(4, "unsupported Medit binary version " + std::to_string(version_) + " (1 to 4)");
        std::map<int, std::uint64_t> skipped;
        std::uint64_t pos = 8, last_next = 8;
        bool have_vertices = false;
        while (pos < data_.size()) {
            const std::uint64_t at = pos;
            const int kw = static_cast<int>(u32(pos));
            pos += 4;
            const std::uint64_t next = position(pos);
            if (next != 0 && (next <= last_next || next > data_.size()))
                fail(at, "keyword " + std::to_string(kw) + ": the next keyword's position " + std::to_string(next) +
                             " is outside (" + std::to_string(last_next) + ", " + std::to_string(data_.size()) + "]");
            if (kw == kEnd) break;
            if (kw == kDimension) {
                dim_ = static_cast<int>(u32(pos));
                if (dim_ != 2 && dim_ != 3) fail(pos, "Medit dimension " + std::to_string(dim_) + " (2 or 3)");
            } else if (kw == kVertices) {
                if (have_vertices) fail(at, "second Vertices block");
                have_vertices = true;
                vertices(pos);
            } else if (const MeditBlock* blk = block(kw)) {
                if (!have_vertices) fail(at, std::string(blk->keyword) + " before Vertices");
                elements(*blk, pos);
            } else {
                skipped[kw]++;
            }
            if (next == 0) break;
            last_next = next;
            pos = next;
        }
        if (!have_vertices) fail(0, "no Vertices block");
        std::vector<std::string> notes;
        for (const auto& [kw, n] : skipped)
            notes.push_back("skipped Medit keyword code " + std::to_string(kw) + (n > 1 ? " (" + std::to_string(n) + "x)" : ""));
        return b_.finish("medit-binary-v" + std::to_string(version_), std::move(notes));
    }

private:
    [[noreturn]] void fail(std::uint64_t byte, const std::string& what) const {
        throw IoError(file_, 0, "byte " + std::to_string(byte) + ": " + what);
    }
    void need(std::uint64_t pos, std::uint64_t bytes, const char* what) const {
        if (pos > data_.size() || bytes > data_.size() - pos)
            fail(pos, std::string(what) + ": " + std::to_string(bytes) + " bytes do not fit the remaining " +
                          std::to_string(pos > data_.size() ? 0 : data_.size() - pos));
    }
    std::uint32_t u32(std::uint64_t pos) const {
        need(pos, 4, "a 4-byte word");
        std::uint32_t v;
        std::memcpy(&v, data_.data() + pos, 4);
        return swap_ ? __builtin_bswap32(v) : v;
    }
    std::uint64_t u64(std::uint64_t pos) const {
        need(pos, 8, "an 8-byte word");
        std::uint64_t v;
        std::memcpy(&v, data_.data() + pos, 8);
        return swap_ ? __builtin_bswap64(v) : v;
    }
    int int_bytes() const { return version_ == 4 ? 8 : 4; }
    int real_bytes() const { return version_ == 1 ? 4 : 8; }
    std::uint64_t position(std::uint64_t& pos) const {
        const std::uint64_t v = version_ >= 3 ? u64(pos) : u32(pos);
        pos += version_ >= 3 ? 8 : 4;
        return v;
    }
    std::int64_t integer(std::uint64_t& pos) const {
        const std::int64_t v = version_ == 4 ? static_cast<std::int64_t>(u64(pos)) : static_cast<std::int32_t>(u32(pos));
        pos += static_cast<std::uint64_t>(int_bytes());
        return v;
    }
    double real(std::uint64_t& pos) const {
        const double v = version_ == 1 ? double(std::bit_cast<float>(u32(pos))) : std::bit_cast<double>(u64(pos));
        pos += static_cast<std::uint64_t>(real_bytes());
        return v;
    }
    // The row count of a block whose rows take ROW bytes each, checked against the file's size.
    std::uint64_t rows(std::uint64_t& pos, std::uint64_t row, const char* what) const {
        const std::uint64_t at = pos;
        const std::int64_t n = integer(pos);
        if (n < 0 || static_cast<std::uint64_t>(n) > kMaxTableSize)
            fail(at, std::string("number of ") + what + " " + std::to_string(n) + " out of range");
        need(pos, static_cast<std::uint64_t>(n) * row, what);
        return static_cast<std::uint64_t>(n);
    }
    static const MeditBlock* block(int code) {
        for (const auto& k : kMeditBlocks)
            if (k.code == code) return &k;
        return nullptr;
    }

    void vertices(std::uint64_t pos) {
        const std::uint64_t n = rows(pos, std::uint64_t(dim_) * real_bytes() + int_bytes(), "Vertices");
        nverts_ = n;
        b_.reserve_points(n);
        for (std::uint64_t i = 0; i < n; ++i) {
            const std::uint64_t at = pos;
            double x[3] = {0, 0, 0};
            for (int k = 0; k < dim_; ++k) x[k] = real(pos);
            integer(pos);  // the vertex ref
            for (double c : x)
                if (!std::isfinite(c)) fail(at, "vertex " + std::to_string(i + 1) + ": a non-finite coordinate");
            b_.add_point(x[0], x[1], x[2]);
        }
    }

    void elements(const MeditBlock& blk, std::uint64_t pos) {
        const ElementKind& k = blk.kind;
        const std::uint64_t n = rows(pos, std::uint64_t(k.nodes + 1) * int_bytes(), blk.keyword);
        if (k.cls == ElementClass::cell) b_.reserve_cells(n, k.corners);
        std::uint32_t nodes[27];
        for (std::uint64_t e = 0; e < n; ++e) {
            const std::uint64_t at = pos;
            for (int j = 0; j < k.nodes; ++j) {
                const std::int64_t v = integer(pos);
                if (v < 1 || static_cast<std::uint64_t>(v) > nverts_)
                    fail(at, std::string(blk.keyword) + " " + std::to_string(e + 1) + ": vertex index " + std::to_string(v) +
                                 " out of range [1, " + std::to_string(nverts_) + "]");
                if (j < k.corners) nodes[j] = static_cast<std::uint32_t>(v - 1);
            }
            const std::int64_t ref = integer(pos);
            if (ref <= std::numeric_limits<Tag>::min() || ref > std::numeric_limits<Tag>::max())
                fail(at, std::string(blk.keyword) + " " + std::to_string(e + 1) + ": ref " + std::to_string(ref) + " out of range");
            b_.add(k, nodes, static_cast<Tag>(ref));
        }
    }

    std::string file_;
    std::string_view data_;
    bool swap_ = false;
    int version_ = 0, dim_ = 3;
    std::uint64_t nverts_ = 0;
    VolumeBuilder b_;
};

}  // namespace

MeshInput read_meshb(const std::string& file, std::string_view data, const ReadOptions&) {
    return MeshbReader(file, data).read();
}

}  // namespace meshbrep::io
