#pragma once

#include "api/flow_case.h"
#include "server/runner.h"

namespace aeroel::server {

// A steady flow case: the grid, the iterations (one series row each: iteration, residual,
// C_l, C_d, C_m) and the files surface.csv, grid.vts and flow.vts.
RunOutcome run_flow(const api::FlowCase& c, RunSink& sink);

}  // namespace aeroel::server
