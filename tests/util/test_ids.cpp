#include <catch2/catch.hpp>

#include "meshbrep/ids.hpp"

using namespace meshbrep;

TEST_CASE("CSR rows keep their items and sizes", "[core]") {
    CsrList<FaceId, int> rows;
    rows.push_row(std::vector<int>{1, 2, 3});
    rows.push_row(std::vector<int>{});
    rows.push_item(7);
    auto id = rows.close_row();
    REQUIRE(rows.size() == 3);
    CHECK(id == FaceId(2));
    CHECK(rows.row_size(FaceId(0)) == 3);
    CHECK(rows[FaceId(1)].empty());
    CHECK(rows[FaceId(2)][0] == 7);
}

TEST_CASE("default ids are invalid, constructed ids are valid", "[core]") {
    CHECK_FALSE(EdgeId().valid());
    CHECK(EdgeId(0).valid());
    CHECK(EdgeId(1) < EdgeId(2));
}
