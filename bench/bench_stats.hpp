// What the benchmark programs report of their repeated runs.
#pragma once

#include <algorithm>
#include <vector>

namespace meshbrep::bench {

// The median of V (the upper one of an even count); V not empty.
inline double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

}  // namespace meshbrep::bench
