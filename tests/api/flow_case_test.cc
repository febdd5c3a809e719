// Unit tests of the "flow" case kind: defaults and round trip, each validation rule of the
// airfoil coordinates, and the VTK grid text's structure.
#include "api/flow_case.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "api/flow_results.h"

namespace aeroel::api {
namespace {

Json minimal_case() {
  return Json::parse(R"({"kind": "flow", "airfoil": {"naca": "0012"},
                         "flow": {"mach": 0.8, "alpha_deg": 1.25}})");
}

bool has_error(const Errors& errors, const std::string& path, const std::string& rule_part) {
  for (const FieldError& e : errors) {
    if (e.path == path && e.rule.find(rule_part) != std::string::npos) return true;
  }
  return false;
}

std::vector<grid::Vec2> naca0012_points() { return grid::naca4("0012", 41).points(); }

Json coordinates_json(const std::vector<grid::Vec2>& points) {
  Json a = Json::array();
  for (const grid::Vec2& p : points) a.push_back({p.x(), p.y()});
  return a;
}

TEST(FlowCase, DefaultsAreFilledAndRoundTrip) {
  const Result<FlowCase> parsed = parse_flow_case(minimal_case());
  ASSERT_TRUE(parsed.ok()) << to_string(parsed.errors().front());
  const FlowCase& c = parsed.value();
  EXPECT_EQ(c.grid.nj, 148);
  EXPECT_EQ(c.grid.nk, 51);
  EXPECT_DOUBLE_EQ(c.conditions.gamma, 1.4);
  EXPECT_NEAR(c.conditions.alpha_rad, 1.25 * std::numbers::pi / 180.0, 1e-15);
  EXPECT_EQ(c.filled["numerics"]["kappa4"], 0.01);
  EXPECT_EQ(c.filled["motion"]["type"], "steady");
  const Result<FlowCase> again = parse_flow_case(c.filled);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again.value().filled.dump(), c.filled.dump());
}

TEST(FlowCase, ReportsEveryViolatedRule) {
  Json d = minimal_case();
  d["flow"]["mach"] = 1.2;
  d["flow"]["alpha_deg"] = "two";
  d["grid"] = {{"points_around", 147}, {"spacing", 1}};
  d["numerics"] = {{"kappa2", -1}};
  const Result<FlowCase> parsed = parse_flow_case(d);
  ASSERT_FALSE(parsed.ok());
  const Errors& e = parsed.errors();
  EXPECT_TRUE(has_error(e, "flow.mach", "must be in (0, 0.95]"));
  EXPECT_TRUE(has_error(e, "flow.alpha_deg", "must be a number"));
  EXPECT_TRUE(has_error(e, "grid.points_around", "even"));
  EXPECT_TRUE(has_error(e, "grid.spacing", "unknown key"));
  EXPECT_TRUE(has_error(e, "numerics.kappa2", "must be >= 0"));
}

TEST(FlowCase, AirfoilNeedsExactlyOneDescription) {
  Json d = minimal_case();
  d["airfoil"]["coordinates"] = coordinates_json(naca0012_points());
  EXPECT_TRUE(has_error(parse_flow_case(d).errors(), "airfoil", "exactly one"));
  d["airfoil"] = Json::object();
  EXPECT_TRUE(has_error(parse_flow_case(d).errors(), "airfoil", "exactly one"));
  d["airfoil"] = {{"naca", "12"}};
  EXPECT_TRUE(has_error(parse_flow_case(d).errors(), "airfoil.naca", "4-digit"));
}

TEST(FlowCase, AcceptsCoordinatesInSeligOrder) {
  Json d = minimal_case();
  d["airfoil"] = {{"coordinates", coordinates_json(naca0012_points())}};
  const Result<FlowCase> parsed = parse_flow_case(d);
  ASSERT_TRUE(parsed.ok()) << to_string(parsed.errors().front());
  EXPECT_EQ(parsed.value().airfoil_points.size(), naca0012_points().size());
}

TEST(FlowCase, RejectsBadCoordinates) {
  const std::vector<grid::Vec2> good = naca0012_points();
  EXPECT_EQ(airfoil_coordinates_problem(good), "");
  EXPECT_NE(airfoil_coordinates_problem({good.begin(), good.begin() + 10}).find("at least 20"),
            std::string::npos);
  std::vector<grid::Vec2> open = good;
  open.back().y() += 0.01;
  EXPECT_NE(airfoil_coordinates_problem(open).find("closed"), std::string::npos);
  std::vector<grid::Vec2> reversed(good.rbegin(), good.rend());
  EXPECT_NE(airfoil_coordinates_problem(reversed).find("Selig order"), std::string::npos);
  std::vector<grid::Vec2> nan = good;
  nan[5].x() = std::nan("");
  EXPECT_NE(airfoil_coordinates_problem(nan).find("finite"), std::string::npos);
  std::vector<grid::Vec2> crossed = good;
  std::swap(crossed[10], crossed[30]);  // an upper point moved to the lower surface
  EXPECT_NE(airfoil_coordinates_problem(crossed).find("self-intersecting"), std::string::npos);
}

TEST(FlowResults, GridVtsHasOnePointPerNodeOfTheClosedRing) {
  grid::OGridSettings s;
  s.nj = 16;
  s.nk = 6;
  const grid::StructuredGrid g = grid::make_ogrid(grid::naca4("0012"), s);
  const std::string text = grid_vts(g);
  EXPECT_NE(text.find("WholeExtent=\"0 16 0 5 0 0\""), std::string::npos);
  // 17 x 6 points of 3 coordinates: count the lines between <DataArray ...> and </DataArray>.
  const size_t begin = text.find(">\n", text.find("<DataArray")) + 2;
  const size_t end = text.find("</DataArray>");
  EXPECT_EQ(std::count(text.begin() + begin, text.begin() + end, '\n'), 17 * 6);
}

}  // namespace
}  // namespace aeroel::api
