#include "server/run_case.h"

#include <type_traits>

#include "server/run_structure.h"

namespace aeroel::server {

int run_case(const api::Case& c, const std::filesystem::path& dir, RunContext& context) {
  return std::visit(
      [&](const auto& body) -> int {
        using Body = std::decay_t<decltype(body)>;
        if constexpr (std::is_same_v<Body, api::StructureCase>) {
          return run_structure(body, dir, context);
        } else {
          static_assert(sizeof(Body) == 0, "run_case: a case kind has no runner");
        }
      },
      c.body);
}

}  // namespace aeroel::server
