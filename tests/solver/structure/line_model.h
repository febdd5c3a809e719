// A straight beam from `start` to `end` in n equal elements, for the solver tests.
#pragma once

#include "solver/structure/beam_model.h"

namespace aeroel::structure::testing {

inline BeamModel line_model(const Vec2& start, const Vec2& end, int n, const BeamSection& section) {
  BeamModel model;
  for (int i = 0; i <= n; ++i) model.nodes.push_back(start + (end - start) * (double(i) / n));
  for (int i = 0; i < n; ++i) model.add_element(i, i + 1, section);
  return model;
}

inline BeamModel clamped_cantilever(double length, int n, const BeamSection& section) {
  BeamModel model = line_model(Vec2(0, 0), Vec2(length, 0), n, section);
  model.supports.push_back(Support{0, true, true, true});
  return model;
}

}  // namespace aeroel::structure::testing
