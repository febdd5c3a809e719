#include "db/database_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "db/store.h"

namespace aeroel::db {

DatabaseLock::DatabaseLock(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && std::filesystem::file_size(path, ec) == 0 && !ec) {
    throw StoreError(path.string() +
                     " is an empty file (0 bytes), not a database: if it was one, it was "
                     "truncated; remove it to start a new database");
  }
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path());
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw StoreError("cannot open " + path.string() + ": " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    ::close(fd_);
    throw StoreError(path.string() + " is in use by another process (another aeroeld on it?): " +
                     (error == EWOULDBLOCK ? "it holds the database's lock" : std::strerror(error)));
  }
}

DatabaseLock::~DatabaseLock() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace aeroel::db
