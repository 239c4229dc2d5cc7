// Stand-in for surface_from_soup (io-surface branch) so that extract_soup links before it lands.
// src/surface_brep.cmake compiles this file only while src/surface_from_soup.cpp does not exist.
#include "meshbrep/errors.hpp"
#include "meshbrep/surface_from_soup.hpp"

namespace meshbrep {

SoupResult surface_from_soup(const PolygonSoup&, const WeldOptions&) { throw InvalidInput("surface_from_soup pending"); }

}  // namespace meshbrep
