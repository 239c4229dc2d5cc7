// The software rasterizer of `extract --png`: an orthographic camera fitted to the bounding box,
// the triangles z-buffered (pixel centres, edge functions) in their TF's palette colour with
// Lambert shading by the angle to the view, then the TEs as lines and the TVs as dots, each drawn
// where it is not behind the surface by more than a small tolerance. Triangles go in MF order and
// a nearer one wins only when strictly nearer: the same pixels for any thread count or machine.
// O(width * height + #MF * pixels per triangle + #ME * line length).
#include <algorithm>
#include <cmath>
#include <limits>

#include "meshbrep/errors.hpp"
#include "meshbrep/view.hpp"
#include "util/vec3.hpp"

namespace meshbrep {

Point view_direction(const std::string& view) {
    const double r = 1 / std::sqrt(3.0);
    if (view == "iso") return {r, r, r};
    if (view == "x") return {1, 0, 0};
    if (view == "y") return {0, 1, 0};
    if (view == "z") return {0, 0, 1};
    if (view == "-x") return {-1, 0, 0};
    if (view == "-y") return {0, -1, 0};
    if (view == "-z") return {0, 0, -1};
    throw InvalidInput("unknown view '" + view + "' (use iso, x, y, z, -x, -y or -z)");
}

std::array<double, 2> Image::pixel(const Point& p) const {
    return {cx + dot(p, right) * scale, cy - dot(p, up) * scale};
}

namespace {

Point unit(const Point& a) {
    const double n = norm(a);
    return n > 0 ? mul(a, 1 / n) : a;
}

struct Canvas {
    Image& image;
    std::vector<float> depth;  // toward the camera: larger is nearer
    void put(int x, int y, const Rgb& c) {
        const std::size_t k = (std::size_t(y) * std::size_t(image.width) + std::size_t(x)) * 3;
        image.rgb[k] = c[0], image.rgb[k + 1] = c[1], image.rgb[k + 2] = c[2];
    }
    float& z(int x, int y) { return depth[std::size_t(y) * std::size_t(image.width) + std::size_t(x)]; }
};

struct Screen {
    double x, y, z;
};

void fill_triangle(Canvas& canvas, const Screen (&v)[3], const Rgb& colour) {
    const double area = (v[1].x - v[0].x) * (v[2].y - v[0].y) - (v[1].y - v[0].y) * (v[2].x - v[0].x);
    if (area == 0) return;  // seen edge-on
    const int w = canvas.image.width, h = canvas.image.height;
    const int x0 = std::max(0, int(std::floor(std::min({v[0].x, v[1].x, v[2].x}))));
    const int x1 = std::min(w - 1, int(std::ceil(std::max({v[0].x, v[1].x, v[2].x}))));
    const int y0 = std::max(0, int(std::floor(std::min({v[0].y, v[1].y, v[2].y}))));
    const int y1 = std::min(h - 1, int(std::ceil(std::max({v[0].y, v[1].y, v[2].y}))));
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
            const double px = x + 0.5, py = y + 0.5;
            double b[3];
            for (int i = 0; i < 3; ++i) {
                const Screen& a = v[(i + 1) % 3];
                const Screen& c = v[(i + 2) % 3];
                b[i] = ((c.x - a.x) * (py - a.y) - (c.y - a.y) * (px - a.x)) / area;
            }
            if (b[0] < 0 || b[1] < 0 || b[2] < 0) continue;
            const float z = float(b[0] * v[0].z + b[1] * v[1].z + b[2] * v[2].z);
            if (z > canvas.z(x, y)) {
                canvas.z(x, y) = z;
                canvas.put(x, y, colour);
            }
        }
}

// A square of side 2r+1 pixels around (x, y), where the surface is not nearer than z + tolerance.
void stamp(Canvas& canvas, double x, double y, double z, int r, double tolerance, const Rgb& colour, bool round) {
    const int cx = int(std::floor(x)), cy = int(std::floor(y));
    for (int dy = -r; dy <= r; ++dy)
        for (int dx = -r; dx <= r; ++dx) {
            if (round && dx * dx + dy * dy > r * r) continue;
            const int px = cx + dx, py = cy + dy;
            if (px < 0 || py < 0 || px >= canvas.image.width || py >= canvas.image.height) continue;
            if (canvas.z(px, py) > z + tolerance) continue;
            canvas.put(px, py, colour);
        }
}

}  // namespace

