// Locale-free tokenizer over an in-memory text buffer, shared by the ASCII readers. Tracks the line
// number for errors; numbers go through std::from_chars and must be finite and in range.
#pragma once

#include <algorithm>
#include <charconv>
#include <cstring>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>
#include <vector>

#include "meshbrep/errors.hpp"

namespace meshbrep::io {

class Scanner {
public:
    Scanner(std::string file, std::string_view text, std::size_t offset = 0)
        : file_(std::move(file)), text_(text), pos_(offset) {}

    // Skips spaces, tabs, CR and newlines (counting lines). Comments start with comment_char
    // (0 = none) and run to the end of the line.
    void skip_space() {
        while (pos_ < text_.size()) {
            char c = text_[pos_];
            if (c == '\n') { ++line_; ++pos_; }
            else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') ++pos_;
            else if (comment_ && c == comment_) { while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_; }
            else break;
        }
    }
    // Skips spaces and tabs on the current line only.
    void skip_blanks() {
        while (pos_ < text_.size() && (text_[pos_] == ' ' || text_[pos_] == '\t' || text_[pos_] == '\r')) ++pos_;
    }
    bool at_end() { skip_space(); return pos_ >= text_.size(); }
    // True when nothing but blanks/comment remains on the current line.
    bool at_line_end() {
        skip_blanks();
        return pos_ >= text_.size() || text_[pos_] == '\n' || (comment_ && text_[pos_] == comment_);
    }
    // Moves past the end of the current line.
    void skip_line() {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
        if (pos_ < text_.size()) { ++pos_; ++line_; }
    }
    // The rest of the current line (without CR/LF); moves to the next line.
    std::string_view rest_of_line() {
        std::size_t b = pos_;
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
        std::size_t e = pos_;
        if (e > b && text_[e - 1] == '\r') --e;
        if (pos_ < text_.size()) { ++pos_; ++line_; }
        return text_.substr(b, e - b);
    }
    // Next whitespace-delimited token; empty at end of input.
    std::string_view token() {
        skip_space();
        std::size_t b = pos_;
        while (pos_ < text_.size() && !is_space(text_[pos_]) && !(comment_ && text_[pos_] == comment_)) ++pos_;
        return text_.substr(b, pos_ - b);
    }
    std::string_view peek_token() {
        auto save_pos = pos_;
        auto save_line = line_;
        auto t = token();
        pos_ = save_pos;
        line_ = save_line;
        return t;
    }
    std::string_view require_token(std::string_view what) {
        auto t = token();
        if (t.empty()) fail("unexpected end of file, expected " + std::string(what));
        return t;
    }

    double real(std::string_view what = "a number") { return parse_real(require_token(what), what); }
    std::int64_t integer(std::string_view what = "an integer") { return parse_integer(require_token(what), what); }
    // An integer in [lo, hi].
    std::int64_t integer_in(std::int64_t lo, std::int64_t hi, std::string_view what) {
        auto v = integer(what);
        if (v < lo || v > hi)
            fail(std::string(what) + " " + std::to_string(v) + " out of range [" + std::to_string(lo) + ", " +
                 std::to_string(hi) + "]");
        return v;
    }

    double parse_real(std::string_view t, std::string_view what) const {
        double v = 0;
        const char* b = t.data();
        const char* e = t.data() + t.size();
        if (b != e && *b == '+') ++b;
        auto [p, ec] = std::from_chars(b, e, v);
        if (ec == std::errc::result_out_of_range) fail("number out of range: '" + clip(t) + "'");
        if (ec != std::errc() || p != e) fail("expected " + std::string(what) + ", found '" + clip(t) + "'");
        if (!std::isfinite(v)) fail("non-finite number '" + clip(t) + "'");
        return v;
    }
    std::int64_t parse_integer(std::string_view t, std::string_view what) const {
        std::int64_t v = 0;
        const char* b = t.data();
        const char* e = t.data() + t.size();
        if (b != e && *b == '+') ++b;
        auto [p, ec] = std::from_chars(b, e, v);
        if (ec == std::errc::result_out_of_range) fail("integer out of range: '" + clip(t) + "'");
        if (ec != std::errc() || p != e) fail("expected " + std::string(what) + ", found '" + clip(t) + "'");
        return v;
    }

