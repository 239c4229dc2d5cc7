// Helpers for the surface-format tests: temporary files, reading through read_mesh + surface_from_soup.
#pragma once

#include <catch2/catch.hpp>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "meshbrep/errors.hpp"
#include "meshbrep/read.hpp"
#include "meshbrep/surface_from_soup.hpp"

namespace test {

inline std::string data_path(const std::string& rel) { return std::string(MESHBREP_TEST_DATA) + "/" + rel; }

// A file in a per-process temporary folder holding exactly BYTES.
inline std::string temp_file(const std::string& name, const std::string& bytes) {
    auto dir = std::filesystem::temp_directory_path() / ("meshbrep-surface-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    auto path = (dir / name).string();
    std::ofstream(path, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return path;
}

inline const meshbrep::PolygonSoup& soup_of(const meshbrep::MeshInput& in) {
    REQUIRE(!in.is_volume());
    return std::get<meshbrep::PolygonSoup>(in.mesh);
}

inline meshbrep::SoupResult read_surface(const std::string& path, const std::string& format = "") {
    meshbrep::ReadOptions options;
    options.format = format;
    auto in = meshbrep::read_mesh(path, options);
    return meshbrep::surface_from_soup(soup_of(in));
}

// The IoError message of reading PATH ("" when it reads fine).
inline std::string read_error(const std::string& path, const std::string& format = "") {
    try {
        meshbrep::ReadOptions options;
        options.format = format;
        meshbrep::read_mesh(path, options);
    } catch (const meshbrep::IoError& e) {
        return e.what();
    }
    return "";
}

template <class T>
void put(std::string& out, T v) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    out.append(b, sizeof(T));
}

template <class T>
void put_be(std::string& out, T v) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    for (std::size_t i = sizeof(T); i-- > 0;) out.push_back(b[i]);
}

}  // namespace test
