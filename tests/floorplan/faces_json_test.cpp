#include "floorplan/faces_json.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace mvp {
namespace {

TEST(FacesJson, SchemaRoundTrip) {
  WallFace f;
  f.id = 3, f.wall_class = WallClass::Column, f.p0 = {1, 2}, f.p1 = {3, 2}, f.normal = {0, -1};
  const auto doc = facesToJson({f}, RegistrationSummary{50.91, 3.27, 0.0, 0.99});
  EXPECT_EQ(doc["frame"], "plan");
  EXPECT_DOUBLE_EQ(doc["registration"]["dx_m"].get<double>(), 50.91);
  EXPECT_EQ(doc["faces"][0]["class"], "column");
  const auto back = facesFromJson(doc, "doc");
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].id, 3);
  EXPECT_TRUE(back[0].p1.isApprox(f.p1));
  EXPECT_FALSE(facesToJson({f}, std::nullopt).contains("registration"));
}

TEST(FacesJson, MalformedDocumentsAreErrors) {
  EXPECT_THROW(facesFromJson(nlohmann::json::array(), "d"), Error);
  EXPECT_THROW(facesFromJson({{"faces", {{{"id", 1}, {"class", "roof"}}}}}, "d"), Error);
  EXPECT_THROW(facesFromJson({{"faces", {{{"id", 1}, {"class", "interior"}, {"p0", {1}}}}}}, "d"), Error);
}

}  // namespace
}  // namespace mvp
