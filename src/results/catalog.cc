#include "results/catalog.h"

#include <sqlite3.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <limits>
#include <ctime>
#include <memory>
#include <stdexcept>

namespace afcis {
namespace {

using Statement = std::unique_ptr<sqlite3_stmt, decltype(&sqlite3_finalize)>;

// SQLite reports a full disk as SQLITE_FULL ("database or disk is full", a
// write to the -wal or the file) or as "disk I/O error" (growing the -shm
// index); say what happened, and where. The system errno is kept from the last
// I/O or open error only, so it counts for those codes alone.
bool NoSpace(sqlite3* db) {
  const int code = sqlite3_errcode(db);
  const int err = sqlite3_system_errno(db);
  return code == SQLITE_FULL ||
         ((code == SQLITE_IOERR || code == SQLITE_CANTOPEN) && (err == ENOSPC || err == EDQUOT));
}

// A reader that cannot create or grow the -shm index: no space, or a folder it
// cannot write (a read-only filesystem or permissions). A live run's folder is
// writable, so a reader there never takes the immutable path (it would read a
// stale catalogue).
bool CannotMapIndex(sqlite3* db, const std::filesystem::path& file) {
  if (NoSpace(db)) return true;
  const std::string folder = std::filesystem::absolute(file).parent_path().string();
  struct statvfs fs {};
  return (::statvfs(folder.c_str(), &fs) == 0 && (fs.f_flag & ST_RDONLY)) || ::access(folder.c_str(), W_OK) != 0;
}

std::string ErrorOf(sqlite3* db) {
  if (NoSpace(db)) return std::string("no space left on device (") + sqlite3_db_filename(db, "main") + ")";
  return sqlite3_errmsg(db);
}

[[noreturn]] void Fail(sqlite3* db, const std::string& what) {
  throw std::runtime_error("results catalogue: " + what + ": " + ErrorOf(db));
}

Statement Prepare(sqlite3* db, const char* sql) {
  sqlite3_stmt* stmt = nullptr;
  if (sqlite3_prepare_v2(db, sql, -1, &stmt, nullptr) != SQLITE_OK) Fail(db, "prepare");
  return Statement(stmt, &sqlite3_finalize);
}

void Bind(sqlite3_stmt* s, int i, const std::string& text) {
  sqlite3_bind_text(s, i, text.c_str(), static_cast<int>(text.size()), SQLITE_TRANSIENT);
}

std::string Text(sqlite3_stmt* s, int col) {
  const auto* p = sqlite3_column_text(s, col);
  return p ? reinterpret_cast<const char*>(p) : "";
}

// A writer waits this long for another process's transaction before failing.
constexpr int kBusyTimeoutMs = 10000;

// Opens `name` (a path, or a file: URI with SQLITE_OPEN_URI); errors name `file`.
sqlite3* OpenDatabase(const std::string& name, int flags, const std::filesystem::path& file) {
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(name.c_str(), &db, flags, nullptr) != SQLITE_OK) {
    const std::string why = db ? ErrorOf(db) : "out of memory";
    sqlite3_close(db);
    throw std::runtime_error("results catalogue: cannot open " + file.string() + ": " + why);
  }
  sqlite3_busy_timeout(db, kBusyTimeoutMs);
  return db;
}

// file:PATH?immutable=1 (RFC 3986 escapes for what SQLite's URI parser reads
// as syntax): SQLite reads the file as it is, with no -wal, -shm or lock.
std::string ImmutableUri(const std::filesystem::path& file) {
  std::string uri = "file:";
  for (const char c : std::filesystem::absolute(file).lexically_normal().string()) {
    if (c == '%' || c == '?' || c == '#') {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X", static_cast<unsigned char>(c));
      uri += hex;
    } else {
      uri += c;
    }
  }
  return uri + "?immutable=1";
}

// True when the catalogue's -wal holds nothing the file lacks (none, or empty).
bool WalIsEmpty(const std::filesystem::path& file) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(file.string() + "-wal", ec);
  return ec || size == 0;
}

