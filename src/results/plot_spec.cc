#include "results/plot_spec.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "base/interrupted.h"
#include "results/atomic_file.h"
#include "results/bode_plot.h"
#include "results/child_process.h"
#include "results/fit_report.h"
#include "results/pareto_plot.h"
#include "results/sweep_plot.h"

namespace afcis {
namespace fs = std::filesystem;
using json = nlohmann::json;

std::string PlotScript(const json& plot, const std::string& output, PlotDataFiles& files) {
  using Builder = std::string (*)(const json&, const std::string&, PlotDataFiles&);
  static const std::pair<std::string_view, Builder> kTypes[] = {
      {"signals", SignalsScript}, {"psd", PsdScript},   {"history", HistoryScript},
      {"sensitivity", SensitivityScript}, {"bode", BodeScript}, {"sweep", SweepScript},
      {"pareto_front", ParetoFrontScript}, {"fit", FitScript}};
  const std::string type = plot.at("type").get<std::string>();
  for (const auto& [name, build] : kTypes)
    if (name == type) return build(plot, output, files);
  throw std::runtime_error("unknown plot type \"" + type + "\"");
}

namespace {

// A PNG ends with its IEND chunk: 0000 0000 "IEND" AE42 6082.
bool EndsLikeAPng(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  char tail[8] = {};
  in.seekg(-8, std::ios::end);
  return in.read(tail, sizeof tail) && std::memcmp(tail, "IEND\xAE\x42\x60\x82", 8) == 0;
}

bool Inside(const fs::path& file, const fs::path& root) {
  std::error_code ec, root_ec;
  const fs::path real = fs::canonical(file, ec), real_root = fs::canonical(root, root_ec);
  if (ec || root_ec) return false;
  const auto [end, _] = std::mismatch(real_root.begin(), real_root.end(), real.begin(), real.end());
  return end == real_root.end();
}

// Why gnuplot must not read one of `files` (relative to dir), if it must not.
std::optional<std::string> RefusedDataFile(const fs::path& dir, const fs::path& root, const PlotDataFiles& files) {
  for (const std::string& f : files) {
    const fs::path p = f.front() == '/' ? fs::path(f) : dir / f;
    struct stat st {};
    if (::lstat(p.c_str(), &st) != 0) continue;  // missing: gnuplot warns and draws the rest
    if (!Inside(p, root)) return p.string() + " is outside " + root.string();
    if (::stat(p.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return p.string() + " is not a regular file";
  }
  return std::nullopt;
}

// A new file from a mkstemp template; empty when it cannot be made.
std::string TemporaryFile(const fs::path& pattern, std::string_view content) {
  std::string name = pattern.string();
  const int fd = ::mkstemp(name.data());
  if (fd < 0) return "";
  bool ok = ::fchmod(fd, 0644) == 0;
  for (std::size_t done = 0; ok && done < content.size();) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0 && errno == EINTR) continue;
    ok = n > 0;
    done += n > 0 ? static_cast<std::size_t>(n) : 0;
  }
  if (::close(fd) != 0 || !ok) {
    ::unlink(name.c_str());
    return "";
  }
  return name;
}

// gnuplot on a private copy of the script, drawing a temporary PNG renamed into place.
bool Gnuplot(const fs::path& dir, const std::string& name, const json& plot) {
  const fs::path script_file = dir / (name + ".gp"), png = dir / (name + ".png");
  const std::string tmp_png = TemporaryFile(dir / ("." + name + ".png.XXXXXX"), "");
  PlotDataFiles files;
  const std::string script =
      tmp_png.empty() ? "" : TemporaryFile(fs::temp_directory_path() / "afcis-plot-XXXXXX",
                                           PlotScript(plot, fs::path(tmp_png).filename().string(), files));
  if (tmp_png.empty() || script.empty()) {
    if (!tmp_png.empty()) ::unlink(tmp_png.c_str());
    std::fprintf(stderr, "afcis: warning: %s not drawn: cannot create a temporary file (%s)\n", png.c_str(),
                 std::strerror(errno));
    return false;
  }
  // No shell: gnuplot gets the script's name as its one argument, in `dir`.
  const auto result = RunProgram({"gnuplot", script}, dir, /*capture_output=*/false);
  ::unlink(script.c_str());
  const bool drawn = result && result->exit_code == 0;
  // gnuplot exits 0 with a cut PNG when the disk fills: nothing half-written is
  // kept. A complete PNG of a script that failed in part (a data file missing
  // from one panel) is kept, with the warning below.
  const bool complete = EndsLikeAPng(tmp_png) && ::rename(tmp_png.c_str(), png.c_str()) == 0;
  if (drawn && complete) return true;
  if (!complete) ::unlink(tmp_png.c_str());
  if (drawn) {
    std::fprintf(stderr, "afcis: warning: gnuplot %s left %s incomplete (no space left on device?) and it was "
                 "removed; the plot can be drawn later with `gnuplot %s.gp`\n",
                 script_file.c_str(), png.c_str(), name.c_str());
    return false;
  }
  // The data is safe in the run's CSV files: a missing plot is a warning.
  std::fprintf(stderr,
               "afcis: warning: gnuplot %s on %s; the plot can be drawn later "
               "with `gnuplot %s.gp` (Debian package gnuplot-nox)\n",
               result ? ("failed (exit status " + std::to_string(result->exit_code) + ")").c_str()
                      : "could not be started",
               script_file.c_str(), name.c_str());
  return false;
}

}  // namespace

bool DrawPlot(const fs::path& dir, const json& plot, const fs::path& root) {
  const std::string name = plot.at("name").get<std::string>();
  if (name.empty() || name.front() == '.' || name.find_first_of("/\\") != std::string::npos)
    throw std::runtime_error("plot name \"" + name + "\" is not a plain file name");
  PlotDataFiles files;
  const std::string script = PlotScript(plot, name + ".png", files);
  WriteFileAtomically(dir / (name + ".gp"),
                      std::string(kPlotLinePrefix) + plot.dump(-1, ' ', false, json::error_handler_t::replace) +
                          "\n" + script);
  if (StopRequested().load()) {
    std::fprintf(stderr, "afcis: warning: interrupted: %s not drawn (`afcis report RUN_DIR` draws it)\n",
                 (dir / (name + ".png")).c_str());
    return false;
  }
  if (const std::optional<std::string> refused = RefusedDataFile(dir, root.empty() ? dir : root, files)) {
    std::fprintf(stderr, "afcis: warning: %s not drawn: its data file %s\n", (dir / (name + ".png")).c_str(),
                 refused->c_str());
    return false;
  }
  return Gnuplot(dir, name, plot);
}

}  // namespace afcis
