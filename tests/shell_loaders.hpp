// Test-only readers of the shells area for the few real files its tests load (STL ASCII/binary,
// OFF, binary little-endian PLY with float coordinates), until the io-surface readers are on main.
// Exact-coordinate weld through shells_test::welded.
#pragma once

#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "shell_fixtures.hpp"

namespace shells_test {

inline std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot open " + path);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

inline Soup read_stl(const std::string& path) {
    const std::string d = slurp(path);
    Soup s;
    std::uint32_t n = 0;
    if (d.size() >= 84) std::memcpy(&n, d.data() + 80, 4);
    if (d.size() >= 84 && d.size() == 84 + 50ull * n) {
        for (std::uint32_t i = 0; i < n; ++i) {
            const char* p = d.data() + 84 + 50ull * i + 12;
            Tri t;
            for (int k = 0; k < 3; ++k) {
                float v[3];
                std::memcpy(v, p + 12 * k, 12);
                t[k] = static_cast<std::uint32_t>(s.points.size());
                s.points.push_back({v[0], v[1], v[2]});
            }
            s.tris.push_back(t);
        }
    } else {
        std::istringstream in(d);
        std::string w;
        Tri t{};
        int k = 0;
        while (in >> w) {
            if (w != "vertex") continue;
            Point p;
            in >> p[0] >> p[1] >> p[2];
            t[k++] = static_cast<std::uint32_t>(s.points.size());
            s.points.push_back(p);
            if (k == 3) s.tris.push_back(t), k = 0;
        }
    }
    return welded(s);
}

inline Soup read_off(const std::string& path) {
    std::istringstream in(slurp(path));
    std::string head;
    in >> head;
    std::size_t nv = 0, nf = 0, ne = 0;
    in >> nv >> nf >> ne;
    Soup s;
    for (std::size_t i = 0; i < nv; ++i) {
        Point p;
        in >> p[0] >> p[1] >> p[2];
        s.points.push_back(p);
    }
    for (std::size_t i = 0; i < nf; ++i) {
        std::size_t k = 0;
        in >> k;
        std::vector<std::uint32_t> c(k);
        for (auto& x : c) in >> x;
        for (std::size_t j = 1; j + 1 < k; ++j) s.tris.push_back({c[0], c[j], c[j + 1]});
        std::string rest;
        std::getline(in, rest);
    }
    return welded(s);
}

// Binary little-endian PLY: vertex x, y, z float (then any scalar properties), face
// `list uchar int` first (then any scalar properties).
inline Soup read_ply(const std::string& path) {
    const std::string d = slurp(path);
    const auto end = d.find("end_header\n");
    std::istringstream head(d.substr(0, end));
    std::string line, element;
    std::size_t nv = 0, nf = 0, vsize = 0, fextra = 0;
    auto size_of = [](const std::string& t) -> std::size_t {
        if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
        if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
        if (t == "double" || t == "float64") return 8;
        return 4;
    };
    while (std::getline(head, line)) {
        std::istringstream ls(line);
        std::string w;
        ls >> w;
        if (w == "element") {
            std::size_t n;
            ls >> element >> n;
            (element == "vertex" ? nv : nf) = n;
        } else if (w == "property") {
            std::string t;
            ls >> t;
            if (t == "list") continue;
            (element == "vertex" ? vsize : fextra) += size_of(t);
        }
    }
    Soup s;
    const char* p = d.data() + end + 11;
    for (std::size_t i = 0; i < nv; ++i, p += vsize) {
        float v[3];
        std::memcpy(v, p, 12);
        s.points.push_back({v[0], v[1], v[2]});
    }
    for (std::size_t i = 0; i < nf; ++i) {
        const unsigned k = static_cast<unsigned char>(*p++);
        std::vector<std::int32_t> c(k);
        std::memcpy(c.data(), p, 4 * k);
        p += 4 * k + fextra;
        for (unsigned j = 1; j + 1 < k; ++j)
            s.tris.push_back({std::uint32_t(c[0]), std::uint32_t(c[j]), std::uint32_t(c[j + 1])});
    }
    return welded(s);
}

}  // namespace shells_test