constexpr const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS runs (
  id INTEGER PRIMARY KEY,
  run_id TEXT NOT NULL UNIQUE,
  study TEXT NOT NULL,
  kind TEXT NOT NULL,
  study_hash TEXT NOT NULL,
  seed INTEGER NOT NULL,
  started TEXT NOT NULL,
  ended TEXT,
  status TEXT NOT NULL,
  run_dir TEXT NOT NULL
);
CREATE TABLE IF NOT EXISTS evaluations (
  run INTEGER NOT NULL REFERENCES runs(id),
  idx INTEGER NOT NULL,
  start INTEGER NOT NULL,
  parameters TEXT NOT NULL,
  objective REAL,
  feasible INTEGER NOT NULL,
  diverged INTEGER NOT NULL,
  metrics TEXT NOT NULL,
  PRIMARY KEY (run, start, idx)
);
CREATE INDEX IF NOT EXISTS runs_by_study ON runs(study);
)sql";

}  // namespace

std::string UtcNow(const char* format) {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, format, &tm);
  return buf;
}

Catalog::Catalog(const std::filesystem::path& file, CatalogAccess access)
    : db_(nullptr, &sqlite3_close), folder_(std::filesystem::absolute(file).parent_path()) {
  const bool read_only = access == CatalogAccess::kReadOnly;
  std::error_code ec;
  if (file.has_parent_path() && !read_only) std::filesystem::create_directories(file.parent_path(), ec);
  db_.reset(OpenDatabase(file.string(), read_only ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE,
                         file));
  if (read_only) {
    // A reader of a WAL file maps its -shm index, which it must create or grow:
    // on a full disk or in a read-only folder, a catalogue whose -wal is empty
    // (closed cleanly) is read as the immutable file it then is. Only then: a
    // probe that fails because a writer is busy (a live run) must not read the
    // file as immutable, or it reads a stale catalogue. Otherwise the file as it
    // is: nothing written.
    if (sqlite3_exec(db_.get(), "SELECT 1 FROM sqlite_master LIMIT 1", nullptr, nullptr, nullptr) != SQLITE_OK &&
        CannotMapIndex(db_.get(), file) && WalIsEmpty(file))
      db_.reset(OpenDatabase(ImmutableUri(file), SQLITE_OPEN_READONLY | SQLITE_OPEN_URI, file));
    return;
  }
  Execute("PRAGMA journal_mode=WAL;");
  Execute("PRAGMA synchronous=NORMAL;");
  Execute("PRAGMA foreign_keys=ON;");
  Execute(kSchema);
  // A read-only file (or folder) fails here, before a run folder is made for it.
  Execute("BEGIN IMMEDIATE; COMMIT;");
}

void Catalog::Execute(const char* sql) const {
  if (sqlite3_exec(db_.get(), sql, nullptr, nullptr, nullptr) != SQLITE_OK)
    throw std::runtime_error("results catalogue: " + ErrorOf(db_.get()));
}

long Catalog::BeginRun(const RunRow& run, std::string* run_id) {
  std::lock_guard lock(mutex_);
  // Another process may have taken run.run_id since it was chosen: then the
  // next free one of run_id-2, run_id-3, ..., looked up and inserted in one
  // write transaction (BEGIN IMMEDIATE: concurrent runs take turns).
  Execute("BEGIN IMMEDIATE;");
  try {
    std::string id = run.run_id;
    for (int n = 2; run_id && n < 100000; ++n) {
      Statement probe = Prepare(db_.get(), "SELECT 1 FROM runs WHERE run_id = ?");
      Bind(probe.get(), 1, id);
      if (sqlite3_step(probe.get()) != SQLITE_ROW) break;
      id = run.run_id + "-" + std::to_string(n);
    }
    Statement s = Prepare(db_.get(),
                          "INSERT INTO runs (run_id, study, kind, study_hash, seed, started, status, "
                          "run_dir) VALUES (?, ?, ?, ?, ?, ?, 'running', ?)");
    Bind(s.get(), 1, id);
    Bind(s.get(), 2, run.study);
    Bind(s.get(), 3, run.kind);
    Bind(s.get(), 4, run.study_hash);
    sqlite3_bind_int64(s.get(), 5, static_cast<sqlite3_int64>(run.seed));
    Bind(s.get(), 6, run.started.empty() ? UtcNow() : run.started);
    Bind(s.get(), 7, run.run_dir);
    if (sqlite3_step(s.get()) != SQLITE_DONE) Fail(db_.get(), "insert run " + id);
    const long row = static_cast<long>(sqlite3_last_insert_rowid(db_.get()));
    Execute("COMMIT;");
    if (run_id) *run_id = id;
    return row;
  } catch (...) {
    sqlite3_exec(db_.get(), "ROLLBACK;", nullptr, nullptr, nullptr);
    throw;
  }
}

