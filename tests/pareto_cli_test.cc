// `afcis run` of Pareto studies through the real binary: bad input refused
// before anything is written, fronts independent of --jobs and of MPI ranks,
// front points that `afcis simulate` reproduces, --resume after SIGKILL, and
// the committed comfort / travel studies against a random sweep of the same box.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <set>
#include <sstream>

#include "base/json.h"
#include "engine/pareto_problem.h"
#include "cli_support.h"
#include "results/catalog.h"
#include "tuners/pareto_front.h"
#include "tuners/sweep_design.h"

namespace afcis {
namespace {

namespace fs = std::filesystem;
using cli_test::FreshDir;
using cli_test::Slurp;
using json = nlohmann::json;

const fs::path kSource = AFCIS_SOURCE_DIR;

const std::string kTwoObjectives = "[\"rms_body_acc\", \"max_susp_defl\"]";

// A small comfort / travel study: 2 s, two variables, a short budget.
std::string SmallStudy(const std::string& name, const std::string& pareto, const std::string& tune = "max_evals = 16\n",
                       const std::string& objectives = kTwoObjectives) {
  return "[study]\nname = \"" + name + "\"\nkind = \"pareto\"\n[vehicle]\ntyre_contact = \"unilateral\"\n"
         "[controller]\ntype = \"pd_afc\"\n[shaper]\ntype = \"zvdd\"\nfrequency = 1.32\ndamping = 0.21\n"
         "[road]\ntype = \"bump\"\nheight = 0.06\n[simulation]\nduration = 2.0\n"
         "[pareto]\nobjectives = " + objectives + "\n" + pareto +
         "[[constraints]]\nmetric = \"max_susp_defl\"\nmax = 0.06\n"
         "[tune]\nseed = 3\n" + tune +
         "[[tune.variables]]\npath = \"controller.kp\"\nlower = 5000.0\nupper = 60000.0\nscale = \"log\"\n"
         "[[tune.variables]]\npath = \"shaper.frequency\"\nlower = 0.8\nupper = 2.5\n";
}

fs::path Write(const fs::path& dir, const std::string& file, const std::string& text) {
  std::ofstream(dir / file) << text;
  return dir / file;
}

int RunStudyCli(const fs::path& study, const fs::path& results, const fs::path& out, const std::string& extra = "") {
  const cli_test::CliRun r = cli_test::Afcis("run " + study.string() + " --quiet --results " + results.string() +
                                             " --out " + out.string() + " " + extra);
  if (r.status != 0) std::cerr << r.output;
  return r.status;
}

json Summary(const fs::path& run) { return json::parse(Slurp(run / "summary.json")); }

// front.csv as rows of cells.
std::vector<std::vector<std::string>> Csv(const fs::path& file) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(Slurp(file));
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::istringstream l(line);
    for (std::string cell; std::getline(l, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

TEST(ParetoCli, BadInputExitsWithTwoBeforeAnythingIsWritten) {
  struct Case {
    const char* name;
    std::string study;
    std::vector<std::string> expect;
  };
  const std::string m = "max_evals = 16\n";
  const std::vector<Case> cases{
      {"one objective", SmallStudy("bad", "", m, "[\"rms_body_acc\"]"), {"pareto.objectives", "2 or 3 metrics, not 1"}},
      {"four objectives", SmallStudy("bad", "", m, "[\"vdv\", \"rms_tyre_defl\", \"peak_force\", \"rms_body_acc\"]"),
       {"pareto.objectives", "not 4"}},
      {"not a metric", SmallStudy("bad", "", m, "[\"rms_body_acc\", \"comfort\"]"),
       {"study.toml:", "pareto.objectives[1] = \"comfort\"", "not a metric", "rms_tyre_defl"}},
      {"objective twice", SmallStudy("bad", "", m, "[\"vdv\", \"vdv\"]"), {"pareto.objectives[1]", "named twice"}},
      {"unknown method", SmallStudy("bad", "method = \"nsga3\"\n"), {"pareto.method = \"nsga3\"", "\"epsilon\", \"nsga2\", \"moead\""}},
      {"points below 2", SmallStudy("bad", "points = 1\n"), {"pareto.points = 1", "[2,"}},
      {"reference of the wrong size", SmallStudy("bad", "reference = [1.0]\n"), {"pareto.reference", "2 finite numbers"}},
      {"unknown pareto key", SmallStudy("bad", "pionts = 5\n"), {"pareto.pionts", "unknown key"}},
      {"island key with epsilon", SmallStudy("bad", "islands = 2\n"), {"pareto.islands", "\"nsga2\" or \"moead\" only"}},
      {"NSGA-II population", SmallStudy("bad", "method = \"nsga2\"\npopulation = 10\n"), {"pareto.population = 10", "multiple of 4"}},
      {"epsilon without constraints", SmallStudy("bad", "", "algorithm = \"LN_BOBYQA\"\n"),
       {"tune.algorithm = \"LN_BOBYQA\"", "inequality constraints", "LN_COBYLA"}},
      {"time limit", SmallStudy("bad", "", "max_time = 5.0\n"), {"tune.max_time = 5", "must be 0"}},
      {"objective weights", SmallStudy("bad", "") + "[objective]\nweights = { vdv = 1.0 }\n", {"objective.weights", "[pareto]"}},
      {"no [pareto]", "[study]\nname = \"bad\"\nkind = \"pareto\"\n", {"needs a [pareto] section"}},
      {"no variables", SmallStudy("bad", "").substr(0, SmallStudy("bad", "").find("[[tune.variables]]")),
       {"tune.variables"}},
  };
  const fs::path root = FreshDir("pareto_bad");
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const fs::path dir = root / std::to_string(i);
    fs::create_directories(dir);
    const fs::path study = Write(dir, "study.toml", cases[i].study);
    const cli_test::CliRun r = cli_test::Afcis("run " + study.string() + " --results " + (dir / "results").string() +
                                               " --out " + (dir / "out").string());
    EXPECT_EQ(r.status, 2) << cases[i].name << ": " << r.output;
    for (const std::string& fragment : cases[i].expect)
      EXPECT_NE(r.output.find(fragment), std::string::npos) << cases[i].name << ": no \"" << fragment << "\" in " << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << cases[i].name << ": " << r.output;
    // Refused before the run directory or the catalogue exists.
    EXPECT_FALSE(fs::exists(dir / "out")) << cases[i].name;
    EXPECT_FALSE(fs::exists(dir / "results")) << cases[i].name;
  }
}

TEST(ParetoCli, TheFrontDoesNotDependOnJobs) {
  const fs::path dir = FreshDir("pareto_jobs");
  for (const std::string method : {"epsilon", "nsga2", "moead"}) {
    const std::string pareto = method == "epsilon" ? "points = 7\n"
                                                   : "method = \"" + method + "\"\nislands = 3\npopulation = 8\n"
                                                     "generations = 6\nepoch = 2\n";
    const fs::path study = Write(dir, method + ".toml", SmallStudy("jobs_" + method, pareto));
    ASSERT_EQ(RunStudyCli(study, dir / "r", dir / (method + "1"), "--jobs 1"), 0);
    ASSERT_EQ(RunStudyCli(study, dir / "r", dir / (method + "3"), "--jobs 3"), 0);
    const std::string history = Slurp(dir / (method + "1") / "history.csv");
    EXPECT_GT(std::count(history.begin(), history.end(), '\n'), 50) << method;
    EXPECT_EQ(Slurp(dir / (method + "3") / "history.csv"), history) << method;
    EXPECT_EQ(Slurp(dir / (method + "3") / "front.csv"), Slurp(dir / (method + "1") / "front.csv")) << method;
    EXPECT_EQ(Summary(dir / (method + "3"))["hypervolume"], Summary(dir / (method + "1"))["hypervolume"]) << method;
  }
}

TEST(ParetoCli, FrontPointsAndTheKneeReproduceWithSimulate) {
  const fs::path dir = FreshDir("pareto_simulate");
  const fs::path study = Write(dir, "s.toml", SmallStudy("pareto_simulate", "points = 5\n"));
  ASSERT_EQ(RunStudyCli(study, dir / "r", dir / "run"), 0);
  const json summary = Summary(dir / "run");
  EXPECT_EQ(summary["kind"], "pareto");
  EXPECT_EQ(summary["status"], "finished");
  for (const char* key : {"evaluations", "front_size", "hypervolume", "reference_point", "knee"})
    EXPECT_TRUE(summary.contains(key)) << key;
  EXPECT_EQ(summary["reference_point"], json::array({1.0, 1.0}));  // the passive car, normalised
  const std::vector<std::vector<std::string>> front = Csv(dir / "run/front.csv");
  ASSERT_GE(front.size(), 3u);
  EXPECT_EQ(summary["front_size"].get<std::size_t>(), front.size() - 1);
  // Only feasible points: the 6 cm limit holds on the whole front.
  const std::size_t travel = std::find(front[0].begin(), front[0].end(), "max_susp_defl") - front[0].begin();
  ASSERT_LT(travel, front[0].size());
  for (std::size_t row = 1; row < front.size(); ++row) EXPECT_LE(std::stod(front[row][travel]), 0.06);
  const std::size_t knee = summary["knee"]["point"].get<std::size_t>();
  char knee_file[32];
  std::snprintf(knee_file, sizeof knee_file, "front/%03zu.toml", knee);
  EXPECT_EQ(Slurp(dir / "run/knee.toml"), Slurp(dir / "run" / knee_file));

  for (std::size_t row : {std::size_t{1}, front.size() - 1, knee + 1}) {
    char name[32];
    std::snprintf(name, sizeof name, "front/%03zu.toml", row - 1);
    const fs::path out = dir / ("sim" + std::to_string(row));
    const cli_test::CliRun r = cli_test::Afcis("simulate " + (dir / "run" / name).string() + " --quiet --out " + out.string());
    ASSERT_EQ(r.status, 0) << r.output;
    const json metrics = Summary(out)["metrics"];
    // Every metric column of front.csv, to the last bit; the mode level (Goertzel
    // while streaming, an FFT on the trace) within the 1e-9 relative the two forms agree to.
    int compared = 0;
    for (std::size_t c = 0; c < front[0].size(); ++c) {
      if (!metrics.contains(front[0][c])) continue;
      const double streamed = std::stod(front[row][c]), simulated = metrics[front[0][c]].get<double>();
      if (front[0][c] == "mode_psd_db") {
        EXPECT_NEAR(streamed, simulated, 1e-9 * std::abs(simulated)) << name;
      } else {
        EXPECT_EQ(streamed, simulated) << name << " " << front[0][c];
      }
      ++compared;
    }
    EXPECT_EQ(compared, 15);  // every metric of the table, final_mass_estimate included
  }
}

// Evaluations stored so far for `study` (0 while the catalogue cannot be read).
long Stored(const fs::path& catalog, const std::string& study) {
  if (!fs::exists(catalog)) return 0;
  try {
    Catalog c(catalog);
    long n = 0;
    for (const RunRow& r : c.ListRuns(study)) n += r.evaluations;
    return n;
  } catch (const std::exception&) {
    return 0;
  }
}

TEST(ParetoCli, ResumeAfterKillsGivesTheFrontOfAnUninterruptedRun) {
  std::mt19937 rng(17);
  const fs::path dir = FreshDir("pareto_resume");
  const std::vector<std::pair<std::string, std::string>> studies{
      {"resume_eps", "points = 9\n"},
      {"resume_nsga2", "method = \"nsga2\"\nislands = 2\npopulation = 8\ngenerations = 24\nepoch = 3\n"}};
  for (const auto& [name, pareto] : studies) {
    const fs::path study = Write(dir, name + ".toml", SmallStudy(name, pareto, "max_evals = 40\n"));
    ASSERT_EQ(RunStudyCli(study, dir / "ref", dir / (name + "_ref")), 0);
    const long total = Summary(dir / (name + "_ref"))["evaluations"].get<long>();
    const fs::path catalog = dir / "r/catalog.sqlite";
    int kills = 0;
    for (int k = 0; k < 3; ++k) {
      // A seeded random share of what is left, so that every run is killed before it ends.
      const long stored = Stored(catalog, name);
      const long target = stored + std::uniform_int_distribution<long>(1, std::max(2L, (total - stored) / 3))(rng);
      std::vector<std::string> args{"run", study.string(), "--jobs", "2", "--results", (dir / "r").string(), "--out",
                                    (dir / name).string()};
      if (k > 0) args.push_back("--resume");
      kills += cli_test::RunAndKillWhen(args, [&] { return Stored(catalog, name) >= target; });
      Catalog c(catalog);
      ASSERT_EQ(c.IntegrityCheck(), "ok");
    }
    EXPECT_EQ(kills, 3) << name << ": the run finished before it was killed";
    ASSERT_EQ(RunStudyCli(study, dir / "r", dir / name, "--jobs 2 --resume"), 0);
    EXPECT_EQ(Slurp(dir / name / "history.csv"), Slurp(dir / (name + "_ref") / "history.csv")) << name;
    EXPECT_EQ(Slurp(dir / name / "front.csv"), Slurp(dir / (name + "_ref") / "front.csv")) << name;
    Catalog c(catalog);
    const std::vector<RunRow> runs = c.ListRuns(name);
    ASSERT_EQ(runs.size(), 1u);
    EXPECT_EQ(runs[0].status, "finished");
    EXPECT_EQ(runs[0].evaluations, total);
    std::set<std::pair<int, long>> keys;
    for (const EvaluationRow& e : c.Evaluations(runs[0].id)) EXPECT_TRUE(keys.insert({e.start, e.idx}).second);
  }
}

TEST(ParetoCli, OnThreeRanksTheFrontIsThatOfOneThread) {
#ifndef AFCIS_WITH_MPI
  GTEST_SKIP() << "built without MPI";
#else
  ASSERT_EQ(std::system("command -v mpirun > /dev/null"), 0) << "MPI build but no mpirun (openmpi-bin)";
  const fs::path dir = FreshDir("pareto_mpi");
  for (const std::string method : {"epsilon", "nsga2"}) {
    const std::string pareto = method == "epsilon" ? "points = 6\n"
                                                   : "method = \"nsga2\"\nislands = 3\npopulation = 8\ngenerations = 4\nepoch = 2\n";
    const fs::path study = Write(dir, method + ".toml", SmallStudy("mpi_" + method, pareto));
    const std::string mpi = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 mpirun --oversubscribe -np 3 ";
    const fs::path log = dir / (method + ".log");
    ASSERT_EQ(std::system((mpi + cli_test::AfcisBinary() + " run " + study.string() + " --quiet --results " + (dir / "r").string() +
                           " --out " + (dir / (method + "_mpi")).string() + " > " + log.string() + " 2>&1")
                              .c_str()),
              0)
        << Slurp(log);
    ASSERT_EQ(RunStudyCli(study, dir / "r", dir / (method + "_one"), "--jobs 1"), 0);
    EXPECT_EQ(Slurp(dir / (method + "_mpi") / "history.csv"), Slurp(dir / (method + "_one") / "history.csv")) << method;
    EXPECT_EQ(Slurp(dir / (method + "_mpi") / "front.csv"), Slurp(dir / (method + "_one") / "front.csv")) << method;
  }
#endif
}

// The non-dominated feasible set of a random sweep of the study's box (the same
// variables, bounds and scales), through the same objectives.
double RandomSweepHypervolume(const Study& study, long samples, long* front_size) {
  const ParetoProblem pp(study, std::nullopt);
  std::vector<SweepVariable> variables;
  for (const SearchVariable& v : pp.spec.tune.variables) variables.push_back({v.name, v.lower, v.upper, 2, v.log_scale, {}});
  std::vector<std::vector<double>> u;
  DesignGenerator({SweepMethod::kRandom, samples, 20081227}, variables)
      .ForEach(0, samples, [&](long, const std::vector<double>& p) { u.push_back(p); });
  std::vector<std::vector<double>> feasible;
  for (std::size_t first = 0; first < u.size(); first += 512) {
    std::vector<std::vector<double>> xs;
    for (std::size_t i = first; i < std::min(u.size(), first + 512); ++i) {
      std::vector<double> x;
      for (std::size_t d = 0; d < variables.size(); ++d) x.push_back(ValueAt(variables[d], u[i][d]));
      xs.push_back(x);
    }
    for (const MooValue& v : pp.problem.evaluate(xs, 2))
      if (v.Feasible()) feasible.push_back(v.objectives);
  }
  std::vector<std::vector<double>> front;
  for (std::size_t i : NonDominated(feasible)) front.push_back(feasible[i]);
  *front_size = static_cast<long>(front.size());
  return Hypervolume(front, pp.Reference());
}

// Runs the committed study and a random sweep of its box; the front's
// hypervolume must be at least the sweep's, with at most 5000 evaluations.
void ExpectFrontBeatsRandomSweep(const std::string& name) {
  // The README compares against 20 000 points; CI uses 5 000 (AFCIS_PARETO_SWEEP_POINTS overrides).
  const char* env = std::getenv("AFCIS_PARETO_SWEEP_POINTS");
  const long samples = env ? std::atol(env) : 5000;
  const fs::path dir = FreshDir(name);
  const fs::path study = kSource / "studies" / (name + ".toml");
  ASSERT_EQ(RunStudyCli(study, dir / "r", dir / "run", "--jobs 2"), 0);
  const json summary = Summary(dir / "run");
  const long evaluations = summary["evaluations"].get<long>();
  const double front_hv = summary["hypervolume"].get<double>();
  EXPECT_LE(evaluations, 5000);

  long sweep_front = 0;
  const double sweep_hv = RandomSweepHypervolume(LoadStudy(study), samples, &sweep_front);
  std::cout << name << ": front hypervolume " << front_hv << " (" << evaluations << " evaluations, "
            << summary["front_size"] << " front points); random sweep of " << samples << " points: " << sweep_hv
            << " (" << sweep_front << " non-dominated)\n";
  ::testing::Test::RecordProperty("front_hypervolume", std::to_string(front_hv));
  ::testing::Test::RecordProperty("sweep_hypervolume", std::to_string(sweep_hv));
  EXPECT_GT(sweep_hv, 0.0);
  EXPECT_GE(front_hv, sweep_hv);
}

TEST(ParetoCli, ComfortTravelFrontBeatsARandomSweepOfTheSameBoxWithAtMost5000Evaluations) {
  ExpectFrontBeatsRandomSweep("pareto_comfort_travel");
}

TEST(ParetoCli, ComfortTravelGripFrontBeatsARandomSweepOfTheSameBoxWithAtMost5000Evaluations) {
  ExpectFrontBeatsRandomSweep("pareto_comfort_travel_grip");
}

}  // namespace
}  // namespace afcis
