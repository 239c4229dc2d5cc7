#include "io/read/file_bytes.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "util/huge_pages.hpp"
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
            throw IoError(path, 0, "the gzip stream ended early (the file is truncated)");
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

// FD's bytes to its end into a string: a regular file's SIZE_HINT bytes in one read, past them (or
// for a pipe, which has no size to ask) a block at a time; more than MAX_BYTES is an error.
std::string read_all(const std::string& path, int fd, std::size_t size_hint, std::size_t max_bytes) {
    constexpr std::size_t kBlock = std::size_t(1) << 20;
    std::string data;
    reserve_huge(data, size_hint);
    while (true) {
        const std::size_t at = data.size();
        const std::size_t want = at < size_hint ? size_hint - at : kBlock;
        data.resize(at + (at < max_bytes ? std::min(want, max_bytes - at) : 1));  // at the limit, one byte tells
        const ssize_t got = ::read(fd, data.data() + at, data.size() - at);
        if (got < 0 && errno != EINTR) throw IoError(path, 0, std::string("read error (") + std::strerror(errno) + ")");
        data.resize(at + static_cast<std::size_t>(std::max<ssize_t>(got, 0)));
        if (got == 0) return data;
        if (data.size() > max_bytes) throw IoError(path, 0, "file larger than the reader's limit");
    }
}

}  // namespace

FileBytes::~FileBytes() {
    if (!map_) return;
    ::munmap(map_, map_len_);
}

bool FileBytes::map(int fd, std::size_t size) {
    // populated at once: one call instead of a fault per page as the reader walks it
    void* p = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
    if (p == MAP_FAILED) return false;
    *this = FileBytes();
    map_ = p;
    map_len_ = size;
    return true;
}

FileBytes load_file(const std::string& path, bool map, std::size_t max_bytes) {
    std::error_code ec;
    auto status = std::filesystem::status(path, ec);
    if (ec || !std::filesystem::exists(status)) throw IoError(path, 0, "no such file");
    if (std::filesystem::is_directory(status)) throw IoError(path, 0, "is a directory, not a mesh file");
    Fd fd{::open(path.c_str(), O_RDONLY | O_CLOEXEC)};
    if (fd.fd < 0) throw IoError(path, 0, std::string("cannot open for reading (") + std::strerror(errno) + ")");
    struct stat st {};
    if (::fstat(fd.fd, &st) != 0) throw IoError(path, 0, "cannot determine the file size");
    // a regular file has a size; a pipe, FIFO or device (`<(zcat mesh.msh.gz)`) is read to its end
    const bool regular = S_ISREG(st.st_mode);
    const auto size = regular ? static_cast<std::uint64_t>(st.st_size) : 0;
    if (size > max_bytes) throw IoError(path, 0, "file larger than the reader's limit");
    FileBytes bytes;
    if (map && regular && size >= kMapMinBytes) {
        publish_mapped_path(path);  // first: the mapping's first read may already need it
        bytes.map(fd.fd, static_cast<std::size_t>(size));
    }
    if (!bytes.mapped()) bytes = FileBytes(read_all(path, fd.fd, static_cast<std::size_t>(size), max_bytes));
    if (is_gzip(bytes.view())) return FileBytes(inflate_gzip(path, bytes.view(), max_bytes));
    return bytes;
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
