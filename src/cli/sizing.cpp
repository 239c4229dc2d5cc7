// The sizing options of `remesh` (sizing.hpp).
#include "cli/sizing.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <limits>

#include "meshbrep/errors.hpp"
#include "util/number_text.hpp"

namespace meshbrep::cli {

std::pair<Tag, double> parse_tag_value(const char* option, const char* what, const std::string& s) {
    const auto eq = s.find('=');
    try {
        if (eq == std::string::npos) throw std::invalid_argument(s);
        std::size_t u1 = 0, u2 = 0;
        const long tag = std::stol(s.substr(0, eq), &u1);
        const double v = std::stod(s.substr(eq + 1), &u2);
        if (u1 != eq || u2 != s.size() - eq - 1 || !(v > 0) || !std::isfinite(v)) throw std::invalid_argument(s);
        return {Tag(tag), v};
    } catch (const std::exception&) {
        throw CLI::ValidationError(option, std::string("expected TAG=") + what + " with a finite " + what + " > 0, got '" + s + "'");
    }
}

namespace {

CLI::Option* add_on_off(CLI::App* cmd, const char* name, std::string& value, const char* help) {
    return cmd->add_option(name, value, help)->check(CLI::IsMember({"on", "off"}));
}

}  // namespace

void add_sizing_options(CLI::App* cmd, SizingArgs& args) {
    cmd->add_option("--size", args.size,
                    "H or auto: remesh every TF to edge length H before TetGen (auto: the input's median edge "
                    "length), each TE resampled once and shared by the TFs it bounds, every TV kept; the BRep stays "
                    "the input's. With --region-size, the size of the regions it does not name");
    cmd->add_option("--region-size", args.region_size,
                    "TAG=H: the TFs bounding the regions with this tag are remeshed to H (a TF between two regions "
                    "takes the smaller size; repeat for several tags); implies --size auto for the others");
    args.hausdorff_option = cmd->add_option(
        "--hausdorff", args.hausdorff,
        "D > 0: each remeshed TF and TE stays within about D of the old surface: its size is capped by the "
        "largest curvature 1/R of its old triangles: a TE's pieces at most sqrt(8 D R) long (a chord's sagitta "
        "h^2 / (8 R) is D), a TF's edges about sqrt(6 D R) (a triangle's middle); without --size, --size auto");
    args.gradation_option = cmd->add_option(
        "--gradation", args.gradation,
        "G > 1 (default 2): the sizes of two TFs that share a TE differ by at most G; along a TE the pieces "
        "grow from a finer TV by about G from one to the next");
    args.volume_option =
        add_on_off(cmd, "--volume-sizing", args.volume_sizing,
                   "on (default) or off: with the surface remeshed, each region's maximum tet volume (TetGen's "
                   "region bound) is that of the regular tet of its size, H^3 / (6 sqrt 2); --max-volume, and "
                   "--region-max-volume for its tags, replace it");
    cmd->add_option("--size-field", args.size_field,
                    "NAME: a node field of the input (MSH $NodeData, VTU/VTK point data, one component, every "
                    "value > 0) as the target edge length at each point, graded by --gradation: a TF is refined "
                    "only where the field is small, each TE's pieces are at most its smallest value, and inside a "
                    "tet input TetGen's sizes are interpolated from it "
                    "(-m with the input as background mesh); remeshes the surface (--size auto unless given)");
    args.keep_option =
        add_on_off(cmd, "--keep-volumes", args.keep_volumes,
                   "on (default) or off: with the surface remeshed, the points inside each curved TF move "
                   "along their normals (one offset per TF, planes never) until every region has its old "
                   "volume back, which the chords of a curved face would otherwise cut");
}

Sizing parse_sizing(const SizingArgs& a) {
    Sizing s;
    if (!a.size.empty() && a.size != "auto") {
        std::size_t used = 0;
        try {
            s.size = std::stod(a.size, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used != a.size.size() || !(s.size > 0) || !std::isfinite(s.size))
            throw CLI::ValidationError("--size", "must be a length > 0 or auto, got '" + a.size + "'");
    }
    for (const auto& r : a.region_size) s.options.region_size.push_back(parse_tag_value("--region-size", "H", r));
    const bool hausdorff = a.hausdorff_option && a.hausdorff_option->count() > 0;
    if (hausdorff && !(a.hausdorff > 0 && std::isfinite(a.hausdorff)))
        throw CLI::ValidationError("--hausdorff", "the distance must be positive and finite, got " + fmt(a.hausdorff));
    if (!(a.gradation > 1 && std::isfinite(a.gradation)))
        throw CLI::ValidationError("--gradation", "the size ratio must be finite and greater than 1, got " + fmt(a.gradation));
    s.options.hausdorff = hausdorff ? a.hausdorff : 0;
    s.options.gradation = a.gradation;
    s.volumes = a.volume_sizing == "on";
    s.keep_volumes = a.keep_volumes == "on";
    s.size_field = a.size_field;
    s.remesh = !a.size.empty() || !a.region_size.empty() || hausdorff || !a.size_field.empty();
    if (!a.region_size.empty()) s.only_remesh = "--region-size";
    else if (hausdorff) s.only_remesh = "--hausdorff";
    else if (!a.size_field.empty()) s.only_remesh = "--size-field";
    else if (a.gradation_option && a.gradation_option->count()) s.only_remesh = "--gradation";
    else if (a.volume_option && a.volume_option->count()) s.only_remesh = "--volume-sizing";
    else if (a.keep_option && a.keep_option->count()) s.only_remesh = "--keep-volumes";
    return s;
}

std::string sizes_line(const Brep& brep, const SurfaceSizingOptions& options, const SurfaceSizes& sizes) {
    auto range = [](auto begin, auto end) {
        const auto [lo, hi] = std::minmax_element(begin, end);
        return lo == end ? std::string("-") : *lo == *hi ? fmt(*lo) : fmt(*lo) + " to " + fmt(*hi);
    };
    std::string line = "sizes: TF " + range(sizes.face_size.begin(), sizes.face_size.end()) + ", TE " +
                       range(sizes.edge_size.begin(), sizes.edge_size.end()) + " (base " + fmt(options.size) + ")";
    if (options.hausdorff > 0) {
        double kf = 0, ke = 0;
        for (double k : sizes.face_curvature) kf = std::max(kf, k);
        for (double k : sizes.edge_curvature) ke = std::max(ke, k);
        line += "; --hausdorff " + fmt(options.hausdorff) + " made " + std::to_string(sizes.faces_by_hausdorff) +
                " TFs and " + std::to_string(sizes.edges_by_hausdorff) + " TEs finer (smallest radius: TF " +
                (kf > 0 ? fmt(1 / kf) : std::string("flat")) + ", TE " + (ke > 0 ? fmt(1 / ke) : std::string("straight")) + ")";
    }
    line += "; --gradation " + fmt(sizes.gradation) + " made " + std::to_string(sizes.faces_by_gradation) + " of " +
            std::to_string(brep.num_faces()) + " TFs finer";
    return line;
}

}  // namespace meshbrep::cli
