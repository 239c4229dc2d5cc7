// The fixed palette of the pictures (PNG and HTML): TF f gets the hue frac(0.11 + 0.618 f) (the
// golden-ratio step keeps every few consecutive ids far apart on the colour wheel), one of three
// saturations, value 0.92. O(1) per TF, depends on the id alone.
#include <cmath>

#include "meshbrep/view.hpp"

namespace meshbrep {

Rgb face_colour(FaceId f) {
    const double golden = 0.6180339887498949;
    const double h = std::fmod(0.11 + golden * double(f.value), 1.0) * 6.0;
    const double s = 0.5 + 0.15 * double((f.value * 7u) % 3u), v = 0.92;
    const int sector = int(h) % 6;
    const double t = h - std::floor(h);
    const double p = v * (1 - s), q = v * (1 - s * t), r = v * (1 - s * (1 - t));
    double c[3];
    switch (sector) {
        case 0: c[0] = v, c[1] = r, c[2] = p; break;
        case 1: c[0] = q, c[1] = v, c[2] = p; break;
        case 2: c[0] = p, c[1] = v, c[2] = r; break;
        case 3: c[0] = p, c[1] = q, c[2] = v; break;
        case 4: c[0] = r, c[1] = p, c[2] = v; break;
        default: c[0] = v, c[1] = p, c[2] = q; break;
    }
    return {std::uint8_t(std::lround(c[0] * 255)), std::uint8_t(std::lround(c[1] * 255)),
            std::uint8_t(std::lround(c[2] * 255))};
}

}  // namespace meshbrep
