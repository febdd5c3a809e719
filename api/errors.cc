#include "api/errors.h"

namespace aeroel::api {

namespace {
// A long value (an unknown key holding a whole object, say) would bury the rule.
constexpr std::size_t kMaxValueChars = 80;
}  // namespace

std::string to_string(const FieldError& error) {
  if (error.value.is_null()) return error.path + ": " + error.rule;
  std::string value = error.value.dump();
  if (value.size() > kMaxValueChars) value = value.substr(0, kMaxValueChars - 3) + "...";
  return error.path + " = " + value + ": " + error.rule;
}

}  // namespace aeroel::api
