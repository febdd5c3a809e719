#include "api/json_reader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace aeroel::api {

namespace {

const Json& null_json() {
  static const Json null;
  return null;
}

const Json& empty_object() {
  static const Json empty = Json::object();
  return empty;
}

}  // namespace

std::string format_number(double x) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", x);
  return buffer;
}

bool Range::contains(double x) const {
  const bool above = min_inclusive ? x >= min : x > min;
  const bool below = max_inclusive ? x <= max : x < max;
  return above && below;
}

std::string Range::rule() const {
  const bool has_min = std::isfinite(min), has_max = std::isfinite(max);
  if (has_min && has_max) {
    return std::string("must be in ") + (min_inclusive ? "[" : "(") + format_number(min) +
           ", " + format_number(max) + (max_inclusive ? "]" : ")");
  }
  if (has_min) return std::string("must be ") + (min_inclusive ? ">= " : "> ") + format_number(min);
  if (has_max) return std::string("must be ") + (max_inclusive ? "<= " : "< ") + format_number(max);
  return "must be a number";
}

ObjectReader::ObjectReader(const Json& object, std::string path, Errors& errors,
                           Json& filled_root, Json::json_pointer at)
    : object_(&object),
      path_(std::move(path)),
      errors_(&errors),
      root_(&filled_root),
      at_(std::move(at)) {
  filled() = Json::object();
}

std::string ObjectReader::path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

const Json& ObjectReader::given(std::string_view key) const {
  const auto it = object_->find(key);
  return it == object_->end() ? null_json() : *it;
}

void read_case_name(ObjectReader& top, std::string_view fallback, std::string& name) {
  if (const auto given = top.string("name", std::string(fallback))) {
    if (valid_case_name(*given)) {
      name = *given;
    } else {
      top.error("name", kCaseNameRule);
    }
  }
}

bool valid_case_name(const std::string& name) {
  if (name.empty() || name.size() > 64 || name.front() == '.') return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
           c == '.' || c == '_' || c == '-';
  });
}

const Json* ObjectReader::raw(std::string_view key) {
  const Json* v = find(key);
  if (v) fill(key, *v);
  return v;
}

const Json* ObjectReader::find(std::string_view key) {
  known_.emplace_back(key);
  const auto it = object_->find(key);
  return it == object_->end() ? nullptr : &*it;
}

void ObjectReader::fill(std::string_view key, Json value) {
  filled()[std::string(key)] = std::move(value);
}

void ObjectReader::error(std::string_view key, std::string rule) {
  errors_->push_back(FieldError{path(key), given(key), std::move(rule)});
}

std::optional<double> ObjectReader::number(std::string_view key, Range range,
                                           std::optional<double> fallback) {
  const Json* v = find(key);
  if (!v) return missing(key, fallback);
  if (!v->is_number()) {
    error(key, "must be a number");
    return std::nullopt;
  }
  const double x = v->get<double>();
  // Parsed text cannot hold NaN or infinity, but a document built in code can.
  if (!std::isfinite(x)) {
    error(key, "must be a finite number");
    return std::nullopt;
  }
  if (!range.contains(x)) {
    error(key, range.rule());
    return std::nullopt;
  }
  fill(key, *v);
  return x;
}

std::optional<std::optional<double>> ObjectReader::number_or_null(std::string_view key,
                                                                  Range range) {
  const Json* v = find(key);
  if (!v || v->is_null()) {
    fill(key, nullptr);
    return std::optional<double>();
  }
  if (!v->is_number()) {
    error(key, "must be a number or null");
    return std::nullopt;
  }
  known_.pop_back();  // number() records the key again
  const std::optional<double> x = number(key, range);
  if (!x) return std::nullopt;
  return std::optional<double>(*x);
}

std::optional<long> ObjectReader::integer(std::string_view key, long min,
                                          std::optional<long> fallback) {
  const Json* v = find(key);
  const std::string rule = "must be an integer >= " + std::to_string(min);
  if (!v) return missing(key, fallback);
  if (!v->is_number()) {
    error(key, rule);
    return std::nullopt;
  }
  const double x = v->get<double>();
  // 1e18 bounds the cast to long; no count here comes anywhere near it.
  if (!std::isfinite(x) || x != std::floor(x) || x < static_cast<double>(min) || x > 1e18) {
    error(key, rule);
    return std::nullopt;
  }
  const long n = static_cast<long>(x);
  fill(key, n);  // 3.0 is written as 3, which re-parses to the same case
  return n;
}

