#include "api/overrides.h"

#include <algorithm>
#include <charconv>
#include <initializer_list>
#include <string>
#include <variant>
#include <vector>

namespace aeroel::api {

namespace {

using Step = std::variant<std::string, std::size_t>;  // an object key or an array index

// Splits "a.b[2].c" into {"a", "b", 2, "c"}; nothing on a malformed path.
std::optional<std::vector<Step>> split_path(std::string_view path) {
  std::vector<Step> steps;
  std::size_t i = 0;
  while (i < path.size()) {
    const std::size_t key_end = path.find_first_of(".[", i);
    const std::string_view key = path.substr(i, key_end - i);
    if (key.empty()) return std::nullopt;
    steps.emplace_back(std::string(key));
    i = key_end == std::string_view::npos ? path.size() : key_end;
    while (i < path.size() && path[i] == '[') {
      const std::size_t close = path.find(']', i);
      if (close == std::string_view::npos) return std::nullopt;
      std::size_t index = 0;
      const char* first = path.data() + i + 1;
      const char* last = path.data() + close;
      const auto [end, ec] = std::from_chars(first, last, index);
      if (ec != std::errc() || end != last || first == last) return std::nullopt;
      steps.emplace_back(index);
      i = close + 1;
    }
    if (i < path.size()) {
      if (path[i] != '.') return std::nullopt;
      ++i;
      if (i == path.size()) return std::nullopt;
    }
  }
  if (steps.empty()) return std::nullopt;
  return steps;
}

// Appending instead of chaining operator+ also dodges a GCC 12 -Wrestrict false positive.
std::string concat(std::initializer_list<std::string_view> parts) {
  std::string out;
  for (std::string_view part : parts) out += part;
  return out;
}

Json value_from_text(std::string_view text) {
  try {
    return Json::parse(text);
  } catch (const Json::exception&) {
    return Json(std::string(text));
  }
}

}  // namespace

std::optional<FieldError> apply_override(Json& document, std::string_view path, Json value) {
  const std::string where(path);
  const std::optional<std::vector<Step>> steps = split_path(path);
  if (!steps) {
    return FieldError{where, value, "not a valid path (keys separated by '.', indices as [i])"};
  }
  Json* node = &document;
  for (std::size_t i = 0; i < steps->size(); ++i) {
    const Step& step = (*steps)[i];
    if (const std::string* key = std::get_if<std::string>(&step)) {
      if (!node->is_object()) {
        return FieldError{where, value,
                          concat({"cannot look up key '", *key, "' in a ", node->type_name()})};
      }
      if (!node->contains(*key)) {
        // Missing keys become objects along the way; a missing array cannot be indexed, and
        // nothing is created unless the whole path can be.
        const auto index = std::find_if(steps->begin() + static_cast<long>(i), steps->end(),
                                        [](const Step& s) { return s.index() == 1; });
        if (index != steps->end()) {
          return FieldError{where, value,
                            concat({"cannot take index [",
                                    std::to_string(std::get<std::size_t>(*index)), "]: '",
                                    *key, "' does not exist"})};
        }
      }
      node = &(*node)[*key];
      if (node->is_null() && i + 1 < steps->size()) *node = Json::object();
    } else {
      const std::size_t index = std::get<std::size_t>(step);
      if (!node->is_array()) {
        return FieldError{where, value,
                          concat({"cannot take index [", std::to_string(index), "] of a ",
                                  node->type_name()})};
      }
      if (index >= node->size()) {
        return FieldError{where, value,
                          concat({"index ", std::to_string(index),
                                  " is out of range (the array has ", std::to_string(node->size()),
                                  " elements)"})};
      }
      node = &(*node)[index];
    }
  }
  *node = std::move(value);
  return std::nullopt;
}

std::optional<FieldError> apply_assignment(Json& document, std::string_view assignment) {
  const std::size_t equals = assignment.find('=');
  if (equals == std::string_view::npos) {
    return FieldError{std::string(assignment), nullptr, "must be path=value"};
  }
  return apply_override(document, assignment.substr(0, equals),
                        value_from_text(assignment.substr(equals + 1)));
}

Errors apply_overrides(Json& document, const Json& overrides) {
  if (!overrides.is_object()) return {FieldError{"overrides", overrides, "must be an object"}};
  Errors errors;
  for (auto it = overrides.begin(); it != overrides.end(); ++it) {
    if (auto error = apply_override(document, it.key(), it.value())) errors.push_back(*error);
  }
  return errors;
}

}  // namespace aeroel::api
