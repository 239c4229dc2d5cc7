// Numbers in messages and TetGen switches: shortest "%.6g" text, locale-free enough for both
// (no grouping). O(1).
#pragma once

#include <cstdio>
#include <string>

namespace meshbrep {

inline std::string fmt(double v) {
    char b[64];
    std::snprintf(b, sizeof b, "%.6g", v);
    return b;
}

}  // namespace meshbrep
