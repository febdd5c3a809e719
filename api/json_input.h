// JSON text from a client, to a document: RFC 8259 strictly, plus the limits a service
// needs. A document nested deeper than kMaxJsonDepth is refused while it is parsed (every
// later step that walks it, printing an error included, recurses), so is an object that
// gives a key twice (RFC 8259 leaves the meaning open; nlohmann would keep the last), and
// so is anything after the value, a NUL byte included (nlohmann stops at one).
#pragma once

#include <string_view>

#include "api/errors.h"

namespace aeroel::api {

constexpr int kMaxJsonDepth = 64;

// One error at "(document)" naming the byte where parsing stopped and why.
Result<Json> parse_json_text(std::string_view text);

}  // namespace aeroel::api
