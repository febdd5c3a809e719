// Validation errors and the either-a-value-or-every-error result of the api boundary.
//
// Bad input is rejected before a job exists, with every violated rule listed by field path,
// offending value and constraint (house style, "Errors"): `members[0].EA_N = -3: must be > 0`.
#pragma once

#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

namespace aeroel::api {

// Insertion-ordered, so that a filled-in case and a summary list their keys in the
// documented order rather than alphabetically.
using Json = nlohmann::ordered_json;

struct FieldError {
  std::string path;  // e.g. "members[0].EA_N"; "(document)" for the whole input
  Json value;        // the offending value, null when the key is missing
  std::string rule;  // e.g. "must be > 0", "required", "unknown key"
};

// `value` as compact JSON text of at most `max_chars` (cut with "..."), bytes that are not
// UTF-8 replaced: how a message quotes what a client sent, whatever it sent.
std::string quoted(const Json& value, std::size_t max_chars);

// "path = value: rule", or "path: rule" when there is no value to show.
std::string to_string(const FieldError& error);

using Errors = std::vector<FieldError>;

// Either a value or the non-empty list of every violated rule.
template <class T>
class Result {
 public:
  Result(T value) : content_(std::move(value)) {}
  Result(Errors errors) : content_(std::move(errors)) {}
  Result(FieldError error) : content_(Errors{std::move(error)}) {}

  bool ok() const { return std::holds_alternative<T>(content_); }
  const T& value() const& { return std::get<T>(content_); }
  T& value() & { return std::get<T>(content_); }
  T&& value() && { return std::get<T>(std::move(content_)); }
  const Errors& errors() const { return std::get<Errors>(content_); }

 private:
  std::variant<T, Errors> content_;
};

}  // namespace aeroel::api
