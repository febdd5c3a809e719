// A seeded random driver for input_fuzz_target.cc, for the test suite (gcc, no libFuzzer):
// inputs are the presets, the test cases given on the command line and a few override and
// HTTP seeds, each mutated by text edits (bytes flipped, inserted, deleted, repeated, JSON
// tokens and extreme numbers spliced in) or by structural edits (a value somewhere in the
// document replaced by one of another type, an extreme number, a long string or a deep
// nest; a key removed or added). The same seed gives the same inputs, so a failure
// reproduces with its seed and input number; the failing input is also written out.
//
//   input_fuzz [--inputs N] [--seed S] [--max-ms M] [--out FILE] [case.json ...]
//   input_fuzz --replay FILE      (one saved input, e.g. a failure's --out file)
//
// Fails (exit 1) on an input that takes longer than M ms (a hang); a crash, an abort from a
// violated property or a sanitizer report ends the process, which fails the test too.
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "api/presets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

using Json = nlohmann::ordered_json;

// The input being run, for the crash handler to save.
const std::string* current = nullptr;
const char* out_path = "input_fuzz_failure.bin";

void save_current_and_die(int signal) {
  if (current) {
    const int fd = ::open(out_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      [[maybe_unused]] const ssize_t n = ::write(fd, current->data(), current->size());
      ::close(fd);
    }
    const char note[] = "input_fuzz: the failing input is in the --out file\n";
    [[maybe_unused]] const ssize_t m = ::write(2, note, sizeof note - 1);
  }
  ::signal(signal, SIG_DFL);
  ::raise(signal);
}

const char* const kTokens[] = {
    "{", "}", "[", "]", "\"", ":", ",", "null", "true", "false", "-0", "0", "1", "-1", "1e308",
    "-1e308", "1e-400", "1e999", "4.9e-324", "9223372036854775808", "-9223372036854775809",
    "18446744073709551616", "0.5", "\"\\u0000\"", "\"\\ud800\"", "\"\xff\"", "\"\xc3\x28\"",
    "[[[[[[[[[[", "]]]]]]]]]]", "{\"a\":{\"a\":{\"a\":", "\"kind\"", "\"preset\"", "\"overrides\"",
    "\r\n", "\n", "\0", "Content-Length: ", "Transfer-Encoding: chunked\r\n", "0\r\n\r\n",
    "ffffffffffffffff\r\n", "Expect: 100-continue\r\n", "\r\n\r\n"};

class Mutator {
 public:
  explicit Mutator(std::uint64_t seed) : random_(seed) {}

  std::size_t below(std::size_t n) { return n ? std::uniform_int_distribution<std::size_t>(0, n - 1)(random_) : 0; }
  bool chance(double p) { return std::bernoulli_distribution(p)(random_); }

  Json random_value(int depth = 0) {
    switch (below(depth > 3 ? 8 : 11)) {
      case 0: return nullptr;
      case 1: return chance(0.5);
      case 2: return std::vector<double>{0.0, -0.0, 1e308, -1e308, 5e-324, 1e-300, 0.5, -1.0}[below(8)];
      case 3: return static_cast<std::int64_t>(random_()) >> below(64);
      case 4: return std::string(below(3) ? below(20) : 5000, static_cast<char>('a' + below(26)));
      case 5: return std::string("\xe2\x82\xac\x01\x1f", below(6));
      case 6: return below(2) ? Json(0) : Json(1);
      case 7: {
        Json nest = 1;
        for (std::size_t i = 0, n = below(70); i < n; ++i) nest = Json::array({nest});
        return nest;
      }
      case 8: {
        Json a = Json::array();
        for (std::size_t i = 0, n = below(4); i < n; ++i) a.push_back(random_value(depth + 1));
        return a;
      }
      case 9: {
        Json o = Json::object();
        for (std::size_t i = 0, n = below(4); i < n; ++i) {
          o[std::string(1, static_cast<char>('k' + below(5)))] = random_value(depth + 1);
        }
        return o;
      }
      default: return Json::array({1, 2});
    }
  }

  // A random value inside `doc` (objects and arrays descended at random), or doc itself.
  Json* somewhere(Json& doc) {
    Json* at = &doc;
    while (at->is_structured() && !at->empty() && chance(0.75)) {
      const std::size_t i = below(at->size());
      auto it = at->begin();
      std::advance(it, static_cast<std::ptrdiff_t>(i));
      at = &*it;
    }
    return at;
  }

  void structural(Json& doc) {
    Json* at = somewhere(doc);
    switch (below(4)) {
      case 0: *at = random_value(); break;
      case 1:
        if (at->is_object() && !at->empty()) at->erase(at->begin().key());
        break;
      case 2:
        if (at->is_object()) (*at)["unknown_" + std::to_string(below(3))] = random_value();
        break;
      case 3:
        if (at->is_number()) *at = std::vector<double>{0.0, -1.0, 1e308, 1e-308, 1e12, 3.5}[below(6)];
        break;
    }
  }

  void textual(std::string& s) {
    const std::size_t at = below(s.size() + 1);
    switch (below(6)) {
      case 0:
        if (!s.empty()) s[below(s.size())] = static_cast<char>(below(256));
        break;
      case 1: s.insert(at, kTokens[below(std::size(kTokens))]); break;
      case 2: s.erase(at, below(16)); break;
      case 3: {
        const std::string piece = s.substr(at, below(64));
        s.insert(below(s.size() + 1), piece);
        break;
      }
      case 4:
        if (!s.empty()) s.insert(at, std::string(1 + below(8), s[below(s.size())]));
        break;
      case 5: s.resize(at); break;
    }
  }

