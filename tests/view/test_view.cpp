// `extract --png`: the software rasterizer and the PNG encoder on the unit cube seen along z.
//
//   y ^  +-------+        the picture: the top TF (z = 1) fills the square, its hue the TF's
//     |  |   o   |        palette hue (shading only scales brightness), the TEs around it dark,
//     |  |       |        white outside the square.
//     |  +-------+
//     +-----------> x
#include <catch2/catch.hpp>

#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>

#include "meshbrep/errors.hpp"
#include "meshbrep/extract.hpp"
#include "meshbrep/view.hpp"
#include "test_support.hpp"

using namespace meshbrep;

namespace {

double hue(const Rgb& c) {
    const double r = c[0], g = c[1], b = c[2];
    const double mx = std::max({r, g, b}), mn = std::min({r, g, b});
    if (mx == mn) return -1;
    double h = mx == r ? (g - b) / (mx - mn) : mx == g ? 2 + (b - r) / (mx - mn) : 4 + (r - g) / (mx - mn);
    h *= 60;
    return h < 0 ? h + 360 : h;
}

double hue_distance(double a, double b) {
    const double d = std::abs(a - b);
    return std::min(d, 360 - d);
}

std::uint32_t get32(const std::vector<std::uint8_t>& s, std::size_t at) {
    return std::uint32_t(s[at]) << 24 | std::uint32_t(s[at + 1]) << 16 | std::uint32_t(s[at + 2]) << 8 | s[at + 3];
}

// A reader for the PNGs encode_png writes (8-bit RGB, one IDAT, filters None/Sub/Up), checking
// every chunk's CRC: returns the pixels.
Image decode_png(const std::vector<std::uint8_t>& png) {
    const std::uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    REQUIRE(png.size() > 8);
    REQUIRE(std::equal(signature, signature + 8, png.begin()));
    Image image;
    std::vector<std::uint8_t> idat;
    bool ended = false;
    for (std::size_t at = 8; at < png.size();) {
        const std::uint32_t size = get32(png, at);
        const std::string type(png.begin() + long(at) + 4, png.begin() + long(at) + 8);
        const std::uint8_t* data = png.data() + at + 8;
        CHECK(get32(png, at + 8 + size) == std::uint32_t(crc32(0L, png.data() + at + 4, size + 4)));
        if (type == "IHDR") {
            std::vector<std::uint8_t> h(data, data + size);
            image.width = int(get32(h, 0)), image.height = int(get32(h, 4));
            CHECK(h[8] == 8);
            CHECK(h[9] == 2);
        } else if (type == "IDAT") {
            idat.insert(idat.end(), data, data + size);
        } else if (type == "IEND") {
            ended = true;
        }
        at += 12 + size;
    }
    CHECK(ended);
    const std::size_t row = std::size_t(image.width) * 3;
    std::vector<std::uint8_t> raw((row + 1) * std::size_t(image.height));
    uLongf raw_size = raw.size();
    REQUIRE(uncompress(raw.data(), &raw_size, idat.data(), uLong(idat.size())) == Z_OK);
    REQUIRE(raw_size == raw.size());
    image.rgb.resize(row * std::size_t(image.height));
    for (int y = 0; y < image.height; ++y) {
        const std::uint8_t filter = raw[(row + 1) * std::size_t(y)];
        REQUIRE(filter <= 2);
        for (std::size_t k = 0; k < row; ++k) {
            const std::uint8_t x = raw[(row + 1) * std::size_t(y) + 1 + k];
            const std::size_t at = row * std::size_t(y) + k;
            const std::uint8_t a = filter == 1 && k >= 3 ? image.rgb[at - 3] : 0;
            const std::uint8_t b = filter == 2 && y > 0 ? image.rgb[at - row] : 0;
            image.rgb[at] = std::uint8_t(x + a + b);
        }
    }
    return image;
}

FaceId face_with_normal_z(const Brep& b, double z) {
    for (MeshFaceId t : b.mesh.triangle_ids()) {
        const auto& tri = b.mesh.triangles[t];
        if (b.mesh.points[tri[0]][2] == z && b.mesh.points[tri[1]][2] == z && b.mesh.points[tri[2]][2] == z)
            return b.mesh_face_face[t];
    }
    return FaceId();
}

bool dark(const Rgb& c) { return c[0] < 80 && c[1] < 80 && c[2] < 80; }

}  // namespace

TEST_CASE("view: the palette gives neighbouring TFs distinct colours", "[view]") {
    for (std::uint32_t f = 0; f < 64; ++f) {
        const Rgb c = face_colour(FaceId(f));
        CHECK(hue(c) >= 0);             // never grey: the hue survives shading
        CHECK(std::max({c[0], c[1], c[2]}) > 200);
        CHECK(hue_distance(hue(c), hue(face_colour(FaceId(f + 1)))) > 30);
    }
}