std::optional<bool> ObjectReader::boolean(std::string_view key, bool fallback) {
  const Json* v = find(key);
  if (!v) {
    fill(key, fallback);
    return fallback;
  }
  if (!v->is_boolean()) {
    error(key, "must be a boolean");
    return std::nullopt;
  }
  fill(key, *v);
  return v->get<bool>();
}

std::optional<std::string> ObjectReader::string(std::string_view key,
                                                std::optional<std::string> fallback) {
  const Json* v = find(key);
  if (!v) return missing(key, fallback);
  if (!v->is_string()) {
    error(key, "must be a string");
    return std::nullopt;
  }
  fill(key, *v);
  return v->get<std::string>();
}

std::optional<std::string> ObjectReader::choice(std::string_view key,
                                                const std::vector<std::string>& valid,
                                                std::optional<std::string> fallback) {
  const std::optional<std::string> s = string(key, std::move(fallback));
  if (!s) return std::nullopt;
  if (std::find(valid.begin(), valid.end(), *s) != valid.end()) return s;
  std::string rule = "must be one of:";
  for (std::size_t i = 0; i < valid.size(); ++i) rule += (i ? ", " : " ") + valid[i];
  error(key, rule);
  return std::nullopt;
}

std::optional<Eigen::Vector2d> ObjectReader::vector2(std::string_view key,
                                                     std::optional<Eigen::Vector2d> fallback) {
  const Json* v = find(key);
  if (!v) {
    if (!fallback) {
      error(key, "required");
      return std::nullopt;
    }
    fill(key, Json::array({fallback->x(), fallback->y()}));
    return fallback;
  }
  const bool shape = v->is_array() && v->size() == 2 && (*v)[0].is_number() && (*v)[1].is_number();
  if (!shape || !std::isfinite((*v)[0].get<double>()) || !std::isfinite((*v)[1].get<double>())) {
    error(key, "must be an array of 2 finite numbers [x, y]");
    return std::nullopt;
  }
  fill(key, *v);
  return Eigen::Vector2d((*v)[0].get<double>(), (*v)[1].get<double>());
}

std::optional<ObjectReader> ObjectReader::object(std::string_view key, Presence presence) {
  const Json* v = find(key);
  if (!v && presence == Presence::Required) {
    error(key, "required");
    return std::nullopt;
  }
  if (v && !v->is_object()) {
    error(key, "must be an object");
    return std::nullopt;
  }
  return ObjectReader(v ? *v : empty_object(), path(key), *errors_, *root_,
                      at_ / std::string(key));
}

std::vector<ObjectReader> ObjectReader::objects(std::string_view key, Presence presence) {
  std::vector<ObjectReader> readers;
  const Json* v = find(key);
  if (!v) {
    if (presence == Presence::Required) {
      error(key, "required");
    } else {
      fill(key, Json::array());
    }
    return readers;
  }
  if (!v->is_array()) {
    error(key, "must be an array");
    return readers;
  }
  fill(key, Json::array());
  const Json::json_pointer array_at = at_ / std::string(key);
  for (std::size_t i = 0; i < v->size(); ++i) {
    const std::string item_path = path(key) + "[" + std::to_string(i) + "]";
    if (!(*v)[i].is_object()) {
      errors_->push_back(FieldError{item_path, (*v)[i], "must be an object"});
      continue;
    }
    readers.emplace_back((*v)[i], item_path, *errors_, *root_, array_at / i);
  }
  return readers;
}

void ObjectReader::finish() {
  for (auto it = object_->begin(); it != object_->end(); ++it) {
    if (std::find(known_.begin(), known_.end(), it.key()) != known_.end()) continue;
    errors_->push_back(FieldError{path(it.key()), it.value(), "unknown key"});
  }
}

}  // namespace aeroel::api