void Catalog::FinishRun(long run, const std::string& status) {
  std::lock_guard lock(mutex_);
  Statement s = Prepare(db_.get(), "UPDATE runs SET ended = ?, status = ? WHERE id = ?");
  Bind(s.get(), 1, UtcNow());
  Bind(s.get(), 2, status);
  sqlite3_bind_int64(s.get(), 3, run);
  if (sqlite3_step(s.get()) != SQLITE_DONE) Fail(db_.get(), "finish run");
}

void Catalog::AddEvaluations(long run, const std::vector<EvaluationRow>& rows) {
  if (rows.empty()) return;
  std::lock_guard lock(mutex_);
  Execute("BEGIN IMMEDIATE;");
  try {
    Statement s = Prepare(db_.get(),
                          "INSERT INTO evaluations (run, idx, start, parameters, objective, "
                          "feasible, diverged, metrics) VALUES (?, ?, ?, ?, ?, ?, ?, ?)");
    for (const EvaluationRow& r : rows) {
      sqlite3_reset(s.get());
      sqlite3_bind_int64(s.get(), 1, run);
      sqlite3_bind_int64(s.get(), 2, r.idx);
      sqlite3_bind_int(s.get(), 3, r.start);
      Bind(s.get(), 4, r.parameters);
      sqlite3_bind_double(s.get(), 5, r.objective);
      sqlite3_bind_int(s.get(), 6, r.feasible);
      sqlite3_bind_int(s.get(), 7, r.diverged);
      Bind(s.get(), 8, r.metrics);
      if (sqlite3_step(s.get()) != SQLITE_DONE) Fail(db_.get(), "insert evaluation");
    }
    Execute("COMMIT;");
  } catch (...) {
    sqlite3_exec(db_.get(), "ROLLBACK;", nullptr, nullptr, nullptr);
    throw;
  }
}

std::vector<RunRow> Catalog::ListRuns(const std::optional<std::string>& study) const {
  std::lock_guard lock(mutex_);
  Statement s = Prepare(
      db_.get(),
      "SELECT r.id, r.run_id, r.study, r.kind, r.study_hash, r.seed, r.started, "
      "COALESCE(r.ended, ''), r.status, r.run_dir, "
      "(SELECT COUNT(*) FROM evaluations e WHERE e.run = r.id), "
      "(SELECT MIN(e.objective) FROM evaluations e WHERE e.run = r.id AND e.feasible = 1) "
      "FROM runs r WHERE (?1 IS NULL OR r.study = ?1) ORDER BY r.id");
  if (study) Bind(s.get(), 1, *study);
  std::vector<RunRow> out;
  while (sqlite3_step(s.get()) == SQLITE_ROW) {
    RunRow r;
    r.id = static_cast<long>(sqlite3_column_int64(s.get(), 0));
    r.run_id = Text(s.get(), 1);
    r.study = Text(s.get(), 2);
    r.kind = Text(s.get(), 3);
    r.study_hash = Text(s.get(), 4);
    r.seed = static_cast<std::uint64_t>(sqlite3_column_int64(s.get(), 5));
    r.started = Text(s.get(), 6);
    r.ended = Text(s.get(), 7);
    r.status = Text(s.get(), 8);
    r.run_dir = Text(s.get(), 9);
    r.evaluations = static_cast<long>(sqlite3_column_int64(s.get(), 10));
    r.best_objective = sqlite3_column_type(s.get(), 11) == SQLITE_NULL
                           ? std::numeric_limits<double>::quiet_NaN()
                           : sqlite3_column_double(s.get(), 11);
    out.push_back(std::move(r));
  }
  return out;
}

