#pragma once

#include <filesystem>

#include "api/structure_case.h"
#include "server/run_case.h"

namespace aeroel::server {

int run_structure(const api::StructureCase& c, const std::filesystem::path& dir,
                  RunContext& context);

}  // namespace aeroel::server
