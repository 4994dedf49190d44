#include "results/plot_manifest.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <system_error>

#include "results/plot_spec.h"

namespace afcis {
namespace fs = std::filesystem;
using json = nlohmann::json;
namespace {

// The plot object on the first line of a script (null if there is none).
json PlotOfScript(const fs::path& file) {
  // O_NONBLOCK: a FIFO never blocks the open; only regular files are listed.
  const int fd = ::open(file.c_str(), O_RDONLY | O_NONBLOCK | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return nullptr;
  std::string line(1 << 20, '\0');
  const ssize_t n = ::read(fd, line.data(), line.size());
  ::close(fd);
  line.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
  line = line.substr(0, line.find('\n'));
  if (line.rfind(kPlotLinePrefix, 0) != 0) return nullptr;
  return json::parse(line.substr(kPlotLinePrefix.size()), nullptr, /*allow_exceptions=*/false);
}

bool PlainName(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
}

// `dir` (inside root, lexically) is a directory and no link takes it out of root.
bool RealFolderInside(const fs::path& dir, const fs::path& root) {
  std::error_code ec, root_ec;
  const fs::path real = fs::canonical(dir, ec), real_root = fs::canonical(root, root_ec);
  if (ec || root_ec || !fs::is_directory(real, ec)) return false;
  const auto [end, _] = std::mismatch(real_root.begin(), real_root.end(), real.begin(), real.end());
  return end == real_root.end();
}

}  // namespace

json PlotManifest(const fs::path& run_dir) {
  std::vector<std::string> scripts;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(run_dir, ec); !ec && it != fs::end(it); it.increment(ec))
    if (it->is_regular_file(ec) && !it->is_symlink(ec) && it->path().extension() == ".gp")
      scripts.push_back(fs::relative(it->path(), run_dir).generic_string());
  std::sort(scripts.begin(), scripts.end());
  json manifest = json::array();
  for (const std::string& s : scripts) {
    json plot = PlotOfScript(run_dir / s);
    if (plot.is_object()) manifest.push_back({{"script", s}, {"plot", std::move(plot)}});
  }
  return manifest;
}

std::vector<ManifestPlot> CheckPlotManifest(const json& manifest, const fs::path& run_dir) {
  std::vector<ManifestPlot> out;
  if (!manifest.is_array()) return out;
  for (const json& entry : manifest) {
    const json script = entry.is_object() ? entry.value("script", json()) : json();
    const fs::path rel(script.is_string() ? script.get<std::string>() : "");
    ManifestPlot p{run_dir / rel, entry.is_object() ? entry.value("plot", json()) : json(), ""};
    if (rel.empty() || rel.is_absolute() || rel.extension() != ".gp" || !PlainName(rel.stem().string()) ||
        std::find(rel.begin(), rel.end(), "..") != rel.end()) {
      p.problem = "not a relative path to a .gp script inside the run folder";
    } else if (!RealFolderInside(p.script.parent_path(), run_dir)) {
      p.problem = "its folder is missing or not a folder inside the run folder";
    } else if (!p.plot.is_object()) {
      p.problem = "no plot recorded for it";
    } else {
      p.plot["name"] = rel.stem().string();
    }
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace afcis
