// The settling time is defined on transient roads only (docs/model.md section 7):
// on a bump, step or csv road it is measured; on a sine or iso8608 road, which
// excites the car to the end, it is not reported (NaN in memory, null in JSON,
// "n/a" in tables), never_settled does not fire, and an objective or constraint
// on it there is refused where it is written.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include "base/json.h"
#include <stdexcept>
#include <string>

#include "cli_support.h"
#include "objectives/composite_objective.h"
#include "objectives/simulate_metrics.h"
#include "objectives/streaming_metrics.h"
#include "objectives/trace_metrics.h"
#include "results/run_warnings.h"
#include "results/summary_json.h"
#include "sim/simulator.h"

namespace afcis {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using cli_test::Afcis;
using cli_test::Slurp;

SimulationConfig OnRoad(RoadType type) {
  SimulationConfig c;
  c.road.type = type;
  c.simulation.duration = 2.0;
  return c;
}

TEST(SettlingScope, MeasuredOnTransientRoadsOnly) {
  for (RoadType type : {RoadType::kBump, RoadType::kStep, RoadType::kSine, RoadType::kIso8608}) {
    const SimulationConfig c = OnRoad(type);
    const bool transient = type != RoadType::kSine && type != RoadType::kIso8608;
    EXPECT_EQ(IsTransientRoad(type), transient) << RoadTypeName(type);
    const TraceResult run = SimulateTrace(c);
    const MetricContext ctx =
        MakeMetricContext(c, PsdOptions{}, FinalReference(c, MakeSimulationRoad(c), DesignShaper(c.shaper)));
    EXPECT_EQ(ctx.settling_defined, transient) << RoadTypeName(type);
    const Metrics stored = ComputeMetrics(run.trace, ctx);
    const Metrics streamed = SimulateMetrics(c, PsdOptions{}).metrics;
    EXPECT_EQ(std::isnan(stored.settling_time), !transient) << RoadTypeName(type);
    EXPECT_EQ(std::isnan(streamed.settling_time), !transient) << RoadTypeName(type);
    if (transient) EXPECT_GT(stored.settling_time, 0.5) << RoadTypeName(type);
    // The other metrics do not depend on it.
    MetricContext defined = ctx;
    defined.settling_defined = true;
    const Metrics both = ComputeMetrics(run.trace, defined);
    for (const MetricInfo& m : kMetricTable)
      if (m.name != "settling_time") EXPECT_EQ(stored.*m.member, both.*m.member) << m.name;
  }
}

TEST(SettlingScope, NullInJsonAndNaNWhenReadBack) {
  Metrics m;
  m.settling_time = std::nan("");
  m.rms_body_acc = 0.5;
  EXPECT_TRUE(MetricsJson(m)["settling_time"].is_null());  // in memory too, not a NaN dumped as null
  const json j = json::parse(MetricsJson(m).dump());
  EXPECT_TRUE(j["settling_time"].is_null());
  EXPECT_EQ(j["rms_body_acc"].get<double>(), 0.5);
  EXPECT_TRUE(std::isnan(MetricsFromJson(j).settling_time));
}

TEST(SettlingScope, NeverSettledOnTransientRoadsOnly) {
  Metrics m;
  for (RoadType type : {RoadType::kStep, RoadType::kSine, RoadType::kIso8608}) {
    const SimulationConfig c = OnRoad(type);
    m.settling_time = c.simulation.duration;  // as a run that never settled
    bool warned = false;
    for (const RunWarning& w : MetricWarnings("run", m, c)) warned = warned || w.code == "never_settled";
    EXPECT_EQ(warned, type == RoadType::kStep) << RoadTypeName(type);
  }
}

TEST(SettlingScope, ObjectiveOnASineScenarioIsRefused) {
  ObjectiveSpec spec;
  spec.terms = {{*FindMetric("rms_body_acc"), 1.0}};
  const std::vector<Scenario> roads{{"bump", OnRoad(RoadType::kBump)}, {"sine", OnRoad(RoadType::kSine)}};
  EXPECT_NO_THROW(CompositeObjective(spec, roads, PsdOptions{}));
  ObjectiveSpec constrained = spec;
  constrained.constraints = {{*FindMetric("settling_time"), 2.0}};
  EXPECT_NO_THROW(CompositeObjective(constrained, {roads[0]}, PsdOptions{}));
  for (const ObjectiveSpec& s : {constrained, ObjectiveSpec{{{*FindMetric("settling_time"), 1.0}}}}) {
    try {
      CompositeObjective(s, roads, PsdOptions{});
      ADD_FAILURE() << "accepted settling_time on a sine scenario";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("scenario 'sine' runs on a sine road"), std::string::npos) << e.what();
    }
  }
}

class SettlingCli : public cli_test::ScratchDirTest {
 protected:
  SettlingCli() : ScratchDirTest("settling") {}
  fs::path Write(const std::string& name, const std::string& text) {
    const fs::path file = dir_ / name;
    std::ofstream(file) << text;
    return file;
  }
};

