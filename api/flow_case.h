// The "flow" case kind: the steady Euler solution about an airfoil (solver/flow/,
// solver/grid/). Every quantity is in ARC2D's nondimensional units (method notes sec. 1:
// chord 1, freestream density and speed of sound 1) except angles, which carry _deg.
// docs/case-format.md documents every key; api/case.schema.json holds the same format.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "api/errors.h"
#include "solver/flow/euler_solver.h"
#include "solver/grid/airfoil.h"
#include "solver/grid/ogrid.h"

namespace aeroel::api {

struct FlowCase {
  static constexpr std::string_view kind = "flow";

  std::string name;
  Json filled;  // the case with every default written out
  std::string airfoil_label;  // "NACA 0012" or "coordinates (N points)"
  std::vector<grid::Vec2> airfoil_points;  // Selig order
  grid::OGridSettings grid;
  flow::FlowConditions conditions;
  flow::SteadySettings settings;

  grid::Airfoil airfoil() const { return grid::Airfoil(airfoil_points); }
};

// Every violated rule, or the case.
Result<FlowCase> parse_flow_case(const Json& document);

// Limits that keep one job within reason.
inline constexpr long kMaxGridPoints = 400000;
inline constexpr long kMaxFlowIterations = 200000;

// Checks of airfoil coordinates in Selig order (used by the parser; exposed for tests):
// an empty string when they are acceptable, else the rule they break.
std::string airfoil_coordinates_problem(const std::vector<grid::Vec2>& points);

}  // namespace aeroel::api
