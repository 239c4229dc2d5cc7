// MAKE_TE / TVs and MAKE_TL on the paper's examples, with counts argued from the geometry.
#include <catch2/catch.hpp>

#include "meshbrep/extract.hpp"
#include "test_support.hpp"

using namespace meshbrep;

TEST_CASE("cube: 6 TF, 12 TE, 8 TV, 6 TL", "[edges]") {
    auto r = extract_surface(test::cube());
    REQUIRE(r.verify.ok());
    CHECK(summary(r.brep) == Summary{.tv = 8, .te = 12, .tl = 6, .tf = 6});
}