std::vector<EvaluationRow> Catalog::Evaluations(long run) const {
  std::lock_guard lock(mutex_);
  Statement s = Prepare(db_.get(),
                        "SELECT idx, start, parameters, objective, feasible, diverged, metrics "
                        "FROM evaluations WHERE run = ? ORDER BY start, idx");
  sqlite3_bind_int64(s.get(), 1, run);
  std::vector<EvaluationRow> out;
  while (sqlite3_step(s.get()) == SQLITE_ROW) {
    EvaluationRow r;
    r.idx = static_cast<long>(sqlite3_column_int64(s.get(), 0));
    r.start = sqlite3_column_int(s.get(), 1);
    r.parameters = Text(s.get(), 2);
    r.objective = sqlite3_column_type(s.get(), 3) == SQLITE_NULL
                      ? std::numeric_limits<double>::quiet_NaN()
                      : sqlite3_column_double(s.get(), 3);
    r.feasible = sqlite3_column_int(s.get(), 4) != 0;
    r.diverged = sqlite3_column_int(s.get(), 5) != 0;
    r.metrics = Text(s.get(), 6);
    out.push_back(std::move(r));
  }
  return out;
}

std::vector<long> Catalog::PointIndices(long run) const {
  std::lock_guard lock(mutex_);
  Statement s = Prepare(db_.get(), "SELECT idx FROM evaluations WHERE run = ? AND start = 0 ORDER BY idx");
  sqlite3_bind_int64(s.get(), 1, run);
  std::vector<long> out;
  while (sqlite3_step(s.get()) == SQLITE_ROW) out.push_back(static_cast<long>(sqlite3_column_int64(s.get(), 0)));
  return out;
}

std::optional<RunRow> Catalog::FindResumable(const std::string& study, const std::string& hash,
                                             const std::optional<std::filesystem::path>& run_dir) const {
  const auto same_folder = [&](const RunRow& r) {
    std::error_code ec_row, ec_dir;
    // Relative to the catalogue's folder (absolute in older catalogues).
    const auto row = std::filesystem::weakly_canonical(folder_ / r.run_dir, ec_row);
    const auto dir = std::filesystem::weakly_canonical(*run_dir, ec_dir);
    return !ec_row && !ec_dir && row == dir;
  };
  const std::vector<RunRow> runs = ListRuns(study);
  for (auto r = runs.rbegin(); r != runs.rend(); ++r)
    if (r->study_hash == hash && r->status != "finished" && (!run_dir || same_folder(*r))) return *r;
  return std::nullopt;
}

bool Catalog::HasRunId(const std::string& run_id) const {
  std::lock_guard lock(mutex_);
  Statement s = Prepare(db_.get(), "SELECT 1 FROM runs WHERE run_id = ?");
  Bind(s.get(), 1, run_id);
  return sqlite3_step(s.get()) == SQLITE_ROW;
}

void Catalog::ReopenRun(long run) {
  std::lock_guard lock(mutex_);
  Statement s = Prepare(db_.get(), "UPDATE runs SET ended = NULL, status = 'running' WHERE id = ?");
  sqlite3_bind_int64(s.get(), 1, run);
  if (sqlite3_step(s.get()) != SQLITE_DONE) Fail(db_.get(), "reopen run");
}

std::string Catalog::IntegrityCheck() const {
  std::lock_guard lock(mutex_);
  Statement s = Prepare(db_.get(), "PRAGMA integrity_check");
  std::string result;
  while (sqlite3_step(s.get()) == SQLITE_ROW) result += Text(s.get(), 0);
  return result;
}

}  // namespace afcis
