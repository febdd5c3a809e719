// The schema of the store as numbered migrations. Migration n (1-based) takes a database
// at user_version n - 1 to n; a published migration is never edited, a change is a new one.
#pragma once

#include <span>
#include <string_view>

namespace aeroel::db {

std::span<const std::string_view> migrations();

}  // namespace aeroel::db
