// --features-from: a reference mesh with the same node ids lends its BRep (features.hpp).
// O(extract of the reference).
#include "meshbrep/errors.hpp"
#include "meshbrep/features.hpp"

namespace meshbrep {

void lend_features(VolumeMesh& mesh, const std::string& input, const VolumeMesh& reference,
                   const std::string& reference_name, const ExtractOptions& options) {
    if (reference.points.size() != mesh.points.size())
        throw InvalidInput(input + ": has " + std::to_string(mesh.points.size()) + " nodes, " + reference_name + " has " +
                           std::to_string(reference.points.size()) + ": --features-from needs the same node ids");
    ExtractResult r;
    try {
        r = extract_volume(reference, options);
    } catch (const InvalidInput& e) {
        throw InvalidInput(reference_name + ": " + e.what());
    }
    if (!r.verify.ok())
        throw InvalidInput(reference_name + ": its BRep fails verification: " + r.verify.problems.front());
    mesh.features = features_of(r, reference_name);
}

}  // namespace meshbrep
