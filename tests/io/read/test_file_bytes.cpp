// io::load_file: large regular files mapped, small ones, pipes and gzip data read into memory, the
// same bytes either way; and the CLI's SIGBUS guard for a mapped file truncated while it is read.
#include <catch2/catch.hpp>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#include <zlib.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli/signals.hpp"
#include "io/read/file_bytes.hpp"
#include "meshbrep/errors.hpp"

using meshbrep::io::FileBytes;
using meshbrep::io::load_file;

namespace {

std::string temp_path(const std::string& name) {
    return (std::filesystem::temp_directory_path() / ("meshbrep_fb_" + std::to_string(::getpid()) + "_" + name)).string();
}

// N bytes that are not all alike (a 32-bit LCG's high bytes).
std::string pseudo_random_bytes(std::size_t n) {
    std::string s(n, '\0');
    std::uint32_t x = 12345;
    for (char& c : s) c = static_cast<char>((x = x * 1664525u + 1013904223u) >> 24);
    return s;
}

void write_file(const std::string& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace

TEST_CASE("load_file maps large files and reads small ones, with the same bytes") {
    const std::string big = pseudo_random_bytes(meshbrep::io::kMapMinBytes + 12345);
    const std::string small = pseudo_random_bytes(1000);
    const std::string pb = temp_path("big"), ps = temp_path("small");
    write_file(pb, big);
    write_file(ps, small);
    {
        const FileBytes b = load_file(pb);
        CHECK(b.mapped());
        CHECK(b.view() == big);
        const FileBytes copied = load_file(pb, false);
        CHECK_FALSE(copied.mapped());
        CHECK(copied.view() == big);
        const FileBytes s = load_file(ps);
        CHECK_FALSE(s.mapped());
        CHECK(s.view() == small);
        // moved, the view follows the bytes (a short string lives inside the object)
        FileBytes m = load_file(ps);
        FileBytes n = std::move(m);
        CHECK(n.view() == small);
        FileBytes tiny(std::string("abc"));
        FileBytes t2 = std::move(tiny);
        CHECK(t2.view() == "abc");
        m = std::move(t2);
        CHECK(m.view() == "abc");
        CHECK(std::string(meshbrep::io::mapped_file_path()) == pb);
    }
    std::filesystem::remove(pb);
    std::filesystem::remove(ps);
}

TEST_CASE("load_file inflates a large gzip file from its mapping") {
    const std::string raw = pseudo_random_bytes(meshbrep::io::kMapMinBytes + 777);  // incompressible
    const std::string p = temp_path("big.gz");
    gzFile gz = gzopen(p.c_str(), "wb");
    REQUIRE(gz);
    REQUIRE(gzwrite(gz, raw.data(), static_cast<unsigned>(raw.size())) == static_cast<int>(raw.size()));
    gzclose(gz);
    REQUIRE(std::filesystem::file_size(p) >= meshbrep::io::kMapMinBytes);
    const FileBytes b = load_file(p);
    CHECK_FALSE(b.mapped());  // the inflated bytes, not the mapping
    CHECK(b.view() == raw);
    std::filesystem::remove(p);
}

TEST_CASE("load_file reads a pipe to its end (no size to ask), gzip too") {
    const std::string raw = pseudo_random_bytes(2 * meshbrep::io::kMapMinBytes + 4321);  // several blocks
    for (const bool gzip : {false, true}) {
        const std::string fifo = temp_path(gzip ? "fifo.gz" : "fifo");
        REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
        const pid_t writer = ::fork();
        REQUIRE(writer >= 0);
        if (writer == 0) {  // the other end: the bytes, gzip-compressed or not
            if (gzip) {
                gzFile gz = gzopen(fifo.c_str(), "wb");
                const bool ok = gz && gzwrite(gz, raw.data(), static_cast<unsigned>(raw.size())) == static_cast<int>(raw.size());
                ::_exit(gz && gzclose(gz) == Z_OK && ok ? 0 : 1);
            }
            std::ofstream out(fifo, std::ios::binary);
            out.write(raw.data(), static_cast<std::streamsize>(raw.size()));
            out.close();
            ::_exit(out ? 0 : 1);
        }
        const FileBytes b = load_file(fifo);
        int status = 0;
        REQUIRE(::waitpid(writer, &status, 0) == writer);
        std::filesystem::remove(fifo);
        CHECK(WIFEXITED(status));
        CHECK_FALSE(b.mapped());
        CHECK(b.size() == raw.size());
        CHECK(b.view() == raw);
    }
}

TEST_CASE("load_file errors name the file") {
    const std::string missing = temp_path("missing");
    CHECK_THROWS_WITH(load_file(missing), Catch::Contains(missing) && Catch::Contains("no such file"));
    CHECK_THROWS_WITH(load_file(std::filesystem::temp_directory_path().string()), Catch::Contains("is a directory"));
    const std::string big = temp_path("limit");
    write_file(big, pseudo_random_bytes(meshbrep::io::kMapMinBytes));
    CHECK_THROWS_WITH(load_file(big, true, 1000), Catch::Contains("larger than the reader's limit"));
    std::filesystem::remove(big);
}

TEST_CASE("a mapped file truncated while it is read ends in the CLI's error naming it") {
    const std::string p = temp_path("shrinks");
    write_file(p, pseudo_random_bytes(4 * meshbrep::io::kMapMinBytes));
    int err[2];
    REQUIRE(::pipe(err) == 0);
    const pid_t child = ::fork();
    REQUIRE(child >= 0);
    if (child == 0) {
        ::dup2(err[1], STDERR_FILENO);
        ::close(err[0]);
        meshbrep::cli::install_mapped_file_guard();
        const FileBytes b = load_file(p);
        if (!b.mapped()) ::_exit(3);
        if (::truncate(p.c_str(), 0) != 0) ::_exit(4);
        volatile char c = b.view()[b.size() - 1];  // a lost page: SIGBUS
        (void)c;
        ::_exit(5);
    }
    ::close(err[1]);
    std::string message;
    char buf[512];
    for (ssize_t n; (n = ::read(err[0], buf, sizeof buf)) > 0;) message.append(buf, static_cast<std::size_t>(n));
    ::close(err[0]);
    int status = 0;
    REQUIRE(::waitpid(child, &status, 0) == child);
    std::filesystem::remove(p);
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 1);
    CHECK(message == "meshbrep: error: " + p + ": the file shrank while it was being read (changed by another program?)\n");
}
