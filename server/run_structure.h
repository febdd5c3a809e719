// The runner of "structure" cases: structure::simulate, its samples turned into series rows
// and a summary by api::StructureResults.
#pragma once

#include "api/structure_case.h"
#include "server/runner.h"

namespace aeroel::server {

RunOutcome run_structure(const api::StructureCase& c, RunSink& sink);

}  // namespace aeroel::server
