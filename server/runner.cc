#include "server/runner.h"

#include <cmath>
#include <cstdio>
#include <type_traits>

#include "server/run_aeroelastic.h"
#include "server/run_flexible.h"
#include "server/run_flow.h"
#include "server/run_structure.h"

namespace aeroel::server {

RunOutcome run(const api::Case& c, RunSink& sink) {
  return std::visit(
      [&](const auto& body) -> RunOutcome {
        using Body = std::decay_t<decltype(body)>;
        if constexpr (std::is_same_v<Body, api::StructureCase>) {
          return run_structure(body, sink);
        } else if constexpr (std::is_same_v<Body, api::FlowCase>) {
          return run_flow(body, sink);
        } else if constexpr (std::is_same_v<Body, api::AeroelasticCase>) {
          return run_aeroelastic(body, sink);
        } else if constexpr (std::is_same_v<Body, api::FlutterSearchCase>) {
          return run_flutter_search(body, sink);
        } else if constexpr (std::is_same_v<Body, api::FlexibleCase>) {
          return run_flexible(body, sink);
        } else {
          static_assert(sizeof(Body) == 0, "run: a case kind has no runner");
        }
      },
      c.body);
}

std::string describe(const SolverError& e, std::string_view time_unit) {
  if (!std::isfinite(e.time())) {
    return "solver failure at iteration " + std::to_string(e.step()) + ": " + e.reason();
  }
  char t[32];
  std::snprintf(t, sizeof t, "%.6g", e.time());
  return "solver failure at step " + std::to_string(e.step()) + " (t = " + t + " " +
         std::string(time_unit) + "): " + e.reason();
}

}  // namespace aeroel::server
