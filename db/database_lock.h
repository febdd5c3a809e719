// One process per database: SQLite's own locks let two daemons share a file, and then both
// re-queue and run the same case. The daemon holds an exclusive flock(2) on the database
// file for its lifetime; the kernel drops it when the process dies, kill -9 included.
#pragma once

#include <filesystem>

namespace aeroel::db {

class DatabaseLock {
 public:
  // Throws StoreError when another process holds the lock, or when the file exists and is
  // empty (0 bytes: a truncated database, not a new one; SQLite would start it afresh).
  explicit DatabaseLock(const std::filesystem::path& path);
  ~DatabaseLock();
  DatabaseLock(const DatabaseLock&) = delete;
  DatabaseLock& operator=(const DatabaseLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace aeroel::db
