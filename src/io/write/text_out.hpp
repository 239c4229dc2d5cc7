// Fast text output for the writers: numbers through std::to_chars (shortest round-trip form for
// doubles, locale-free) into a cache-sized buffer that goes to the file whenever it fills (the
// text goes to PATH.part, renamed to PATH by save(), so a failed write never touches an existing
// PATH; a TextOut destroyed before save() removes the partial file. A PATH that exists and is not
// a regular file (/dev/stdout, a FIFO) is written directly).
// O(size of the text), with the same small buffer reused: no page faults beyond the file's own.
// Throws IoError.
#pragma once

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>

#include "meshbrep/errors.hpp"

namespace meshbrep::io {

class TextOut {
public:
    // expected: the bytes the text will take about (unused: the buffer is small and reused).
    explicit TextOut(std::string path, std::size_t expected = 0) : path_(std::move(path)) {
        (void)expected;
        pos_ = buf_.get();
    }
    TextOut(const TextOut&) = delete;
    TextOut& operator=(const TextOut&) = delete;
    ~TextOut() {
        if (fd_ >= 0) {  // not saved (an exception is on its way): leave no half-written file
            ::close(fd_);
            if (target_ != path_) ::unlink(target_.c_str());
        }
    }
    TextOut& operator<<(std::string_view s) {
        if (std::size_t(end() - pos_) < s.size()) {
            flush();
            if (s.size() > kSize) return put(s.data(), s.size()), *this;
        }
        std::memcpy(pos_, s.data(), s.size());
        pos_ += s.size();
        return *this;
    }
    TextOut& operator<<(const char* s) { return *this << std::string_view(s); }
    TextOut& operator<<(const std::string& s) { return *this << std::string_view(s); }
    TextOut& operator<<(char c) {
        if (pos_ == end()) flush();
        *pos_++ = c;
        return *this;
    }
    TextOut& operator<<(double v) { return num(v); }
    TextOut& operator<<(int v) { return num(v); }
    TextOut& operator<<(long v) { return num(v); }
    TextOut& operator<<(long long v) { return num(v); }
    TextOut& operator<<(unsigned v) { return num(v); }
    TextOut& operator<<(unsigned long v) { return num(v); }
    TextOut& operator<<(unsigned long long v) { return num(v); }
    // Writes what is left and closes the file (creating it when nothing was written yet).
    void save() {
        flush();
        if (fd_ < 0) open();
        const int fd = fd_;
        fd_ = -1;
        if (::close(fd) != 0) {
            if (target_ != path_) ::unlink(target_.c_str());
            throw IoError(path_, 0, "write failed (disk full?)");
        }
        if (target_ != path_ && ::rename(target_.c_str(), path_.c_str()) != 0) {
            ::unlink(target_.c_str());
            throw IoError(path_, 0, std::string("cannot replace the file: ") + std::strerror(errno));
        }
    }

private:
    static constexpr std::size_t kSize = std::size_t(256) << 10;  // fits in a core's L2 cache
    char* end() const { return buf_.get() + kSize; }
    template <class T>
    TextOut& num(T v) {
        if (end() - pos_ < 32) flush();
        pos_ = std::to_chars(pos_, end(), v).ptr;
        return *this;
    }
    void open() {
        struct stat st;
        const bool special = ::stat(path_.c_str(), &st) == 0 && !S_ISREG(st.st_mode);
        target_ = special ? path_ : path_ + ".part";
        fd_ = ::open(target_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
        if (fd_ < 0) throw IoError(path_, 0, "cannot open for writing");
    }
    void put(const char* p, std::size_t n) {
        if (fd_ < 0) open();
        while (n > 0) {
            const ssize_t k = ::write(fd_, p, n);
            if (k < 0 && errno == EINTR) continue;
            if (k <= 0) throw IoError(path_, 0, "write failed (disk full?)");
            p += k;
            n -= std::size_t(k);
        }
    }
    void flush() {
        put(buf_.get(), std::size_t(pos_ - buf_.get()));
        pos_ = buf_.get();
    }
    std::string path_;
    std::string target_;  // the file written: PATH.part, or PATH itself when that is not a regular file
    std::unique_ptr<char[]> buf_{new char[kSize]};
    char* pos_ = nullptr;
    int fd_ = -1;
};

}  // namespace meshbrep::io
