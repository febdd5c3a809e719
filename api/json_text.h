// JSON text for people: objects indented, arrays of plain values kept on one line
// ("at_m": [6, 0]), numbers exactly as nlohmann writes them, so the text re-parses to the
// same document and printing that again gives the same text.
#pragma once

#include <string>

#include "api/errors.h"

namespace aeroel::api {

// Ends with a newline.
std::string pretty_json(const Json& value);

}  // namespace aeroel::api
