// Fast text output for the writers: one growing buffer, numbers through std::to_chars (shortest
// round-trip form for doubles, locale-free), written to the file in one go. Throws IoError.
#pragma once

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <string>
#include <string_view>

#include "io/huge_pages.hpp"
#include "meshbrep/errors.hpp"

namespace meshbrep::io {

class TextOut {
public:
    // expected: the bytes the text will take about (room reserved once, on huge pages).
    explicit TextOut(std::string path, std::size_t expected = 1 << 20) : path_(std::move(path)) {
        reserve_huge(buf_, std::max<std::size_t>(expected, 1 << 20));
    }
    TextOut& operator<<(std::string_view s) { buf_.append(s); return *this; }
    TextOut& operator<<(char c) { buf_.push_back(c); return *this; }
    TextOut& operator<<(double v) { return num(v); }
    TextOut& operator<<(int v) { return num(v); }
    TextOut& operator<<(long v) { return num(v); }
    TextOut& operator<<(long long v) { return num(v); }
    TextOut& operator<<(unsigned v) { return num(v); }
    TextOut& operator<<(unsigned long v) { return num(v); }
    TextOut& operator<<(unsigned long long v) { return num(v); }
    // Writes the buffer to the file (replacing it).
    void save() {
        std::FILE* f = std::fopen(path_.c_str(), "wb");
        if (!f) throw IoError(path_, 0, "cannot open for writing");
        const bool ok = std::fwrite(buf_.data(), 1, buf_.size(), f) == buf_.size();
        if (std::fclose(f) != 0 || !ok) throw IoError(path_, 0, "write failed (disk full?)");
    }

private:
    template <class T>
    TextOut& num(T v) {
        char tmp[32];
        auto r = std::to_chars(tmp, tmp + sizeof tmp, v);
        buf_.append(tmp, r.ptr);
        return *this;
    }
    std::string path_;
    std::string buf_;
};

}  // namespace meshbrep::io
