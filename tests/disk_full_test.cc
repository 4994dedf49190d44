// A disk that really fills: the real `afcis` binary with --results on a small
// tmpfs, mounted in a private mount namespace (a user namespace too when not
// root) so that nothing of it is seen or left on the host. A filler file leaves
// a chosen amount of room, then:
//  (a) a sweep whose catalogue commit hits ENOSPC (strace shows the pwrite at
//      the end of catalog.sqlite-wal failing) exits 1 with "no space left on
//      device (<catalogue path>)", never "disk I/O error"; the catalogue passes
//      PRAGMA integrity_check, and once the filler is gone `--resume` ends with
//      all points, the same points.csv as an unbroken run;
//  (b) `afcis list` reads the full disk's catalogue (after that failure, and
//      after a clean close, when SQLite would have to create its -shm index),
//      and a copy of it on a read-only mount;
//  (c) run-folder files hitting ENOSPC (traces.csv, summary.json, report.md,
//      ...): exit 1 (README: "1 a failed ... run"; 2, nothing written, when the
//      catalogue cannot be opened or run.lock not written), the message names
//      the file, and no half-written or temporary file is left, not even a PNG
//      gnuplot cut short.
// The test is skipped, with the reason, only where the kernel refuses the
// namespace or the mount.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sched.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/prctl.h>
#include <sys/statvfs.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "app/run_command.h"
#include "base/json.h"
#include "cli_support.h"
#include "results/catalog.h"

namespace afcis {
namespace {

namespace fs = std::filesystem;
using cli_test::CliRun;
using cli_test::Slurp;

constexpr std::size_t kKiB = 1024;

// A tmpfs of `bytes` on `mount_point`, visible only in the mount namespace of
// a holder process that sleeps until the destructor kills it (the tmpfs goes
// with it). The test reads and writes it through /proc/<holder>/root and runs
// the CLI inside the namespace with setns.
class PrivateTmpfs {
 public:
  PrivateTmpfs(const fs::path& mount_point, std::size_t bytes) : mount_point_(mount_point) {
    int ready[2];
    if (::pipe(ready) != 0) {
      error_ = std::string("pipe: ") + std::strerror(errno);
      return;
    }
    const std::string options = "size=" + std::to_string(bytes) + ",mode=0755";
    const std::string uid_map = "0 " + std::to_string(::geteuid()) + " 1\n";
    const std::string gid_map = "0 " + std::to_string(::getegid()) + " 1\n";
    const bool root = ::geteuid() == 0;
    holder_ = ::fork();
    if (holder_ == 0) {
      ::close(ready[0]);
      HoldNamespace(ready[1], mount_point, options, root, uid_map, gid_map);
    }
    ::close(ready[1]);
    char buf[256] = {};
    const ssize_t n = holder_ > 0 ? ::read(ready[0], buf, sizeof buf - 1) : -1;
    ::close(ready[0]);
    const std::string line = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : "the holder process died";
    if (line != "ok") error_ = "private tmpfs refused (" + line + ")";
  }
  ~PrivateTmpfs() {
    if (holder_ <= 0) return;
    ::kill(holder_, SIGKILL);
    ::waitpid(holder_, nullptr, 0);
  }
  PrivateTmpfs(const PrivateTmpfs&) = delete;
  PrivateTmpfs& operator=(const PrivateTmpfs&) = delete;

  const std::string& error() const { return error_; }

  // `path` (absolute, as the CLI sees it) as this process sees it.
  fs::path View(const fs::path& path) const {
    return fs::path("/proc/" + std::to_string(holder_) + "/root") / path.relative_path();
  }

  std::size_t Available() const {
    struct statvfs s {};
    return ::statvfs(View(mount_point_).c_str(), &s) == 0 ? s.f_bavail * s.f_frsize : 0;
  }

