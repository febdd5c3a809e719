// Overrides of single values in a case document, before it is parsed: the CLI's
// `--set time.dt_s=0.05` and the service's {"preset": ..., "overrides": {"time.dt_s": 0.05}}.
//
// A path is keys separated by dots, each optionally followed by [i] indices:
// `members[0].EA_N`, `loads[1].at_m[0]`. Missing object keys along the path are created
// (so `newton.tolerance` works on a case without "newton"); array indices must exist.
// The result is then validated like any case, so an override cannot smuggle in a bad value.
#pragma once

#include <optional>
#include <string_view>

#include "api/errors.h"

namespace aeroel::api {

// Sets the value at `path`; an error names the path and what was wrong with it.
std::optional<FieldError> apply_override(Json& document, std::string_view path, Json value);

// "path=value": the value is read as JSON, and as a string when it is not JSON
// (`integrator=trapezoidal`).
std::optional<FieldError> apply_assignment(Json& document, std::string_view assignment);

// Every entry of an {"path": value, ...} object; the errors of all that failed.
Errors apply_overrides(Json& document, const Json& overrides);

}  // namespace aeroel::api