TEST_F(SettlingCli, SineAndIsoRunsReportNoSettlingTime) {
  for (const std::string road : {"type = \"sine\"", "type = \"iso8608\"\nclass = \"D\""}) {
    const fs::path study = Write("s.toml", "[study]\nname = \"s\"\n[road]\n" + road + "\n[simulation]\nduration = 2.0\n");
    const auto r = Afcis("simulate " + study.string() + " --out " + (dir_ / "s").string());
    ASSERT_EQ(r.status, 0) << r.output;
    const json s = json::parse(Slurp(dir_ / "s/summary.json"));
    EXPECT_TRUE(s["metrics"]["settling_time"].is_null()) << road << s["metrics"];
    EXPECT_TRUE(s["metrics"]["rms_body_acc"].is_number());
    for (const json& w : s["warnings"]) EXPECT_NE(w["code"], "never_settled") << road;
    fs::remove_all(dir_ / "s");
  }
  // A compare on a sine road: "n/a" in the table's settling column, null in summary.json.
  const fs::path compare =
      Write("c.toml", "[study]\nname = \"c\"\nkind = \"compare\"\n[road]\ntype = \"sine\"\n"
                      "[simulation]\nduration = 2.0\n[[variants]]\nname = \"afc\"\n");
  const auto r = Afcis("run " + compare.string() + " --quiet --results " + dir_.string() + " --out " +
                       (dir_ / "c").string());
  ASSERT_EQ(r.status, 0) << r.output;
  const json s = json::parse(Slurp(dir_ / "c/summary.json"));
  for (const json& v : s["variants"]) EXPECT_TRUE(v["metrics"]["settling_time"].is_null()) << v["name"];
  EXPECT_NE(Slurp(dir_ / "c/report.md").find("| n/a |"), std::string::npos);
  EXPECT_EQ(s.dump().find("never_settled"), std::string::npos);
}

constexpr const char* kTune =
    "[study]\nname = \"t\"\nkind = \"tune\"\n[road]\ntype = \"sine\"\n"
    "[tune]\nmax_evals = 4\n[[tune.variables]]\npath = \"controller.kp\"\nlower = 5000.0\nupper = 60000.0\n";

TEST_F(SettlingCli, SettlingObjectiveOnANonTransientRoadIsRefusedWhereItIsWritten) {
  struct Case {
    std::string text, where;
  };
  const std::vector<Case> cases{
      {std::string(kTune) + "[objective]\nweights = { rms_body_acc = 1.0, settling_time = 0.5 }\n",
       "objective.weights.settling_time"},
      {std::string(kTune) + "[[constraints]]\nmetric = \"settling_time\"\nmax = 2.0\n", "constraints[0].metric"},
      // The study's road is a bump; a scenario's is an ISO road.
      {"[study]\nname = \"t\"\nkind = \"tune\"\n[objective]\nweights = { settling_time = 1.0 }\n"
       "[[objective.scenarios]]\nname = \"rough\"\n\"road.type\" = \"iso8608\"\n"
       "[tune]\nmax_evals = 4\n[[tune.variables]]\npath = \"controller.kp\"\nlower = 5000.0\nupper = 60000.0\n",
       "objective.weights.settling_time"},
      {"[study]\nname = \"p\"\nkind = \"pareto\"\n[road]\ntype = \"sine\"\n"
       "[pareto]\nobjectives = [\"rms_body_acc\", \"settling_time\"]\npoints = 4\n"
       "[tune]\nmax_evals = 4\n[[tune.variables]]\npath = \"controller.kp\"\nlower = 5000.0\nupper = 60000.0\n",
       "pareto.objectives"},
      {"[study]\nname = \"w\"\nkind = \"sweep\"\n[objective]\nweights = { settling_time = 1.0 }\n"
       "[sweep]\nmethod = \"grid\"\n[[sweep.variables]]\npath = \"road.type\"\nvalues = [\"bump\", \"sine\"]\n",
       "objective.weights.settling_time"},
  };
  for (const Case& c : cases) {
    const fs::path study = Write("bad.toml", c.text);
    const auto r = Afcis("validate " + study.string());
    EXPECT_EQ(r.status, 2) << c.text << r.output;
    EXPECT_NE(r.output.find("bad.toml:"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(c.where), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("settling_time is defined on transient roads only"), std::string::npos) << r.output;
  }
  // The same objective on a step road is accepted.
  const fs::path ok = Write("ok.toml", std::string(kTune).replace(std::string(kTune).find("sine"), 4, "step") +
                                           "[objective]\nweights = { settling_time = 1.0 }\n");
  const auto r = Afcis("validate " + ok.string());
  EXPECT_EQ(r.status, 0) << r.output;
}

}  // namespace
}  // namespace afcis