  // A filler file that leaves `room` bytes free (a multiple of the page size).
  void Fill(std::size_t room) {
    RemoveFiller();
    const int fd = ::open(View(mount_point_ / "filler").c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    ASSERT_GE(fd, 0) << std::strerror(errno);
    const std::vector<char> block(64 * kKiB, 'x');
    for (std::size_t avail = Available(); avail > room; avail = Available()) {
      const std::size_t n = std::min(block.size(), avail - room);
      ASSERT_EQ(::write(fd, block.data(), n), static_cast<ssize_t>(n)) << std::strerror(errno);
    }
    ::close(fd);
    ASSERT_EQ(Available(), room);
  }
  void RemoveFiller() {
    std::error_code ec;
    fs::remove(View(mount_point_ / "filler"), ec);
  }

  // `afcis ARGS...` inside the namespace: its exit status and output. Without
  // `gnuplot`, PATH names no directory, so that no plot is drawn.
  CliRun Afcis(const std::vector<std::string>& args, bool gnuplot = true) const {
    std::vector<std::string> argv{cli_test::AfcisBinary()};
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<std::string> env;
    for (char** e = environ; *e; ++e)
      if (gnuplot || std::strncmp(*e, "PATH=", 5) != 0) env.emplace_back(*e);
    if (!gnuplot) env.emplace_back("PATH=/nonexistent");
    std::vector<char*> c_argv, c_env;
    for (std::string& a : argv) c_argv.push_back(a.data());
    for (std::string& e : env) c_env.push_back(e.data());
    c_argv.push_back(nullptr);
    c_env.push_back(nullptr);
    return InNamespace([&] {
      ::execve(c_argv[0], c_argv.data(), c_env.data());
      _exit(127);
    });
  }

  // `body()` in a child process inside the namespace (SQLite resolves the
  // /proc/<holder>/root link back to the host, so the catalogue is read there):
  // its exit status and what it wrote to stdout and stderr.
  template <class Body>
  CliRun InNamespace(const Body& body) const {
    const std::string ns = "/proc/" + std::to_string(holder_) + "/ns/";
    const bool root = ::geteuid() == 0;
    int out[2];
    if (::pipe(out) != 0) return {-1, "pipe failed"};
    const pid_t child = ::fork();
    if (child == 0) {
      ::dup2(out[1], 1);
      ::dup2(out[1], 2);
      ::close(out[0]);
      ::close(out[1]);
      const int user = root ? -1 : ::open((ns + "user").c_str(), O_RDONLY);
      const int mnt = ::open((ns + "mnt").c_str(), O_RDONLY);
      if ((!root && ::setns(user, CLONE_NEWUSER) != 0) || ::setns(mnt, CLONE_NEWNS) != 0) {
        std::perror("setns");
        _exit(126);
      }
      body();
      std::fflush(nullptr);
      _exit(0);
    }
    ::close(out[1]);
    std::string output;
    char buf[4096];
    for (ssize_t n; (n = ::read(out[0], buf, sizeof buf)) != 0;)
      if (n > 0) output.append(buf, static_cast<std::size_t>(n));
      else if (errno != EINTR) break;
    ::close(out[0]);
    int status = 0;
    ::waitpid(child, &status, 0);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
  }

 private:
  // The holder: one line on `ready`, "ok" or the step that was refused and why;
  // then it sleeps in its namespace until killed.
  [[noreturn]] static void HoldNamespace(int ready, const fs::path& mount_point, const std::string& options,
                                         bool root, const std::string& uid_map, const std::string& gid_map) {
    const char* refused = nullptr;
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // a test that crashes takes its tmpfs with it
    if (::unshare(root ? CLONE_NEWNS : CLONE_NEWUSER | CLONE_NEWNS) != 0)
      refused = "unshare";
    else if (!root && !(WriteProc("/proc/self/setgroups", "deny") && WriteProc("/proc/self/uid_map", uid_map) &&
                        WriteProc("/proc/self/gid_map", gid_map)))
      refused = "uid_map";
    else if (::mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0)
      refused = "private /";
    else if (::mount("tmpfs", mount_point.c_str(), "tmpfs", 0, options.c_str()) != 0)
      refused = "mount tmpfs";
    const std::string line = refused ? std::string(refused) + ": " + std::strerror(errno) : "ok";
    (void)!::write(ready, line.data(), line.size());
    ::close(ready);
    if (refused) _exit(1);
    for (;;) ::pause();
  }
  static bool WriteProc(const char* file, const std::string& text) {
    const int fd = ::open(file, O_WRONLY);
    const bool ok = fd >= 0 && ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
    if (fd >= 0) ::close(fd);
    return ok;
  }

  fs::path mount_point_;
  pid_t holder_ = -1;
  std::string error_;
};

// What the catalogue holds, read inside the namespace: PRAGMA integrity_check,
// and per run its status, folder and the sweep points stored.
nlohmann::json CatalogueState(const PrivateTmpfs& tmpfs, const fs::path& file) {
  const CliRun read = tmpfs.InNamespace([&] {
    nlohmann::json state;
    try {
      const Catalog catalog(file, CatalogAccess::kReadOnly);
      state["integrity"] = catalog.IntegrityCheck();
      for (const RunRow& r : catalog.ListRuns())
        state["runs"].push_back({{"status", r.status}, {"run_dir", r.run_dir}, {"points", catalog.PointIndices(r.id)}});
    } catch (const std::exception& e) {
      state["error"] = e.what();
    }
    std::printf("%s", state.dump().c_str());
  });
  return nlohmann::json::parse(read.output, nullptr, false);
}

bool Contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

class DiskFull : public cli_test::ScratchDirTest {
 protected:
  DiskFull() : ScratchDirTest("disk_full") {}
  void SetUp() override {
    ScratchDirTest::SetUp();
    mount_ = dir_ / "fs";
    fs::create_directories(mount_);
  }
  fs::path mount_;  // the tmpfs, as the CLI sees it
};

constexpr const char* kSweep =
    "[study]\nname = \"full_sweep\"\nkind = \"sweep\"\n[simulation]\nduration = 2.0\n"
    "[sweep]\nmethod = \"lhs\"\nsamples = 400\nseed = 3\nchunk = 8\nmetrics = [\"rms_body_acc\", \"max_susp_defl\"]\n"
    "[[sweep.variables]]\npath = \"controller.mass_estimate\"\nlower = 150.0\nupper = 430.0\n"
    "[[sweep.variables]]\npath = \"shaper.frequency\"\nlower = 0.9\nupper = 1.7\n";
constexpr long kSweepPoints = 400;

TEST_F(DiskFull, CatalogueCommitSaysNoSpaceListStillWorksAndResumeLosesNothing) {
  PrivateTmpfs tmpfs(mount_, 2048 * kKiB);
  if (!tmpfs.error().empty()) GTEST_SKIP() << tmpfs.error();
  const std::string study = (dir_ / "sweep.toml").string();
  std::ofstream(study) << kSweep;
  // The unbroken reference, on the host's disk.
  ASSERT_EQ(cli_test::Afcis("run " + study + " --jobs 2 --quiet --results " + (dir_ / "ref").string() +
                            " --out " + (dir_ / "ref_run").string()).status, 0);

  // (a) 192 KiB of room: the catalogue (32 KiB of -shm, a -wal that grows by a
  // few pages per 8-point chunk) and study.toml fit, the 400 points do not.
  const fs::path results = mount_ / "results", catalog_file = results / "catalog.sqlite";
  tmpfs.Fill(192 * kKiB);
  const CliRun broken = tmpfs.Afcis({"run", study, "--jobs", "2", "--quiet", "--results", results.string()});
  EXPECT_EQ(broken.status, 1) << broken.output;
  EXPECT_TRUE(Contains(broken.output, "no space left on device (" + catalog_file.string() + ")")) << broken.output;
  EXPECT_FALSE(Contains(broken.output, "disk I/O error")) << broken.output;
  EXPECT_FALSE(Contains(broken.output, "database or disk is full")) << broken.output;
  EXPECT_LT(tmpfs.Available(), 8 * kKiB);  // it was the disk that was full

  // (b) list reads the full disk's catalogue, -wal and all.
  const CliRun listed = tmpfs.Afcis({"list", "--results", results.string()});
  EXPECT_EQ(listed.status, 0) << listed.output;
  EXPECT_TRUE(Contains(listed.output, "full_sweep")) << listed.output;

  tmpfs.RemoveFiller();
  nlohmann::json state = CatalogueState(tmpfs, catalog_file);
  EXPECT_EQ(state.value("integrity", ""), "ok") << state;
  ASSERT_EQ(state["runs"].size(), 1u) << state;
  const std::vector<long> stored = state["runs"][0]["points"];
  // Mid-run: some chunks were committed, not all; none twice.
  EXPECT_GT(stored.size(), 0u);
  EXPECT_LT(static_cast<long>(stored.size()), kSweepPoints);
  EXPECT_EQ(std::set<long>(stored.begin(), stored.end()).size(), stored.size());
  EXPECT_TRUE(Contains(listed.output, " " + std::to_string(stored.size()) + " ")) << listed.output;
  const fs::path run_dir = RunDirOf(results, state["runs"][0]["run_dir"].get<std::string>());
  // Nothing was written after the catalogue failed.
  EXPECT_FALSE(fs::exists(tmpfs.View(run_dir / "points.csv")));

  const CliRun resumed =
      tmpfs.Afcis({"run", study, "--jobs", "2", "--quiet", "--results", results.string(), "--resume"});
  ASSERT_EQ(resumed.status, 0) << resumed.output;
  // (b) again after a clean close: no -wal or -shm, and no room to make the
  // -shm index a reader of a WAL catalogue normally needs (what made list fail).
  ASSERT_FALSE(fs::exists(tmpfs.View(results / "catalog.sqlite-wal")));
  tmpfs.Fill(0);
  const CliRun full_list = tmpfs.Afcis({"list", "--results", results.string()});
  EXPECT_EQ(full_list.status, 0) << full_list.output;
  EXPECT_TRUE(Contains(full_list.output, "finished")) << full_list.output;
  EXPECT_TRUE(Contains(full_list.output, " 400 ")) << full_list.output;

  tmpfs.RemoveFiller();
  state = CatalogueState(tmpfs, catalog_file);
  EXPECT_EQ(state.value("integrity", ""), "ok") << state;
  ASSERT_EQ(state["runs"].size(), 1u) << state;
  EXPECT_EQ(state["runs"][0]["status"], "finished");
  const std::vector<long> idx = state["runs"][0]["points"];
  ASSERT_EQ(static_cast<long>(idx.size()), kSweepPoints);
  for (long i = 0; i < kSweepPoints; ++i) ASSERT_EQ(idx[i], i);
  EXPECT_EQ(Slurp(tmpfs.View(run_dir / "points.csv")), Slurp(dir_ / "ref_run/points.csv"));

  // (b) on a read-only filesystem (a results tree on a read-only mount or
  // copied without write permission): no -shm index can be made at all.
  // A copy of the catalogue file alone (as `cp` of a cleanly closed one): no
  // -wal, and no -shm that a reader could map.
  const fs::path copy = mount_ / "copy";
  fs::create_directories(tmpfs.View(copy));
  fs::copy_file(tmpfs.View(catalog_file), tmpfs.View(copy / "catalog.sqlite"));
  const CliRun remount = tmpfs.InNamespace([&] {
    if (::mount(nullptr, mount_.c_str(), nullptr, MS_REMOUNT | MS_RDONLY, nullptr) != 0) {
      std::perror("remount read-only");
      _exit(1);
    }
  });
  ASSERT_EQ(remount.status, 0) << remount.output;
  const CliRun read_only_list = tmpfs.Afcis({"list", "--results", copy.string()});
  EXPECT_EQ(read_only_list.status, 0) << read_only_list.output;
  EXPECT_TRUE(Contains(read_only_list.output, " 400 ")) << read_only_list.output;
}

// The file a failed run says it had no space for: a run-folder file (through
// WriteFileAtomically or the run lock) or the catalogue; "" when none is named.
std::string FileWithoutSpace(const std::string& output) {
  std::smatch m;
  if (std::regex_search(output, m, std::regex(R"(cannot (write|create|flush|rename into) (\S+): No space left on device)")))
    return fs::path(m[2].str()).filename().string();
  if (std::regex_search(output, m, std::regex(R"(no space left on device \((\S+)\))")))
    return fs::path(m[1].str()).filename().string();
  return "";
}

// What a run on a full disk must leave in `out`: no temporary or lock file, and
// every file whole (as the unbroken run's `ref`, or JSON that parses).
void ExpectNothingHalfWritten(const PrivateTmpfs& tmpfs, const fs::path& out, const fs::path& ref) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(tmpfs.View(out), ec)) {
    const std::string name = e.path().filename().string();
    EXPECT_EQ(name.find(".tmp."), std::string::npos) << name;
    EXPECT_NE(name, "run.lock");
    if (name == "summary.json") {
      EXPECT_TRUE(nlohmann::json::parse(Slurp(e.path()), nullptr, false).is_object()) << name;
    } else if (name != "run.lock") {
      EXPECT_TRUE(Slurp(e.path()) == Slurp(ref / name)) << name << " is not whole";
    }
  }
}

// (c) One simulate run for every amount of room, a page (tmpfs' unit) apart,
// from none until the run succeeds, so that each file in turn is the one that
// does not fit; then `afcis report` with no room. gnuplot is kept out of it
// (its PNG is checked after).
TEST_F(DiskFull, RunFilesThatDoNotFitAreNamedAndNeverHalfWritten) {
  PrivateTmpfs tmpfs(mount_, 1024 * kKiB);
  if (!tmpfs.error().empty()) GTEST_SKIP() << tmpfs.error();
  const std::string study = (dir_ / "sim.toml").string();
  std::ofstream(study) << "[study]\nname = \"full_sim\"\n[simulation]\nduration = 1.0\n";
  const fs::path ref = dir_ / "ref_run";
  ASSERT_EQ(cli_test::Afcis("run " + study + " --quiet --results " + (dir_ / "ref").string() + " --out " +
                            ref.string()).status, 0);
  const fs::path results = mount_ / "results", out = mount_ / "out";
  const std::vector<std::string> run{"run", study, "--quiet", "--results", results.string(), "--out", out.string()};
  auto clear = [&] {
    fs::remove_all(tmpfs.View(results));
    fs::remove_all(tmpfs.View(out));
  };
  std::set<std::string> named;  // every file a failed run named
  // One run with `room` free: its exit status, the file it named and the files
  // it left, checked as a full disk requires ("0" once it succeeds).
  auto attempt = [&](std::size_t room) -> std::string {
    clear();
    tmpfs.Fill(room);
    const CliRun r = tmpfs.Afcis(run, /*gnuplot=*/false);
    if (r.status == 0) return "0";
    SCOPED_TRACE(std::to_string(room / kKiB) + " KiB of room: " + r.output);
    const std::string file = FileWithoutSpace(r.output);
    EXPECT_NE(file, "") << "no file named with \"no space left on device\"";
    EXPECT_FALSE(Contains(r.output, "disk I/O error"));
    named.insert(file);
    // Before the run has its lock (the catalogue cannot be opened, run.lock not
    // written): bad --results/--out, status 2, nothing in the run folder.
    const bool refused = Contains(r.output, "--results " + results.string() + ": ") ||
                         Contains(r.output, "cannot write run.lock");
    EXPECT_EQ(r.status, refused ? 2 : 1);
    std::error_code ec;
    EXPECT_TRUE(!refused || !fs::exists(tmpfs.View(out), ec) || fs::is_empty(tmpfs.View(out), ec));
    ExpectNothingHalfWritten(tmpfs, out, ref);
    std::string key = std::to_string(r.status) + " " + file + ":";
    for (const auto& e : fs::directory_iterator(tmpfs.View(out), ec)) key += " " + e.path().filename().string();
    // A run with a catalogue row ends "failed" in it, unless the disk has no
    // room left even for that mark (two pages of -wal): then it stays "running".
    const nlohmann::json state = CatalogueState(tmpfs, results / "catalog.sqlite");
    if (refused || !state.contains("runs")) return key;
    EXPECT_EQ(state["runs"].size(), 1u) << state;
    const std::string status = state["runs"][0].value("status", "");
    EXPECT_TRUE(status == "failed" || (status == "running" && tmpfs.Available() < 8 * kKiB)) << status;
    return key;
  };
  // Rooms a page (4 KiB) apart; where a run 4 pages on ends the same way (the
  // same error, the same files left), the three between do too and are skipped.
  const std::size_t page = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
  std::size_t room = 0;  // ends as the least room the run succeeds in
  std::string key = attempt(room);
  while (key != "0") {
    ASSERT_LT(room, 1024 * kKiB) << "the run never succeeded";
    const std::size_t next = room + 4 * page;
    const std::string ahead = attempt(next);
    if (ahead != key) {  // something changes in between: each room in turn
      for (room += page; room < next; room += page)
        if (attempt(room) == "0") break;
      if (room < next) break;  // it succeeded there
    }
    room = next;
    key = ahead;
  }
  ExpectNothingHalfWritten(tmpfs, out, ref);
  // report.md, written last and smaller than summary.json, finds no room
  // reliably only alone: `afcis report` rebuilds it on a disk with none left.
  fs::remove(tmpfs.View(out / "report.md"));
  tmpfs.Fill(0);
  const CliRun report = tmpfs.Afcis({"report", out.string()}, /*gnuplot=*/false);
  EXPECT_EQ(report.status, 1) << report.output;
  named.insert(FileWithoutSpace(report.output));
  EXPECT_FALSE(fs::exists(tmpfs.View(out / "report.md")));
  ExpectNothingHalfWritten(tmpfs, out, ref);
  for (const char* file : {"catalog.sqlite", "run.lock", "study.toml", "traces.csv", "summary.json", "report.md"})
    EXPECT_EQ(named.count(file), 1u) << file << " never was the file without space";

  // gnuplot exits 0 leaving a cut PNG on a full disk: the PNG goes, with a
  // warning, and the run (its data safe) succeeds. 2 pages more than the run
  // needs without a plot is far from the ~90 KiB of signals.png.
  if (cli_test::RunShell("command -v gnuplot").status != 0) GTEST_SKIP() << "gnuplot is not installed";
  clear();
  tmpfs.Fill(room + 2 * page);
  const CliRun plotted = tmpfs.Afcis(run);
  EXPECT_EQ(plotted.status, 0) << plotted.output;
  EXPECT_TRUE(Contains(plotted.output, "signals.png incomplete")) << plotted.output;
  EXPECT_FALSE(fs::exists(tmpfs.View(out / "signals.png")));
  ExpectNothingHalfWritten(tmpfs, out, ref);
}

}  // namespace
}  // namespace afcis
