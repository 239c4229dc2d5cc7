// Whole-file loading for the readers: a file (gzip-compressed or not, by its magic bytes) becomes
// one in-memory buffer. Errors name the file: missing, a directory, unreadable, corrupt gzip.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace meshbrep::io {

// The bytes of a file: a read-only private mapping of it (a large, regular, uncompressed file:
// the page cache's pages themselves, with no copy and no fresh memory to zero), or a string (small
// files, pipes, inflated gzip data). Move-only.
//
// A mapped file that another program truncates while it is mapped raises SIGBUS on the next read
// of the lost pages, as with any mmap-based reader; mapped_file_path() names the file for a SIGBUS
// handler (the CLI installs one that reports it as an error), and ReadOptions::map_files = false
// reads into memory instead.
class FileBytes {
public:
    FileBytes() = default;
    explicit FileBytes(std::string bytes) : bytes_(std::move(bytes)) {}
    FileBytes(FileBytes&& o) noexcept { swap(o); }
    FileBytes& operator=(FileBytes&& o) noexcept {
        FileBytes t(std::move(o));
        swap(t);
        return *this;
    }
    FileBytes(const FileBytes&) = delete;
    FileBytes& operator=(const FileBytes&) = delete;
    ~FileBytes();

    std::string_view view() const { return map_ ? std::string_view(static_cast<const char*>(map_), map_len_) : bytes_; }
    std::size_t size() const { return view().size(); }
    bool mapped() const { return map_ != nullptr; }

    // Maps [0, SIZE) of the open file FD; false (and nothing mapped) when mmap fails.
    bool map(int fd, std::size_t size);

private:
    void swap(FileBytes& o) noexcept {
        std::swap(bytes_, o.bytes_);
        std::swap(map_, o.map_);
        std::swap(map_len_, o.map_len_);
    }
    std::string bytes_;
    void* map_ = nullptr;  // a mapping of map_len_ bytes, or null: the bytes are bytes_
    std::size_t map_len_ = 0;
};

// Reads PATH into memory, inflating it when it starts with the gzip magic; maps it instead (see
// FileBytes) when MAP is set and it is a regular file of at least kMapMinBytes. The inflated size
// is bounded (max_bytes) so a gzip bomb fails cleanly instead of exhausting memory.
constexpr std::size_t kMapMinBytes = std::size_t(1) << 20;
FileBytes load_file(const std::string& path, bool map = true, std::size_t max_bytes = std::size_t(1) << 36);

// The path of the file most recently mapped by load_file and still mapped, or null; for a SIGBUS
// handler (async-signal-safe to call: reads one atomic pointer).
const char* mapped_file_path();

// Lower-case extension without the dot, ignoring a trailing ".gz" ("a.msh.gz" -> "msh").
std::string extension_of(const std::string& path);

}  // namespace meshbrep::io
