#include "api/json_input.h"

#include <set>
#include <string>
#include <vector>

namespace aeroel::api {

namespace {

std::string without_exception_id(const char* what) {
  const std::string message = what;
  const auto close = message.find("] ");
  return close == std::string::npos ? message : message.substr(close + 2);
}

// Thrown out of the parser callback to end parsing with a rule of ours.
struct Refusal {
  std::string rule;
};

std::string key_path(const std::vector<std::string>& keys) {
  std::string path;
  for (const std::string& k : keys) path += (path.empty() || k == "[]" ? "" : ".") + k;
  return path;
}

}  // namespace

Result<Json> parse_json_text(std::string_view text) {
  if (const auto nul = text.find('\0'); nul != std::string_view::npos) {
    return FieldError{"(document)", nullptr,
                      "not valid JSON (byte " + std::to_string(nul + 1) + "): a NUL byte"};
  }
  // Per open object, the keys seen so far and the key being read; arrays add "[]".
  std::vector<std::set<std::string>> keys_seen;
  std::vector<std::string> path;
  std::vector<bool> is_object;
  const Json::parser_callback_t check = [&](int depth, Json::parse_event_t event, Json& parsed) {
    switch (event) {
      case Json::parse_event_t::object_start:
      case Json::parse_event_t::array_start:
        if (depth >= kMaxJsonDepth) {
          throw Refusal{"nested deeper than " + std::to_string(kMaxJsonDepth) + " levels at " +
                        (path.empty() ? std::string("the top") : key_path(path))};
        }
        is_object.push_back(event == Json::parse_event_t::object_start);
        if (is_object.back()) {
          keys_seen.emplace_back();
          path.emplace_back();
        } else {
          path.emplace_back("[]");
        }
        break;
      case Json::parse_event_t::key: {
        const std::string key = parsed.get<std::string>();
        path.back() = key;
        if (!keys_seen.back().insert(key).second) {
          throw Refusal{"the key " + key_path(path) + " is given twice"};
        }
        break;
      }
      case Json::parse_event_t::object_end:
      case Json::parse_event_t::array_end:
        if (is_object.back()) keys_seen.pop_back();
        is_object.pop_back();
        path.pop_back();
        break;
      case Json::parse_event_t::value:
        break;
    }
    return true;
  };
  try {
    return Json::parse(text.begin(), text.end(), check);
  } catch (const Refusal& r) {
    return FieldError{"(document)", nullptr, "not accepted: " + r.rule};
  } catch (const Json::parse_error& e) {
    return FieldError{"(document)", nullptr,
                      "not valid JSON (byte " + std::to_string(e.byte) +
                          "): " + without_exception_id(e.what())};
  } catch (const Json::exception& e) {
    // A number too large for a double, say: no byte position is known.
    return FieldError{"(document)", nullptr, "not valid JSON: " + without_exception_id(e.what())};
  }
}

}  // namespace aeroel::api
