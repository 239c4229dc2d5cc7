#include "io/file_bytes.hpp"

#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "io/huge_pages.hpp"
#include "meshbrep/errors.hpp"

namespace meshbrep::io {

namespace {

std::string inflate_gzip(const std::string& path, const std::string& packed, std::size_t max_bytes) {
    z_stream zs{};
    if (inflateInit2(&zs, 15 + 32) != Z_OK) throw IoError(path, 0, "cannot initialise zlib");
    std::string out;
    reserve_huge(out, std::min<std::size_t>(std::max<std::size_t>(packed.size() * 4, 1 << 16), max_bytes));
    out.resize(std::min<std::size_t>(std::max<std::size_t>(packed.size() * 4, 1 << 16), max_bytes));
    zs.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(packed.data()));
    zs.avail_in = static_cast<uInt>(std::min<std::size_t>(packed.size(), UINT32_MAX));
    int rc = Z_OK;
    while (true) {
        if (zs.total_out >= out.size()) {
            if (out.size() >= max_bytes) {
                inflateEnd(&zs);
                throw IoError(path, 0, "gzip data inflates beyond " + std::to_string(max_bytes) + " bytes");
            }
            out.resize(std::min(out.size() * 2, max_bytes));
        }
        std::size_t produced = zs.total_out;
        zs.next_out = reinterpret_cast<Bytef*>(out.data() + produced);
        zs.avail_out = static_cast<uInt>(std::min<std::size_t>(out.size() - produced, UINT32_MAX));
        rc = inflate(&zs, Z_NO_FLUSH);
        if (rc == Z_STREAM_END) {
            out.resize(zs.total_out);
            break;
        }
        if (rc != Z_OK) {
            inflateEnd(&zs);
            throw IoError(path, 0, std::string("corrupt gzip data (") + (zs.msg ? zs.msg : "zlib error") + ")");
        }
        if (zs.avail_in == 0 && zs.avail_out != 0) {
            inflateEnd(&zs);
            throw IoError(path, 0, "truncated gzip data");
        }
    }
    inflateEnd(&zs);
    return out;
}

}  // namespace

std::string load_file(const std::string& path, std::size_t max_bytes) {
    std::error_code ec;
    auto status = std::filesystem::status(path, ec);
    if (ec || !std::filesystem::exists(status)) throw IoError(path, 0, "no such file");
    if (std::filesystem::is_directory(status)) throw IoError(path, 0, "is a directory, not a mesh file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw IoError(path, 0, "cannot open for reading");
    std::string data;
    in.seekg(0, std::ios::end);
    auto size = in.tellg();
    if (size < 0) throw IoError(path, 0, "cannot determine the file size");
    if (static_cast<std::uint64_t>(size) > max_bytes) throw IoError(path, 0, "file larger than the reader's limit");
    reserve_huge(data, static_cast<std::size_t>(size));
    data.resize(static_cast<std::size_t>(size));
    in.seekg(0);
    if (size > 0 && !in.read(data.data(), size)) throw IoError(path, 0, "read error");
    if (data.size() >= 2 && static_cast<unsigned char>(data[0]) == 0x1f && static_cast<unsigned char>(data[1]) == 0x8b)
        return inflate_gzip(path, data, max_bytes);
    return data;
}

std::string extension_of(const std::string& path) {
    std::string name = std::filesystem::path(path).filename().string();
    auto lower = [](std::string s) {
        std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
        return s;
    };
    name = lower(name);
    if (name.size() > 3 && name.ends_with(".gz")) name.resize(name.size() - 3);
    auto dot = name.rfind('.');
    return dot == std::string::npos ? std::string() : name.substr(dot + 1);
}

}  // namespace meshbrep::io
