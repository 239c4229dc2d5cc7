// --features-from: the reference read and extracted, its BRep lent by node ids (features.hpp).
#include "cli/features.hpp"

#include "cli/memory.hpp"
#include "meshbrep/errors.hpp"
#include "meshbrep/features.hpp"

namespace meshbrep::cli {

void add_features_option(CLI::App* cmd, std::string& reference) {
    cmd->add_option("--features-from", reference,
                    "take the TFs, TEs and TVs from REF, a volume mesh with the same node ids (the undeformed mesh, "
                    "or the previous cycle's output), instead of from the crease and corner angles, which a large "
                    "deformation destroys: each boundary triangle takes the TF of REF's triangle on the same three "
                    "nodes, each edge the TE of the same two nodes, each TV its node")
        ->check(CLI::ExistingFile);
}

void lend_features(const std::string& reference, const std::string& input, MeshInput& in, const ReadOptions& read,
                   const ExtractOptions& options) {
    if (reference.empty()) return;
    if (!in.is_volume())
        throw InvalidInput(input + ": --features-from needs a volume mesh input (its node ids are what it shares with " +
                           reference + ")");
    MeshInput ref = read_input(reference, read);
    if (!ref.is_volume()) throw InvalidInput(reference + ": --features-from needs a volume mesh (node ids)");
    meshbrep::lend_features(std::get<VolumeMesh>(in.mesh), input, std::get<VolumeMesh>(ref.mesh), reference, options);
}

std::string features_line(const ExtractResult& result, const ExtractOptions& options) {
    if (result.features != "angles") return "features: from " + result.features;
    auto deg = [](double d) {
        char b[32];
        std::snprintf(b, sizeof b, "%g", d);
        return std::string(b);
    };
    return "features: by angles (crease " + deg(options.crease_deg) + " deg, corner " + deg(options.corner_deg) + " deg)";
}

}  // namespace meshbrep::cli
