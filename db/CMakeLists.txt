# The SQLite store: text and numbers, no solver, no JSON.
add_library(aeroel_db
  database_lock.cc
  job_status.cc
  migrations.cc
  store.cc
)
target_include_directories(aeroel_db PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(aeroel_db PUBLIC PkgConfig::SQLITE3)
