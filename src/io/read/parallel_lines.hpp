// Parsing a big ASCII table on several threads, for tables of one record per line: the
// next N lines are cut into pieces of whole lines, each parsed by its own Scanner (which knows its
// first line number) into the caller's slots for its records. When the table does not have that
// shape (blank lines, records spread over lines or packed on one, fewer lines) or any piece fails,
// nothing the pieces wrote counts and the caller parses sequentially, which also gives the error a
// sequential parse gives. The records and errors never depend on the thread count.
#pragma once

#include <cstdint>
#include <cstring>
#include <vector>

#include "io/read/scanner.hpp"
#include "util/parallel.hpp"

namespace meshbrep::io {

// Records per piece at least: below this, starting a thread costs more than it saves.
constexpr std::uint64_t kParallelLinesMin = 16384;

// The number of pieces parse_lines cuts N records into on THREADS threads (below 2: it does not).
inline unsigned line_pieces(std::uint64_t n, unsigned threads) {
    return static_cast<unsigned>(std::min<std::uint64_t>(threads, n / kParallelLinesMin));
}

// BODY(unsigned k, Scanner& piece, std::uint64_t first, std::uint64_t count) parses records
// [first, first + count), piece K of line_pieces(N, THREADS), from PIECE. True when the N records
// were parsed and SC is past them; false, SC unchanged, when the caller must parse them itself.
template <class Body>
bool parse_lines(Scanner& sc, std::uint64_t n, unsigned threads, Body&& body) {
    const unsigned pieces = line_pieces(n, threads);
    if (pieces < 2) return false;
    const std::size_t pos0 = sc.pos();
    const std::uint64_t line0 = sc.line();
    sc.skip_space();
    const std::string_view text = sc.text();
    const std::uint64_t first_line = sc.line();
    // cut[k]: the start of record n*k/pieces, taken as the start of its line
    std::vector<std::size_t> cut(pieces + 1);
    cut[0] = sc.pos();
    std::size_t p = cut[0];
    std::uint64_t newlines = 0;
    for (unsigned k = 1; k <= pieces; ++k) {
        const std::uint64_t target = n * k / pieces;
        while (newlines < target) {
            const void* nl = p < text.size() ? std::memchr(text.data() + p, '\n', text.size() - p) : nullptr;
            if (!nl) {
                if (k == pieces && newlines + 1 == target && p < text.size()) {  // the last record, unterminated
                    p = text.size();
                    break;
                }
                sc.seek(pos0, line0);
                return false;
            }
            p = static_cast<std::size_t>(static_cast<const char*>(nl) - text.data()) + 1;
            ++newlines;
        }
        cut[k] = p;
    }
    std::vector<char> ok(pieces, 0);
    detail::for_chunks(pieces, pieces, 1, [&](unsigned, std::size_t b, std::size_t e) {
        for (std::size_t k = b; k < e; ++k) {
            try {
                const std::uint64_t first = n * k / pieces;
                Scanner piece(sc.file(), text.substr(0, cut[k + 1]), cut[k]);
                piece.seek(cut[k], first_line + first);
                body(static_cast<unsigned>(k), piece, first, n * (k + 1) / pieces - first);
                ok[k] = piece.at_end();
            } catch (const IoError&) {
                ok[k] = 0;  // the sequential parse names it
            }
        }
    });
    for (char o : ok) {
        if (!o) {
            sc.seek(pos0, line0);
            return false;
        }
    }
    sc.seek(cut[pieces], first_line + newlines);
    return true;
}

}  // namespace meshbrep::io
