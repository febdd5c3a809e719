// The JSON Schema (draft 2020-12) of the case format, api/case.schema.json, embedded at
// build time so that the binary serves exactly the schema it was built with.
#pragma once

#include <string_view>

namespace aeroel::api {

std::string_view case_schema();

}  // namespace aeroel::api
