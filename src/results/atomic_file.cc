#include "results/atomic_file.h"

#include "study/study_error.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <random>
#include <cstring>
#include <stdexcept>
#include <string>

namespace afcis {
namespace {

[[noreturn]] void Fail(const std::filesystem::path& path, const char* what, int err) {
  throw std::runtime_error("cannot " + std::string(what) + " " + path.string() + ": " +
                           std::strerror(err));
}

}  // namespace

void WriteFileAtomically(const std::filesystem::path& path, std::string_view content) {
  // A new file (O_EXCL: a link planted at the temporary name is never written
  // through), named after the process and a counter and a random number.
  static std::atomic<unsigned long> counter{0};
  static const unsigned long salt = std::random_device{}();
  std::filesystem::path tmp;
  int fd = -1;
  for (int attempt = 0; fd < 0 && attempt < 100; ++attempt) {
    tmp = path.string() + ".tmp." + std::to_string(static_cast<long>(::getpid())) + "." +
          std::to_string(salt ^ counter++);
    fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd < 0 && errno != EEXIST) break;
  }
  if (fd < 0) Fail(tmp, "create", errno);
  const char* data = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      ::unlink(tmp.c_str());
      Fail(path, "write", err);
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    Fail(path, "flush", err);
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(tmp.c_str());
    Fail(path, "rename into", err);
  }
}

void PrepareOutputDirectory(const std::filesystem::path& dir) {
  // An output directory that cannot be made or written is bad input (status 2).
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec)
    throw StudyError("--out " + dir.string() + ": cannot create the output directory: " + ec.message());
  if (!std::filesystem::is_directory(dir))
    throw StudyError("--out " + dir.string() + ": exists and is not a directory");
  if (::access(dir.c_str(), W_OK) != 0)
    throw StudyError("--out " + dir.string() + ": the output directory is not writable: " +
                     std::strerror(errno));
}

}  // namespace afcis