Image render_brep(const Brep& brep, const RenderOptions& options) {
    if (options.width < 16 || options.height < 16 || options.width > 16384 || options.height > 16384)
        throw InvalidInput("picture size must be 16 to 16384 pixels a side");
    Image image;
    image.width = options.width, image.height = options.height;
    image.rgb.resize(std::size_t(image.width) * std::size_t(image.height) * 3);
    for (std::size_t k = 0; k < image.rgb.size(); k += 3)
        image.rgb[k] = kBackground[0], image.rgb[k + 1] = kBackground[1], image.rgb[k + 2] = kBackground[2];

    const Point eye = view_direction(options.view);
    const Point up_world = std::abs(eye[2]) > 0.99 ? Point{0, 1, 0} : Point{0, 0, 1};
    const Point forward = mul(eye, -1);
    image.eye = eye;
    image.right = unit(cross(forward, up_world));
    image.up = cross(image.right, forward);

    const auto& points = brep.mesh.points;
    Point lo{0, 0, 0}, hi{0, 0, 0};
    if (points.size() > 0) {
        lo = hi = points[MeshVertexId(0)];
        for (MeshVertexId v : points.ids())
            for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], points[v][k]), hi[k] = std::max(hi[k], points[v][k]);
    }
    // Fit the projection of the box's 8 corners, with a margin.
    double umin = std::numeric_limits<double>::max(), umax = -umin, vmin = umin, vmax = -umin;
    for (int c = 0; c < 8; ++c) {
        const Point p{(c & 1) ? hi[0] : lo[0], (c & 2) ? hi[1] : lo[1], (c & 4) ? hi[2] : lo[2]};
        const double u = dot(p, image.right), v = dot(p, image.up);
        umin = std::min(umin, u), umax = std::max(umax, u), vmin = std::min(vmin, v), vmax = std::max(vmax, v);
    }
    const double margin = 0.06;
    // A flat extent (a plane seen edge-on, a single point) does not limit the scale.
    const double du = umax - umin, dv = vmax - vmin, inf = std::numeric_limits<double>::infinity();
    image.scale = std::min(du > 0 ? image.width * (1 - 2 * margin) / du : inf,
                           dv > 0 ? image.height * (1 - 2 * margin) / dv : inf);
    if (!std::isfinite(image.scale) || !(image.scale > 0)) image.scale = 1;
    image.cx = image.width / 2.0 - (umin + umax) / 2 * image.scale;
    image.cy = image.height / 2.0 + (vmin + vmax) / 2 * image.scale;

    Canvas canvas{image, std::vector<float>(std::size_t(image.width) * std::size_t(image.height),
                                            -std::numeric_limits<float>::infinity())};
    auto screen = [&](MeshVertexId v) {
        const Point& p = points[v];
        const auto xy = image.pixel(p);
        return Screen{xy[0], xy[1], dot(p, eye)};
    };
    for (MeshFaceId t : brep.mesh.triangle_ids()) {
        const auto& tri = brep.mesh.triangles[t];
        const Point n = unit(cross(sub(points[tri[1]], points[tri[0]]), sub(points[tri[2]], points[tri[0]])));
        const double shade = 0.35 + 0.65 * std::abs(dot(n, eye));
        const Rgb base = face_colour(brep.mesh_face_face[t]);
        const Rgb colour{std::uint8_t(std::lround(base[0] * shade)), std::uint8_t(std::lround(base[1] * shade)),
                         std::uint8_t(std::lround(base[2] * shade))};
        const Screen s[3] = {screen(tri[0]), screen(tri[1]), screen(tri[2])};
        fill_triangle(canvas, s, colour);
    }

    // Lines and dots: a width from the picture's size; hidden where the surface is nearer by more
    // than 1% of the box's diagonal (the faces along a TE are at its own depth).
    const double tolerance = 0.01 * norm(sub(hi, lo));
    const int r = std::max(0, std::min(image.width, image.height) / 600);
    for (EdgeId e : brep.edge_ids()) {
        const auto chain = brep.edge_chain[e];
        for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
            const Screen a = screen(chain[k]), b = screen(chain[k + 1]);
            const int steps = std::max(1, int(std::ceil(std::max(std::abs(b.x - a.x), std::abs(b.y - a.y)) * 2)));
            for (int i = 0; i <= steps; ++i) {
                const double t = double(i) / steps;
                stamp(canvas, a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t, a.z + (b.z - a.z) * t, r, tolerance,
                      kEdgeColour, false);
            }
        }
    }
    for (VertexId v : brep.vertex_ids()) {
        const Screen s = screen(brep.vertex_mesh_vertex[v]);
        stamp(canvas, s.x, s.y, s.z, r + 2, tolerance, kVertexColour, true);
    }
    return image;
}

}  // namespace meshbrep
