#include "io/file_bytes.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "io/huge_pages.hpp"
#include "meshbrep/errors.hpp"

namespace meshbrep::io {

namespace {

std::string inflate_gzip(const std::string& path, std::string_view packed, std::size_t max_bytes) {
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

// The mapped file's path for mapped_file_path(): copied into one of two static buffers in turn,
// then published, so that a handler never reads a buffer being written by the next load_file
// unless two loads start while it runs.
char g_path_buffers[2][4096];
std::atomic<unsigned> g_path_turn{0};
std::atomic<const char*> g_mapped_path{nullptr};

void publish_mapped_path(const std::string& path) {
    char* buf = g_path_buffers[g_path_turn.fetch_add(1) & 1u];
    const std::size_t n = std::min(path.size(), sizeof g_path_buffers[0] - 1);
    std::memcpy(buf, path.data(), n);
    buf[n] = '\0';
    g_mapped_path.store(buf);
}

bool is_gzip(std::string_view data) {
    return data.size() >= 2 && static_cast<unsigned char>(data[0]) == 0x1f && static_cast<unsigned char>(data[1]) == 0x8b;
}

// Closes FD on every way out.
struct Fd {
    int fd;
    ~Fd() {
        if (fd >= 0) ::close(fd);
    }
};

}  // namespace

FileBytes::~FileBytes() {
    if (!map_) return;
    ::munmap(map_, map_len_);
}

void FileBytes::swap(FileBytes& o) noexcept {
    // a string's view moves with it only when the string owns the bytes (small strings live inside it)
    const bool mine = !map_ && view_.data() == bytes_.data(), theirs = !o.map_ && o.view_.data() == o.bytes_.data();
    std::swap(bytes_, o.bytes_);
    std::swap(map_, o.map_);
    std::swap(map_len_, o.map_len_);
    std::swap(view_, o.view_);
    if (mine) o.view_ = o.bytes_;
    if (theirs) view_ = bytes_;
}

bool FileBytes::map(int fd, std::size_t size) {
    // populated at once: one call instead of a fault per page as the reader walks it
    void* p = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
    if (p == MAP_FAILED) return false;
    *this = FileBytes();
    map_ = p;
    map_len_ = size;
    view_ = std::string_view(static_cast<const char*>(p), size);
    return true;
}

FileBytes load_file(const std::string& path, bool map, std::size_t max_bytes) {
    std::error_code ec;
    auto status = std::filesystem::status(path, ec);
    if (ec || !std::filesystem::exists(status)) throw IoError(path, 0, "no such file");
    if (std::filesystem::is_directory(status)) throw IoError(path, 0, "is a directory, not a mesh file");
    if (map && std::filesystem::is_regular_file(status)) {
        Fd fd{::open(path.c_str(), O_RDONLY | O_CLOEXEC)};
        if (fd.fd < 0) throw IoError(path, 0, std::string("cannot open for reading (") + std::strerror(errno) + ")");
        struct stat st {};
        if (::fstat(fd.fd, &st) != 0) throw IoError(path, 0, "cannot determine the file size");
        const auto size = static_cast<std::uint64_t>(st.st_size);
        if (size > max_bytes) throw IoError(path, 0, "file larger than the reader's limit");
        if (S_ISREG(st.st_mode) && size >= kMapMinBytes) {
            FileBytes bytes;
            publish_mapped_path(path);  // first: the mapping's first read may already need it
            if (bytes.map(fd.fd, static_cast<std::size_t>(size))) {
                if (is_gzip(bytes.view())) return FileBytes(inflate_gzip(path, bytes.view(), max_bytes));
                return bytes;
            }
        }
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) throw IoError(path, 0, "cannot open for reading");
    std::string data;
    if (!std::filesystem::is_regular_file(status)) {
        // a pipe, FIFO or device (`<(zcat mesh.msh.gz)`): no size to ask, read to its end
        constexpr std::size_t kBlock = std::size_t(1) << 20;
        while (in) {
            const std::size_t at = data.size();
            if (at >= max_bytes) throw IoError(path, 0, "file larger than the reader's limit");
            data.resize(at + std::min(kBlock, max_bytes - at));
            in.read(data.data() + at, static_cast<std::streamsize>(data.size() - at));
            data.resize(at + static_cast<std::size_t>(in.gcount()));
        }
        if (in.bad()) throw IoError(path, 0, "read error");
        if (is_gzip(data)) return FileBytes(inflate_gzip(path, data, max_bytes));
        return FileBytes(std::move(data));
    }
    in.seekg(0, std::ios::end);
    auto size = in.tellg();
    if (size < 0) throw IoError(path, 0, "cannot determine the file size");
    if (static_cast<std::uint64_t>(size) > max_bytes) throw IoError(path, 0, "file larger than the reader's limit");
    reserve_huge(data, static_cast<std::size_t>(size));
    data.resize(static_cast<std::size_t>(size));
    in.seekg(0);
    if (size > 0 && !in.read(data.data(), size)) throw IoError(path, 0, "read error");
    if (is_gzip(data)) return FileBytes(inflate_gzip(path, data, max_bytes));
    return FileBytes(std::move(data));
}

const char* mapped_file_path() { return g_mapped_path.load(); }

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
