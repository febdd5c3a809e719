// Reads one JSON object of a case, key by key, checking each value against its rule.
//
// Every key read is recorded, so the keys left over at finish() are reported as unknown;
// every value used (the one given, or the default) is written into `filled`, so the
// filled-in case names every default and re-parses to the same case. Nothing stops at the
// first error: each read records what it finds in `errors` and returns std::nullopt, and
// the caller carries on to the next key.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "api/errors.h"

namespace aeroel::api {

// A closed, open or half-open interval of admissible numbers.
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  bool min_inclusive = true;
  double max = std::numeric_limits<double>::infinity();
  bool max_inclusive = true;

  static Range any() { return {}; }
  static Range positive() { return {0.0, false}; }
  static Range non_negative() { return {0.0, true}; }
  bool contains(double x) const;
  // "must be > 0", "must be >= 0", "must be in (0, 0.01]".
  std::string rule() const;
};

enum class Presence { Required, Optional };

class ObjectReader {
 public:
  // `object`, `errors` and `filled_root` must outlive the reader. The used values go to
  // the object at `at` inside `filled_root`, found afresh on each write because inserting
  // into an ordered_json object moves its elements.
  ObjectReader(const Json& object, std::string path, Errors& errors, Json& filled_root,
               Json::json_pointer at = Json::json_pointer());

  std::optional<double> number(std::string_view key, Range range,
                               std::optional<double> fallback = std::nullopt);
  // A number, or null for "none"; the fallback when missing is null.
  std::optional<std::optional<double>> number_or_null(std::string_view key, Range range);
  std::optional<long> integer(std::string_view key, long min,
                              std::optional<long> fallback = std::nullopt);
  std::optional<bool> boolean(std::string_view key, bool fallback);
  std::optional<std::string> string(std::string_view key,
                                    std::optional<std::string> fallback = std::nullopt);
  // A string from a fixed list.
  std::optional<std::string> choice(std::string_view key, const std::vector<std::string>& valid,
                                    std::optional<std::string> fallback = std::nullopt);
  // A point or vector given as [x, y].
  std::optional<Eigen::Vector2d> vector2(std::string_view key,
                                         std::optional<Eigen::Vector2d> fallback = std::nullopt);

  // Any JSON value, checked by the caller; recorded as known and copied into `filled` as
  // given. nullptr when missing.
  const Json* raw(std::string_view key);

  // A nested object. A missing optional object reads as {} so that its defaults are filled.
  std::optional<ObjectReader> object(std::string_view key, Presence presence);
  // An array of objects, empty when missing and optional; one reader per element that is an
  // object (the others are reported).
  std::vector<ObjectReader> objects(std::string_view key, Presence presence);

  // Reports every key that no read asked for.
  void finish();

  // Records a rule violated by the value at `key` (cross-field rules use it too).
  void error(std::string_view key, std::string rule);
  std::string path(std::string_view key) const;
  // The value given at `key`, or null.
  const Json& given(std::string_view key) const;
  Json& filled() { return (*root_)[at_]; }

 private:
  const Json* find(std::string_view key);

  void fill(std::string_view key, Json value);

  // A missing key: its fallback, written into `filled`, or a "required" error.
  template <class T>
  std::optional<T> missing(std::string_view key, const std::optional<T>& fallback) {
    if (!fallback) {
      error(key, "required");
      return std::nullopt;
    }
    fill(key, *fallback);
    return fallback;
  }

  const Json* object_;
  std::string path_;
  Errors* errors_;
  Json* root_;
  Json::json_pointer at_;
  std::vector<std::string> known_;
};

// A case name becomes a directory (out/<name>): 1 to 64 of A-Z a-z 0-9 . _ -, not
// starting with a dot, so that it cannot climb out of it.
bool valid_case_name(const std::string& name);
inline constexpr const char* kCaseNameRule =
    "must be 1 to 64 of the characters A-Z a-z 0-9 . _ - and not start with .";

// "name" of a case (the fallback when missing), checked against valid_case_name into `name`.
void read_case_name(ObjectReader& top, std::string_view fallback, std::string& name);

// Formats a number the way the error messages show coordinates: shortest, e.g. 1, 0.5, 1e-06.
std::string format_number(double x);

}  // namespace aeroel::api