TEST_CASE("view: the cube along z shows its top TF, dark TEs and white around", "[view]") {
    const ExtractResult r = extract_surface(test::cube());
    const Brep& b = r.brep;
    REQUIRE(b.num_faces() == 6);
    const Image image = render_brep(b, {.view = "z", .width = 200, .height = 160});
    REQUIRE(image.width == 200);
    REQUIRE(image.height == 160);

    const FaceId top = face_with_normal_z(b, 1);
    REQUIRE(top.valid());
    const auto centre = image.pixel({0.5, 0.5, 1});
    CHECK(centre[0] == Approx(100));
    CHECK(centre[1] == Approx(80));
    const Rgb c = image.at(100, 80);
    const Rgb palette = face_colour(top);
    CHECK(hue_distance(hue(c), hue(palette)) < 3);
    // Seen head-on the top is fully lit: the palette colour itself.
    CHECK(c == palette);
    // The other TFs' colours are nowhere inside the square.
    for (FaceId f : b.face_ids())
        if (f != top) CHECK(hue_distance(hue(image.at(100, 80)), hue(face_colour(f))) > 3);

    CHECK(image.at(0, 0) == kBackground);
    CHECK(image.at(199, 159) == kBackground);
    const auto corner = image.pixel({1, 1, 1});
    CHECK(image.at(std::min(199, int(corner[0]) + 4), int(corner[1])) == kBackground);

    // The TE along y = 0 at the top: a dark pixel where it projects, the face just inside not.
    const auto edge = image.pixel({0.5, 0, 1});
    bool found = false;
    for (int dy = -1; dy <= 1; ++dy) found = found || dark(image.at(int(edge[0]), int(edge[1]) + dy));
    CHECK(found);
    CHECK_FALSE(dark(image.at(int(edge[0]), int(edge[1]) - 8)));
    // A TV is a dot.
    const auto v = image.pixel({0, 0, 1});
    CHECK(dark(image.at(int(v[0]), int(v[1]))));
}

TEST_CASE("view: the other views see the face on their side", "[view]") {
    const Brep b = extract_surface(test::cube()).brep;
    const Image below = render_brep(b, {.view = "-z", .width = 100, .height = 100});
    const Rgb c = below.at(50, 50);
    CHECK(hue_distance(hue(c), hue(face_colour(face_with_normal_z(b, 0)))) < 3);
    const Image iso = render_brep(b, {.view = "iso", .width = 100, .height = 100});
    // Three faces are seen, each shaded by the same angle (1/sqrt 3) of the palette colour.
    const auto top = iso.pixel({0.5, 0.5, 1});
    const Rgb t = iso.at(int(top[0]), int(top[1]));
    const Rgb p = face_colour(face_with_normal_z(b, 1));
    const double shade = 0.35 + 0.65 / std::sqrt(3.0);
    for (int k = 0; k < 3; ++k) CHECK(std::abs(t[k] - p[k] * shade) <= 1);
    CHECK_THROWS_AS(render_brep(b, {.view = "up"}), InvalidInput);
    CHECK_THROWS_AS(render_brep(b, {.width = 4}), InvalidInput);
}

TEST_CASE("view: a flat square seen edge-on and an empty BRep draw without failing", "[view]") {
    //   3---2   a square in z = 0 (two triangles), seen from x: a line across the picture
    //   | / |
    //   0---1
    const Brep square = extract_surface(test::make_mesh({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 3}})).brep;
    const Image side = render_brep(square, {.view = "x", .width = 64, .height = 48});
    CHECK(std::isfinite(side.scale));
    CHECK(side.at(0, 0) == kBackground);
    CHECK(dark(side.at(32, 24)));  // the TEs along the square's rim, edge-on
    const Image empty = render_brep(Brep{}, {.width = 32, .height = 32});
    CHECK(std::all_of(empty.rgb.begin(), empty.rgb.end(), [](std::uint8_t c) { return c == 255; }));
}

TEST_CASE("view: the PNG decodes to the picture, the same bytes for any thread count", "[view]") {
    const SurfaceMesh mesh = test::box(4, 3, 2, {2, 1.5, 1});
    ExtractOptions one, two;
    one.threads = 1, two.threads = 2;
    const Image a = render_brep(extract_surface(mesh, one).brep, {.width = 120, .height = 90});
    const std::vector<std::uint8_t> png = encode_png(a);
    CHECK(png == encode_png(render_brep(extract_surface(mesh, two).brep, {.width = 120, .height = 90})));
    const Image back = decode_png(png);
    CHECK(back.width == 120);
    CHECK(back.height == 90);
    CHECK(back.rgb == a.rgb);

    const std::string path = std::string(MESHBREP_TEST_OUT) + "/test_view_box.png";
    write_png(path, a);
    std::ifstream in(path, std::ios::binary);
    const std::vector<std::uint8_t> file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    CHECK(file == png);
    std::FILE* part = std::fopen((path + ".part").c_str(), "rb");
    CHECK(part == nullptr);
    if (part) std::fclose(part);
    CHECK_THROWS_AS(write_png(std::string(MESHBREP_TEST_OUT) + "/no/such/dir/x.png", a), IoError);
}