    // The fast path of big ASCII arrays: the whitespace-separated numbers up to byte `end` are
    // appended to `out` (double or int64) with the checks of parse_real/parse_integer; lines are
    // counted in one pass at the end, or up to a bad number to name its line.
    template <class T>
    void number_run(std::size_t end, std::vector<T>& out, std::string_view what) {
        const char* s = text_.data();
        std::size_t p = pos_;
        end = std::min(end, text_.size());
        while (true) {
            while (p < end && is_space(s[p])) ++p;
            if (p >= end) break;
            std::size_t q = p;
            while (q < end && !is_space(s[q])) ++q;
            const char* b = s + p;
            if (*b == '+') ++b;
            T v{};
            auto [e, ec] = std::from_chars(b, s + q, v);
            bool good = ec == std::errc() && e == s + q;
            if constexpr (std::is_floating_point_v<T>) good = good && std::isfinite(v);
            if (!good) {
                line_ += static_cast<std::uint64_t>(std::count(s + pos_, s + p, '\n'));
                pos_ = q;
                if constexpr (std::is_floating_point_v<T>) parse_real(text_.substr(p, q - p), what);
                else parse_integer(text_.substr(p, q - p), what);
            }
            out.push_back(v);
            p = q;
        }
        line_ += static_cast<std::uint64_t>(std::count(s + pos_, s + p, '\n'));
        pos_ = p;
    }
    [[noreturn]] void fail(const std::string& what) const { throw IoError(file_, line_, what); }
    [[noreturn]] void fail_at(std::uint64_t line, const std::string& what) const { throw IoError(file_, line, what); }

    void set_comment(char c) { comment_ = c; }
    std::uint64_t line() const { return line_; }
    std::size_t pos() const { return pos_; }
    void seek(std::size_t pos, std::uint64_t line) { pos_ = pos; line_ = line; }
    std::size_t remaining() const { return text_.size() - pos_; }
    std::string_view text() const { return text_; }
    const std::string& file() const { return file_; }

    static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
    static std::string clip(std::string_view t) {
        std::string s(t.substr(0, 40));
        for (auto& c : s) if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) c = '?';
        return t.size() > 40 ? s + "..." : s;
    }

private:
    std::string file_;
    std::string_view text_;
    std::size_t pos_ = 0;
    std::uint64_t line_ = 1;
    char comment_ = 0;
};

// Bounds-checked reads of binary data (little or big endian) from an in-memory buffer.
class BinaryCursor {
public:
    BinaryCursor(std::string file, std::string_view data, std::size_t offset = 0)
        : file_(std::move(file)), data_(data), pos_(offset) {}
    template <class T>
    T read(bool big_endian = false) {
        need(sizeof(T));
        T v;
        char buf[sizeof(T)];
        for (std::size_t i = 0; i < sizeof(T); ++i) buf[i] = data_[pos_ + (big_endian ? sizeof(T) - 1 - i : i)];
        std::memcpy(&v, buf, sizeof(T));
        pos_ += sizeof(T);
        return v;
    }
    void need(std::uint64_t n) const {
        if (n > data_.size() - pos_) throw IoError(file_, 0, "truncated binary data at byte " + std::to_string(pos_) +
                                                                 " (need " + std::to_string(n) + " more bytes)");
    }
    void skip(std::uint64_t n) { need(n); pos_ += static_cast<std::size_t>(n); }
    std::size_t pos() const { return pos_; }
    void seek(std::size_t p) { pos_ = p; }
    std::size_t remaining() const { return data_.size() - pos_; }
    const std::string& file() const { return file_; }

private:
    std::string file_;
    std::string_view data_;
    std::size_t pos_;
};

}  // namespace meshbrep::io
