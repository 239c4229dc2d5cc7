// Base64 for the VTU writers: VTK's inline "binary" DataArray is one block, a UInt64 byte count
// then the raw little-endian values, all base64-encoded. Exact (NaN included). O(bytes).
#pragma once

#include <cstdint>
#include <cstring>
#include <string>

namespace meshbrep::io {

inline void append_base64(std::string& out, const unsigned char* p, std::size_t n) {
    static constexpr char kBase64[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::size_t i = 0;
    for (; i + 3 <= n; i += 3) {
        const std::uint32_t v = (std::uint32_t(p[i]) << 16) | (std::uint32_t(p[i + 1]) << 8) | p[i + 2];
        out += kBase64[v >> 18];
        out += kBase64[(v >> 12) & 63];
        out += kBase64[(v >> 6) & 63];
        out += kBase64[v & 63];
    }
    if (i < n) {
        std::uint32_t v = std::uint32_t(p[i]) << 16;
        if (i + 1 < n) v |= std::uint32_t(p[i + 1]) << 8;
        out += kBase64[v >> 18];
        out += kBase64[(v >> 12) & 63];
        out += i + 1 < n ? kBase64[(v >> 6) & 63] : '=';
        out += '=';
    }
}

// One VTK base64 block of BYTES bytes at DATA: the UInt64 byte count, then the bytes.
inline void append_vtk_block(std::string& out, const void* data, std::uint64_t bytes) {
    std::string raw(sizeof bytes + bytes, '\0');
    std::memcpy(raw.data(), &bytes, sizeof bytes);
    if (bytes) std::memcpy(raw.data() + sizeof bytes, data, bytes);
    append_base64(out, reinterpret_cast<const unsigned char*>(raw.data()), raw.size());
}

}  // namespace meshbrep::io
