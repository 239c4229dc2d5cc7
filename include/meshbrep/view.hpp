// Pictures of a BRep: a PNG drawn by meshbrep's own software rasterizer (no display, no browser)
// and a self-contained HTML page with a WebGL viewer. Both colour each TF from the same fixed
// palette, so a TF has one colour in every picture of a run and across runs.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "meshbrep/brep.hpp"

namespace meshbrep {

using Rgb = std::array<std::uint8_t, 3>;

// The palette colour of TF f: hues a golden-ratio step apart, so neighbouring ids differ clearly.
// Deterministic, depends on the id alone.
Rgb face_colour(FaceId f);

// Where the camera looks from (an orthographic camera fitted to the bounding box): "iso" (from
// +x+y+z), "x", "y", "z" (from the + side of that axis), "-x", "-y", "-z". Invalid: InvalidInput.
Point view_direction(const std::string& view);

struct RenderOptions {
    std::string view = "iso";
    int width = 800, height = 600;
};

struct Image {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgb;  // row-major from the top, 3 bytes per pixel
    // The camera: pixel (x, y) of a point p is (cx + dot(p, right) * scale, cy - dot(p, up) * scale).
    Point right{}, up{}, eye{};
    double scale = 0, cx = 0, cy = 0;
    Rgb at(int x, int y) const {
        const std::size_t k = (std::size_t(y) * std::size_t(width) + std::size_t(x)) * 3;
        return {rgb[k], rgb[k + 1], rgb[k + 2]};
    }
    std::array<double, 2> pixel(const Point& p) const;
};

inline constexpr Rgb kBackground{255, 255, 255};
inline constexpr Rgb kEdgeColour{30, 30, 30};
inline constexpr Rgb kVertexColour{0, 0, 0};

// Z-buffered triangles of every TF in its palette colour, Lambert-shaded by the angle to the view
// (brightness 0.35..1 of the colour, the hue kept), the TEs as dark lines and the TVs as dots where
// not hidden. Single-threaded: the same pixels on any machine. O(pixels + #MF + #ME).
Image render_brep(const Brep& brep, const RenderOptions& options = {});

// PNG bytes (8-bit RGB, zlib level 9): deterministic.
std::vector<std::uint8_t> encode_png(const Image& image);
// Writes through PATH.part + rename: a failure leaves no file. Throws IoError.
void write_png(const std::string& path, const Image& image);

// What `remesh --report` adds to the page: the tets' quality before (the input's tets; empty for a
// surface input) and after (the output's), per region the tets and volume before and after, the
// checks and problems of the verification, and the worst output tets drawn in place.
struct HtmlReport {
    std::vector<double> dihedral_before, dihedral_after;        // per tet: its smallest dihedral angle, degrees
    std::vector<double> radius_edge_before, radius_edge_after;  // per tet: circumradius / shortest edge
    struct Region {
        double tag = 0;
        std::size_t tets_before = 0, tets_after = 0;  // before: the input's cells of the tag
        double volume_before = 0, volume_after = 0;
        bool before = false, after = false;  // whether the input / output has the tag
    };
    std::vector<Region> regions;
    std::vector<std::string> checks, problems;
    struct Tet {
        double min_dihedral = 0;
        std::array<Point, 4> corners{};
    };
    std::vector<Tet> worst;  // smallest dihedral first
};

struct HtmlOptions {
    std::string title = "meshbrep";
    std::vector<std::string> notes;  // shown under the shell table
    const HtmlReport* report = nullptr;  // the remesh report, when given
};
// One HTML file, everything inline (no network): the BRep's data as JSON (per TF its palette
// colour, tags, area, loop count, shells; per TS its checks; the summary box; the notes), each
// TF's triangles, each TE's segments and the TVs as base64 Float32 arrays, and the WebGL viewer.
// window.meshbrep in the page: ready, status, faceAt(x, y), visibleFaces(), draw(), reset(). With
// a report: its SVG histograms (5-degree bins of the smallest dihedral, 0.25-wide bins of the
// radius-edge ratio from 0.5, the last open), the region table, the checks, and the worst tets in
// red (a toggle); window.meshbrep.report (histograms, regions, checks) and worstTets.
// Written through PATH.part + rename. Throws IoError.
void write_brep_html(const std::string& path, const Brep& brep, const HtmlOptions& options = {});

}  // namespace meshbrep
