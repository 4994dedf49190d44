#include "base/bounded_input.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace afcis {

std::string ReadRegularFile(const std::filesystem::path& file, std::size_t max_bytes) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error(file.string() + ": cannot open: " + std::strerror(errno));
  struct stat st {};
  std::string text;
  const char* problem = nullptr;
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    problem = "not a regular file (a FIFO, a device or a folder): not read";
  } else if (static_cast<unsigned long long>(st.st_size) > max_bytes) {
    problem = "larger than afcis reads";
  } else {
    char buf[65536];
    for (;;) {
      const ssize_t n = ::read(fd, buf, sizeof buf);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) {
        problem = "cannot be read";
        break;
      }
      if (n == 0) break;
      text.append(buf, static_cast<std::size_t>(n));
      if (text.size() > max_bytes) {
        problem = "larger than afcis reads";
        break;
      }
    }
  }
  ::close(fd);
  if (problem)
    throw std::runtime_error(file.string() + ": " + problem +
                             (std::strcmp(problem, "larger than afcis reads") == 0
                                  ? " (" + std::to_string(max_bytes >> 20) + " MiB)"
                                  : std::string()));
  return text;
}

nlohmann::json ParseBoundedJson(std::string_view text) {
  struct TooDeep {};
  try {
    return nlohmann::json::parse(
        text.begin(), text.end(),
        [](int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
          if (depth > kMaxJsonDepth) throw TooDeep{};
          return true;
        },
        /*allow_exceptions=*/false);
  } catch (const TooDeep&) {
    return nullptr;
  }
}

}  // namespace afcis
