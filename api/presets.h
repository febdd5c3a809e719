// Built-in cases: the structural benchmarks of the method notes, section 7, the steady
// NACA 0012 flows of AGARD-AR-211 and the pitching NACA 0012 of AGARD-R-702 (the paper's
// Table 1).
#pragma once

#include <string_view>
#include <vector>

#include "api/errors.h"

namespace aeroel::api {

struct PresetInfo {
  std::string_view name;
  std::string_view description;  // one line
};

std::vector<PresetInfo> presets();

// The preset's case document, or an error listing the valid names.
Result<Json> preset(std::string_view name);

}  // namespace aeroel::api
