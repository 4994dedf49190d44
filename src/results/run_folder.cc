#include "results/run_folder.h"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include <toml++/toml.h>

#include "base/bounded_input.h"
#include "study/study_error.h"

namespace afcis {
namespace {

namespace fs = std::filesystem;

std::string HostName() {
  char name[256] = {};
  return ::gethostname(name, sizeof name - 1) == 0 ? std::string(name) : std::string("?");
}

// Field 22 of /proc/PID/stat: the process's start time in clock ticks after boot
// (with the boot id, what makes a pid unique over time).
// Fields 3.. of /proc/PID/stat (state, ..., start time at 22), "" if none.
std::string StatFields(long pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t close = stat.rfind(')');  // the command name may hold spaces
  return close == std::string::npos || close + 2 > stat.size() ? "" : stat.substr(close + 2);
}

std::string StartTicks(long pid) {
  std::istringstream fields(StatFields(pid));
  std::string f;
  for (int i = 3; i <= 22 && fields >> f; ++i) {
  }
  return f;
}

// A zombie (Z) or dead (X) process has exited: a run killed whose parent has not
// reaped it yet (its pid still answers kill(pid, 0)) holds no lock.
bool HasExited(long pid) {
  const std::string fields = StatFields(pid);
  return !fields.empty() && (fields[0] == 'Z' || fields[0] == 'X');
}

std::string BootId() {
  std::ifstream in("/proc/sys/kernel/random/boot_id");
  std::string id;
  in >> id;
  return id;
}

std::string LockLine(long pid) {
  return std::to_string(pid) + " " + HostName() + " " + BootId() + " " + StartTicks(pid) + "\n";
}

std::string StudyNameOf(const fs::path& study_toml) {
  try {
    return toml::parse_file(study_toml.string())["study"]["name"].value_or(std::string());
  } catch (const std::exception&) {
    return "";
  }
}

}  // namespace

bool IsRunFolder(const fs::path& dir) {
  std::error_code ec;
  return fs::is_regular_file(dir / "study.toml", ec) &&
         (fs::is_regular_file(dir / "summary.json", ec) || fs::is_regular_file(dir / "run.lock", ec));
}

void ClaimRunFolder(const fs::path& dir, const std::string& study_name, bool resume) {
  std::error_code ec;
  if (!fs::exists(dir, ec) || (fs::is_directory(dir, ec) && fs::is_empty(dir, ec))) return;
  if (!fs::is_directory(dir, ec)) return;  // PrepareOutputDirectory says what it is
  const std::string prefix = "--out " + dir.string() + ": ";
  // A failed run leaves study.toml alone; --resume has found this folder as the
  // run's in the catalogue, so that is enough for it (a new run needs more).
  const bool failed_run = resume && fs::is_regular_file(dir / "study.toml", ec);
  if (!IsRunFolder(dir) && !failed_run)
    throw StudyError(prefix + "exists, is not empty and is not a run folder (no study.toml with summary.json " +
                     "or run.lock); choose a new or empty folder");
  const std::string theirs = StudyNameOf(dir / "study.toml");
  if (theirs != study_name)
    throw StudyError(prefix + "is a run folder of study \"" + theirs + "\", not \"" + study_name +
                     "\"; choose a new or empty folder");
  std::string holder;
  if (ReadRunLock(dir, &holder) == LockState::kAlive)
    throw StudyError(prefix + "another process (" + holder + ") is running in it");
}

void EmptyRunFolder(const fs::path& dir) {
  std::error_code ec;
  for (auto it = fs::directory_iterator(dir, ec); !ec && it != fs::directory_iterator(); it.increment(ec))
    if (it->path().filename() != "run.lock" && fs::remove_all(it->path(), ec) == static_cast<std::uintmax_t>(-1))
      break;
  if (ec)
    throw StudyError("--out " + dir.string() + ": cannot empty the run folder for the new run (" + ec.message() +
                     "; is another process writing in it?)");
}

LockState ReadRunLock(const fs::path& dir, std::string* holder) {
  // Only a regular file is a lock: a FIFO named run.lock is not read (it would
  // block). pid 0 or below names no process (kill(0) signals the caller's group).
  std::istringstream in;
  try {
    in.str(ReadRegularFile(dir / "run.lock", 4096));
  } catch (const std::runtime_error&) {
    return fs::exists(fs::symlink_status(dir / "run.lock")) ? LockState::kDead : LockState::kNone;
  }
  long pid = 0;
  std::string host, boot, ticks;
  if (!(in >> pid >> host >> boot)) return LockState::kNone;
  in >> ticks;
  if (pid <= 0) return LockState::kDead;
  if (holder) *holder = "pid " + std::to_string(pid) + " on " + host;
  if (host != HostName()) return LockState::kOtherHost;
  const bool exists = (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM) && !HasExited(pid);
  return exists && boot == BootId() && StartTicks(pid) == ticks ? LockState::kAlive : LockState::kDead;
}

void TakeRunLock(const fs::path& dir) {
  const fs::path lock = dir / "run.lock";
  std::string holder;
  const LockState state = ReadRunLock(dir, &holder);
  if (state == LockState::kAlive || state == LockState::kOtherHost)
    throw StudyError("--out " + dir.string() + ": another process (" + holder + ") is running this run" +
                     (state == LockState::kOtherHost ? " (or was, if that host went down: remove run.lock)" : ""));
  if (state == LockState::kDead) ::unlink(lock.c_str());
  // O_EXCL: of two processes taking a dead lock at once, one wins.
  const int fd = ::open(lock.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) {
    if (errno == EEXIST)
      throw StudyError("--out " + dir.string() + ": another process is starting this run at the same moment");
    throw StudyError("--out " + dir.string() + ": cannot write run.lock: " + std::strerror(errno));
  }
  const std::string line = LockLine(static_cast<long>(::getpid()));
  const bool written = ::write(fd, line.data(), line.size()) == static_cast<ssize_t>(line.size());
  const int err = errno;
  ::close(fd);
  if (!written) {
    ::unlink(lock.c_str());  // an empty lock would make the folder look like a run's
    throw StudyError("--out " + dir.string() + ": cannot write run.lock: " + std::strerror(err));
  }
}

void ReleaseRunLock(const fs::path& dir) { ::unlink((dir / "run.lock").c_str()); }

void RefuseLinks(const fs::path& dir) {
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec))
    if (it->is_symlink(ec))
      throw StudyError("--resume: " + it->path().string() + " is a link: a run folder afcis wrote holds none, "
                       "and the run would write through it (outside its folder): not resumed");
}

}  // namespace afcis
