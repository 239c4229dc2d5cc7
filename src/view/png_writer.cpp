// PNG encoding of a rendered picture: signature, IHDR (8-bit RGB), one IDAT with every row under
// the Up filter deflated by zlib (compress2, level 9), IEND; CRCs by zlib's crc32. The bytes depend
// on the pixels alone. Written through io::TextOut (PATH.part, renamed), so a failure leaves no file.
// O(pixels).
#include <zlib.h>

#include "io/write/text_out.hpp"
#include "meshbrep/errors.hpp"
#include "meshbrep/view.hpp"

namespace meshbrep {

namespace {

void put32(std::vector<std::uint8_t>& out, std::uint32_t v) {
    for (int s = 24; s >= 0; s -= 8) out.push_back(std::uint8_t(v >> s));
}

void chunk(std::vector<std::uint8_t>& out, const char* type, const std::uint8_t* data, std::size_t size) {
    put32(out, std::uint32_t(size));
    const std::size_t start = out.size();
    out.insert(out.end(), type, type + 4);
    out.insert(out.end(), data, data + size);
    put32(out, std::uint32_t(crc32(0L, out.data() + start, uInt(out.size() - start))));
}

}  // namespace

std::vector<std::uint8_t> encode_png(const Image& image) {
    const std::size_t row = std::size_t(image.width) * 3;
    std::vector<std::uint8_t> raw((row + 1) * std::size_t(image.height));
    for (int y = 0; y < image.height; ++y) {
        std::uint8_t* dst = raw.data() + (row + 1) * std::size_t(y);
        const std::uint8_t* src = image.rgb.data() + row * std::size_t(y);
        dst[0] = 2;  // Up: each byte minus the one above it
        for (std::size_t k = 0; k < row; ++k) dst[k + 1] = std::uint8_t(src[k] - (y > 0 ? src[k - row] : 0));
    }
    uLongf packed_size = compressBound(uLong(raw.size()));
    std::vector<std::uint8_t> packed(packed_size);
    if (compress2(packed.data(), &packed_size, raw.data(), uLong(raw.size()), 9) != Z_OK)
        throw IoError("", 0, "PNG: zlib could not compress the picture");

    std::vector<std::uint8_t> out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    std::vector<std::uint8_t> header;
    put32(header, std::uint32_t(image.width));
    put32(header, std::uint32_t(image.height));
    header.insert(header.end(), {8, 2, 0, 0, 0});  // 8 bits, RGB, deflate, adaptive filters, no interlace
    chunk(out, "IHDR", header.data(), header.size());
    chunk(out, "IDAT", packed.data(), packed_size);
    chunk(out, "IEND", nullptr, 0);
    return out;
}

void write_png(const std::string& path, const Image& image) {
    const std::vector<std::uint8_t> bytes = encode_png(image);
    io::TextOut out(path);
    out << std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    out.save();
}

}  // namespace meshbrep
