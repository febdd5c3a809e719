#include "api/errors.h"

namespace aeroel::api {

namespace {
// A long value (an unknown key holding a whole object, say) would bury the rule.
constexpr std::size_t kMaxValueChars = 80;
}  // namespace

std::string quoted(const Json& value, std::size_t max_chars) {
  std::string text = value.dump(-1, ' ', false, Json::error_handler_t::replace);
  if (text.size() > max_chars) text = text.substr(0, max_chars - 3) + "...";
  return text;
}

std::string to_string(const FieldError& error) {
  if (error.value.is_null()) return error.path + ": " + error.rule;
  return error.path + " = " + quoted(error.value, kMaxValueChars) + ": " + error.rule;
}

}  // namespace aeroel::api
