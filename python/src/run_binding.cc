// afcis.run: `afcis run STUDY` from Python (app/run_command.h): the same run
// folder, catalogue row, summary.json and report.md; returns summary.json's
// text (parsed by the package). On a worker thread with the GIL released;
// Ctrl-C stops it as it stops the CLI (the run is marked "interrupted", what is
// done is kept) and then raises KeyboardInterrupt.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "app/study_checks.h"
#include "app/run_command.h"
#include "base/parallel_for.h"
#include "bindings.h"
#include "interruptible.h"
#include "py_study.h"
#include "study/study_error.h"

namespace afcis::python {

namespace py = pybind11;
namespace fs = std::filesystem;

namespace {

std::string RunStudyFromPython(const PyStudy& s, const std::optional<fs::path>& out, const fs::path& results,
                               std::optional<int> jobs, std::optional<std::uint64_t> seed, bool resume,
                               bool quiet) {
  if (jobs && (*jobs < 1 || *jobs > 4096))
    throw StudyError("run: jobs = " + std::to_string(*jobs) + ": must be in [1, 4096]");
  // The CLI's --seed range: seeds are stored as JSON numbers, exact to 2^53.
  constexpr std::uint64_t kMaxSeed = std::uint64_t{1} << 53;
  if (seed && *seed > kMaxSeed)
    throw StudyError("run: seed = " + std::to_string(*seed) + ": not in range 0 to " + std::to_string(kMaxSeed));
  const std::shared_ptr<const Study> study = s.Get();
  RunOptions options;
  options.out = out.value_or(fs::path());
  options.results_root = results;
  options.jobs = jobs.value_or(DefaultJobs());
  options.memory_limit = DefaultMemoryLimit();  // as the CLI without --max-memory
  options.resume = resume;
  options.seed = seed;
  options.quiet = quiet;
  options.command_line = "afcis.run(" + study->source.string() + ")";
  RunSummary summary;
  RunInterruptible([&](const std::atomic<bool>& stop) { summary = RunStudy(*study, options, &stop); });
  std::ifstream in(summary.run_dir / "summary.json");
  std::ostringstream text;
  text << in.rdbuf();
  if (summary.status == "interrupted") {
    PyErr_SetNone(PyExc_KeyboardInterrupt);
    throw py::error_already_set();
  }
  return text.str();
}

}  // namespace

void RegisterRun(py::module_& m) {
  m.def("_run", &RunStudyFromPython, py::arg("study"), py::arg("out") = py::none(),
        py::arg("results") = fs::path("results"), py::arg("jobs") = py::none(), py::arg("seed") = py::none(),
        py::arg("resume") = false, py::arg("quiet") = true);
}

}  // namespace afcis::python
