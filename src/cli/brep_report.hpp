// The paper's summary box of a BRep (§10.4), printed by `meshbrep info`: totals, angle limits,
// orientability, per TR its tag, volume and shells, per TS closedness, chi, b, genus and its TFs.
#pragma once

#include <ostream>
#include <string>

#include "meshbrep/extract.hpp"
#include "meshbrep/read.hpp"

namespace meshbrep::cli {

// Writes the box for RESULT, extracted from NAME with OPTIONS.
void write_brep_report(std::ostream& out, const std::string& name, const ExtractResult& result,
                       const ExtractOptions& options);

// Extracts the BRep of IN (volume or surface path) and writes its box: the one call of `info`.
inline void report_brep(std::ostream& out, const MeshInput& in, const ExtractOptions& options) {
    ExtractResult result = in.is_volume() ? extract_volume(std::get<VolumeMesh>(in.mesh), options)
                                          : extract_soup(std::get<PolygonSoup>(in.mesh), options);
    write_brep_report(out, in.report.path, result, options);
}

}  // namespace meshbrep::cli