  std::mt19937_64& engine() { return random_; }

 private:
  std::mt19937_64 random_;
};

std::string read_file(const char* path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

int main(int argc, char** argv) {
  long inputs = 100000;
  std::uint64_t seed = 20261218;
  double max_ms = 2000;
  std::vector<Json> cases;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--inputs" && i + 1 < argc) inputs = std::stol(argv[++i]);
    else if (a == "--seed" && i + 1 < argc) seed = std::stoull(argv[++i]);
    else if (a == "--max-ms" && i + 1 < argc) max_ms = std::stod(argv[++i]);
    else if (a == "--out" && i + 1 < argc) out_path = argv[++i];
    else if (a == "--replay" && i + 1 < argc) {
      const std::string input = read_file(argv[++i]);
      LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(input.data()), input.size());
      std::printf("input_fuzz: %zu bytes replayed; no crash or violated property\n", input.size());
      return 0;
    }
    else cases.push_back(Json::parse(read_file(argv[i])));
  }
  if (const auto parent = std::filesystem::path(out_path).parent_path(); !parent.empty()) {
    std::filesystem::create_directories(parent);
  }
  const std::vector<aeroel::api::PresetInfo> presets = aeroel::api::presets();
  for (const aeroel::api::PresetInfo& p : presets) {
    cases.push_back(aeroel::api::preset(p.name).value());
  }
  const std::vector<std::string> http_seeds = {
      "GET /v1/cases?limit=5 HTTP/1.1\r\nHost: x\r\n\r\n",
      "POST /v1/cases HTTP/1.1\r\nContent-Length: 2\r\n\r\n{}GET / HTTP/1.1\r\n\r\n",
      "POST /v1/cases HTTP/1.1\r\nTransfer-Encoding: chunked\r\n\r\n2;x=y\r\n{}\r\n0\r\nT: 1\r\n\r\n",
      "POST / HTTP/1.1\r\nExpect: 100-continue\r\nContent-Length: 3\r\n\r\nabc"};
  for (const int s : {SIGSEGV, SIGABRT, SIGFPE, SIGBUS, SIGILL}) ::signal(s, save_current_and_die);

  Mutator m(seed);
  double slowest_ms = 0;
  long slowest_at = 0;
  const auto start = std::chrono::steady_clock::now();
  std::string input;
  current = &input;
  for (long n = 0; n < inputs; ++n) {
    const std::size_t mode = m.below(3);
    std::string body;
    std::uint8_t second = static_cast<std::uint8_t>(m.below(256));
    if (mode == 2) {
      body = http_seeds[m.below(http_seeds.size())];
      for (std::size_t k = 0, edits = 1 + m.below(4); k < edits; ++k) m.textual(body);
    } else {
      Json doc;
      if (mode == 0) {
        doc = cases[m.below(cases.size())];
      } else {
        // Overrides: a few paths of the preset's own keys or made up, with random values.
        second = static_cast<std::uint8_t>(m.below(presets.size()));
        const Json base = aeroel::api::preset(presets[second].name).value();
        doc = Json::object();
        for (std::size_t k = 0, n_keys = 1 + m.below(3); k < n_keys; ++k) {
          std::string path;
          if (!base.empty() && m.chance(0.8)) {
            auto it = base.begin();
            std::advance(it, static_cast<std::ptrdiff_t>(m.below(base.size())));
            path = it.key();
            if (it->is_object() && !it->empty()) {
              auto inner = it->begin();
              std::advance(inner, static_cast<std::ptrdiff_t>(m.below(it->size())));
              path += "." + inner.key();
            } else if (it->is_array() && !it->empty()) {
              path += "[" + std::to_string(m.below(it->size() + 1)) + "]";
            }
          } else {
            path = std::vector<std::string>{"a..b", "x[99999999999]", "[0]", "", ".",
                                            "members[-1]", "time.dt_s[0]"}[m.below(7)];
          }
          doc[path] = m.random_value();
        }
      }
      for (std::size_t k = 0, edits = 1 + m.below(3); k < edits; ++k) m.structural(doc);
      body = doc.dump(-1, ' ', false, Json::error_handler_t::replace);
      if (m.chance(0.3)) {
        for (std::size_t k = 0, edits = 1 + m.below(3); k < edits; ++k) m.textual(body);
      }
    }
    // A case document starts at byte 1; the other modes have their parameter byte first.
    input = std::string(1, static_cast<char>(mode));
    if (mode != 0) input += static_cast<char>(second);
    input += body;
    const auto t0 = std::chrono::steady_clock::now();
    LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(input.data()), input.size());
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (ms > slowest_ms) {
      slowest_ms = ms;
      slowest_at = n;
    }
    if (ms > max_ms) {
      std::ofstream(out_path, std::ios::binary) << input;
      std::fprintf(stderr, "input_fuzz: input %ld (seed %llu) took %.0f ms (bound %.0f); saved to %s\n",
                   n, static_cast<unsigned long long>(seed), ms, max_ms, out_path);
      return 1;
    }
  }
  const double total_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("input_fuzz: %ld inputs (seed %llu) in %.1f s, slowest %.1f ms (input %ld); "
              "no crash, hang or violated property\n",
              inputs, static_cast<unsigned long long>(seed), total_s, slowest_ms, slowest_at);
  return 0;
}
