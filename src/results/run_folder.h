// What a run folder is, and who is running in it.
//
// A run folder holds the run's study.toml and its summary.json (written at the
// end) or its run.lock (written at the start, removed at the end). `--out`
// must be a new or empty folder, or a run folder of the same study: a new run
// replaces that folder's contents whole, --resume continues it (also a failed
// run's, which keeps only study.toml: the catalogue names it). Anything else
// (the user's own files, another study's run, /etc) is bad input.
//
// run.lock records the process: "pid host boot-id start-ticks". A lock whose
// process no longer exists on this host (or whose pid now belongs to another
// process: a different start time) marks a killed run.
#pragma once

#include <filesystem>
#include <string>

namespace afcis {

bool IsRunFolder(const std::filesystem::path& dir);

// Throws StudyError unless `dir` may take a run of `study_name` (above).
void ClaimRunFolder(const std::filesystem::path& dir, const std::string& study_name, bool resume);

// Removes everything in `dir` but run.lock, for a new run in a claimed folder
// (after its run.lock is taken, so that of two runs into one folder the loser
// removes nothing of the winner's); throws StudyError when it cannot.
void EmptyRunFolder(const std::filesystem::path& dir);

// Throws StudyError if anything in `dir` (at any depth) is a symbolic link:
// a resumed run writes into its folder's subfolders, and would write through one.
void RefuseLinks(const std::filesystem::path& dir);

enum class LockState { kNone, kAlive, kDead, kOtherHost };

// The state of dir/run.lock as seen from this host.
LockState ReadRunLock(const std::filesystem::path& dir, std::string* holder = nullptr);

// Writes dir/run.lock for this process; throws StudyError if a live process
// holds it ("another process (pid N on HOST) is running this run").
void TakeRunLock(const std::filesystem::path& dir);
void ReleaseRunLock(const std::filesystem::path& dir);

}  // namespace afcis
