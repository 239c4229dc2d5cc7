// Runs a shell command for a test and returns what it printed; the test fails (REQUIRE) unless the
// command exits with status 0. For the checks by other programs (Gmsh, meshio, tetgen).
#pragma once

#include <catch2/catch.hpp>

#include <cstdio>
#include <string>

namespace meshbrep::test {

inline std::string run_command(const std::string& cmd) {
    std::string out;
    std::FILE* p = ::popen(cmd.c_str(), "r");
    REQUIRE(p != nullptr);
    char buf[4096];
    std::size_t k;
    while ((k = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, k);
    const int status = ::pclose(p);
    INFO(cmd << "\n" << out);
    REQUIRE(status == 0);
    return out;
}

}  // namespace meshbrep::test
