// The bad-input catalogue: hostile study files, overrides and data files
// through the real binary. Each must exit with status 2 and a message naming
// the place and what is allowed, write nothing outside its output directory
// and leave no summary.json behind.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli_support.h"
#include "results/catalog.h"

namespace afcis {
namespace {

namespace fs = std::filesystem;

struct BadInput {
  const char* name;
  std::string study;                                    // study.toml contents
  std::vector<std::pair<std::string, std::string>> files;  // extra files next to it
  std::string args;                                     // after the study path
  std::vector<std::string> expect;                      // fragments of the message
};

const std::string kHead = "[study]\nname = \"hostile\"\n";
const std::string kCsvRoad = "[road]\ntype = \"csv\"\npath = \"road.csv\"\n";
const std::string kTune =
    "[study]\nname = \"hostile\"\nkind = \"tune\"\n[tune]\nalgorithm = \"LN_BOBYQA\"\nmax_evals = 5\n";
const std::string kSweep = "[study]\nname = \"hostile\"\nkind = \"sweep\"\n[sweep]\nmethod = \"grid\"\n";

const std::string kFrequency = "[study]\nname = \"hostile\"\nkind = \"frequency\"\n";
const std::string kAfcVariant = "[[variants]]\nname = \"AFC\"\n\"controller.type\" = \"pd_afc\"\n";

const std::string kFitHead =
    "[study]\nname = \"hostile\"\nkind = \"fit\"\n[fit]\ntraces = [\"t.csv\"]\nparameters = [\"beta\"]\n";
const std::string kTraceHeader =
    "time_s,road_m,body_disp_m,body_vel_mps,wheel_disp_m,wheel_vel_mps,pressure_pa,spool_m,body_acc_mps2,"
    "force_n,current_a,reference_m,susp_defl_m,tyre_defl_m\n";
std::string TraceRow(const std::string& time, const std::string& cell) {
  std::string row = time + "," + cell;
  for (int c = 2; c < 14; ++c) row += ",0";
  return row + "\n";
}
const std::string kScenario = "[[objective.scenarios]]\nname = \"rough\"\n\"road.type\" = \"step\"\n";

std::string Repeat(const std::string& part, int times) {
  std::string out;
  for (int i = 0; i < times; ++i) out += part;
  return out;
}

std::string LongLine() { return "time_s,road_m\n0," + std::string(1100000, '1') + "\n1,0\n"; }

std::vector<BadInput> Catalogue() {
  return {
      {"wrong type", kHead + "[controller]\nkp = \"stiff\"\n", {}, "", {"study.toml:4", "controller.kp", "number"}},
      {"negative mass", kHead + "[vehicle]\nsprung_mass = -290.0\n", {}, "", {"study.toml:4", "vehicle.sprung_mass = -290", "> 0 kg"}},
      {"zero wheel mass", kHead + "[vehicle]\nunsprung_mass = 0.0\n", {}, "", {"vehicle.unsprung_mass = 0", "> 0"}},
      {"zero spring", kHead + "[vehicle]\nspring_stiffness = 0\n", {}, "", {"vehicle.spring_stiffness", "> 0 N/m"}},
      {"negative tyre", kHead + "[vehicle]\ntyre_stiffness = -1.0\n", {}, "", {"vehicle.tyre_stiffness", "N/m"}},
      {"zero rate", kHead + "[controller]\nrate = 0.0\n", {}, "", {"controller.rate = 0", "> 0 Hz"}},
      {"negative rate", kHead + "[controller]\nrate = -5.0\n", {}, "", {"controller.rate = -5", "> 0 Hz"}},
      {"zero duration", kHead + "[simulation]\nduration = 0.0\n", {}, "", {"simulation.duration = 0", "> 0 s"}},
      {"negative duration", kHead + "[simulation]\nduration = -1.0\n", {}, "", {"simulation.duration", "> 0 s"}},
      {"NaN", kHead + "[controller]\nkp = nan\n", {}, "", {"controller.kp", "nan"}},
      {"Inf", kHead + "[controller]\nkd = inf\n", {}, "", {"controller.kd", "inf"}},
      {"negative Inf", kHead + "[actuator]\nalpha = -inf\n", {}, "", {"actuator.alpha"}},
      {"shaper damping 1", kHead + "[shaper]\ntype = \"zv\"\ndamping = 1.0\n", {}, "", {"shaper.damping = 1", "< 1"}},
      {"shaper damping above 1", kHead + "[shaper]\ntype = \"zv\"\ndamping = 1.5\n", {}, "", {"shaper.damping"}},
      {"frequency above Nyquist", kHead + "[shaper]\ntype = \"zv\"\nfrequency = 600.0\n", {}, "", {"shaper.frequency = 600", "Nyquist"}},
      {"substeps zero", kHead + "[simulation]\nsubsteps = 0\n", {}, "", {"simulation.substeps = 0", "must be >= 1"}},
      {"substeps not integer", kHead + "[simulation]\nsubsteps = 2.5\n", {}, "", {"simulation.substeps", "integer"}},
      {"trace too large", kHead + "[simulation]\nduration = 100000.0\n", {}, "", {"simulation.duration", "rows", "50000000"}},
      {"unknown key", kHead + "[controller]\nkq = 5.0\n", {}, "", {"controller.kq", "unknown key", "kp"}},
      {"unknown section", kHead + "[controler]\nkp = 5.0\n", {}, "", {"controler", "unknown section"}},
      {"duplicate key", kHead + "[controller]\nkp = 1.0\nkp = 2.0\n", {}, "", {"study.toml:5", "kp"}},
      {"malformed TOML", kHead + "[controller\nkp = 1.0\n", {}, "", {"study.toml:3"}},
      {"set on a missing key", kHead, {}, "--set controller.nope=1", {"controller.nope", "no such key"}},
      {"set without equals", kHead, {}, "--set controller.kp", {"controller.kp", "key=value"}},
      {"set out of range", kHead, {}, "--set controller.rate=-1", {"--set controller.rate=-1", "> 0 Hz"}},
      // Found by tests/fuzz/set_override_fuzz.cc (tests/fuzz/regressions/).
      {"set with invalid UTF-8", kHead, {}, "--set 'road.type=\"iso8\xCF" "0vch'", {"road.type", "UTF-8"}},
      {"unknown shaper", kHead + "[shaper]\ntype = \"zzv\"\n", {}, "", {"shaper.type", "\"zvdd\""}},
      {"zvdn order zero", kHead + "[shaper]\ntype = \"zvdn\"\norder = 0\n", {}, "", {"shaper.order = 0", "must be >= 1"}},
      {"ei tolerance 1", kHead + "[shaper]\ntype = \"ei\"\ntolerance = 1.0\n", {}, "", {"shaper.tolerance", "< 1"}},
      {"unknown road", kHead + "[road]\ntype = \"cobbles\"\n", {}, "", {"road.type", "\"iso8608\""}},
      {"road key for another type", kHead + "[road]\ntype = \"bump\"\namplitude = 0.01\n", {}, "", {"road.amplitude", "does not apply"}},
      {"road class", kHead + "[road]\ntype = \"iso8608\"\nclass = \"Z\"\n", {}, "", {"road.class", "\"H\""}},
      {"unknown integrator", kHead + "[simulation]\nintegrator = \"euler\"\n", {}, "", {"simulation.integrator", "\"cvode\""}},
      {"unknown contact", kHead + "[vehicle]\ntyre_contact = \"sticky\"\n", {}, "", {"vehicle.tyre_contact", "\"unilateral\""}},
      {"PSD band above Nyquist", kHead + "[controller]\nrate = 100.0\n[metrics]\npsd_band_high = 80.0\n", {}, "", {"metrics.psd_band_high", "rate"}},
      {"name with ../", "[study]\nname = \"../escape\"\n", {}, "", {"study.name", "../escape"}},
      {"name with slash", "[study]\nname = \"a/b\"\n", {}, "", {"study.name", "a/b"}},
      {"csv road missing", kHead + kCsvRoad, {}, "", {"road.csv"}},
      {"csv non-increasing time", kHead + kCsvRoad, {{"road.csv", "time_s,road_m\n0,0\n0.2,0.01\n0.1,0\n"}}, "", {"road.csv:4", "increasing"}},
      {"csv empty cell", kHead + kCsvRoad, {{"road.csv", "time_s,road_m\n0,0\n0.1,\n0.2,0\n"}}, "", {"road.csv:3", "empty"}},
      {"csv BOM", kHead + kCsvRoad, {{"road.csv", "\xEF\xBB\xBFtime_s,road_m\n0,0\n1,0\n"}}, "", {"road.csv", "byte-order mark"}},
      {"csv NaN cell", kHead + kCsvRoad, {{"road.csv", "time_s,road_m\n0,0\n0.1,nan\n0.2,0\n"}}, "", {"road.csv:3", "NaN"}},
      {"csv one row", kHead + kCsvRoad, {{"road.csv", "time_s,road_m\n0,0\n"}}, "", {"road.csv", "2"}},
      {"csv line over 1 MB", kHead + kCsvRoad, {{"road.csv", LongLine()}}, "", {"road.csv:2", "MiB"}},
      {"csv missing column", kHead + kCsvRoad, {{"road.csv", "t,z\n0,0\n1,0\n"}}, "", {"road.csv", "time_s"}},
      {"tune path missing", kTune + "[[tune.variables]]\npath = \"controller.nope\"\nlower = 0.0\nupper = 1.0\n", {}, "", {"study.toml:8", "controller.nope", "numeric study key"}},
      {"tune lower above upper", kTune + "[[tune.variables]]\npath = \"controller.kp\"\nlower = 5.0\nupper = 1.0\n", {}, "", {"tune.variables[0].upper", "> lower"}},
      {"unknown NLopt algorithm", kTune + "[[tune.variables]]\npath = \"controller.kp\"\nlower = 1.0\nupper = 5.0\n", {}, "--set tune.algorithm=LN_NOPE", {"LN_NOPE", "LN_BOBYQA"}},
      {"tune max_evals zero", kTune + "[[tune.variables]]\npath = \"controller.kp\"\nlower = 1.0\nupper = 5.0\n", {}, "--set tune.max_evals=0", {"tune.max_evals", "[1,"}},
      {"tune log scale from 0", kTune + "[[tune.variables]]\npath = \"controller.kp\"\nlower = 0.0\nupper = 5.0\nscale = \"log\"\n", {}, "", {"study.toml:11", "scale", "\"log\" needs lower > 0"}},
      {"tune bound outside key range", kTune + "[[tune.variables]]\npath = \"controller.rate\"\nlower = -1.0\nupper = 5.0\n", {}, "", {"tune.variables[0].lower", "controller.rate"}},
      {"constraint metric unknown", kTune + "[[tune.variables]]\npath = \"controller.kp\"\nlower = 1.0\nupper = 5.0\n[[constraints]]\nmetric = \"comfort\"\nmax = 1.0\n", {}, "", {"constraints[0].metric", "max_susp_defl"}},
      {"objective weight negative", kTune + "[[tune.variables]]\npath = \"controller.kp\"\nlower = 1.0\nupper = 5.0\n[objective]\nweights = { vdv = -1.0 }\n", {}, "", {"objective.weights.vdv", "[0,"}},
      {"tune integer key", kTune + "[[tune.variables]]\npath = \"simulation.substeps\"\nlower = 1.0\nupper = 4.0\n", {}, "", {"study.toml:8", "simulation.substeps is an integer key"}},
      {"sweep integer key as a range", kSweep + "[[sweep.variables]]\npath = \"shaper.order\"\nlower = 1.0\nupper = 4.0\n", {}, "", {"shaper.order is an integer key", "values = [...]"}},
      {"tune variable twice", kTune + "[[tune.variables]]\npath = \"controller.kp\"\nlower = 1.0\nupper = 50000.0\n[[tune.variables]]\npath = \"controller.kp\"\nlower = 2.0\nupper = 30000.0\n", {}, "", {"study.toml:12", "tune.variables[1].path", "listed twice"}},
      {"sweep variable twice", kSweep + "[[sweep.variables]]\npath = \"controller.kp\"\nlower = 1.0\nupper = 5.0\n[[sweep.variables]]\npath = \"controller.kp\"\nvalues = [1.0]\n", {}, "", {"sweep.variables[1].path", "listed twice"}},
      {"sweep metric twice", kSweep + "metrics = [\"vdv\", \"rms_body_acc\", \"vdv\"]\n[[sweep.variables]]\npath = \"controller.kp\"\nlower = 1.0\nupper = 5.0\n", {}, "", {"study.toml:6", "sweep.metrics", "\"vdv\" is listed twice"}},
      {"sweep path missing", kSweep + "[[sweep.variables]]\npath = \"shaper.nope\"\nlower = 0.0\nupper = 1.0\n", {}, "", {"shaper.nope"}},
      {"sweep grid count zero", kSweep + "[[sweep.variables]]\npath = \"controller.kp\"\nlower = 1.0\nupper = 2.0\ncount = 0\n", {}, "", {"sweep.variables[0].count", "[1,"}},
      {"sweep categorical value", kSweep + "[[sweep.variables]]\npath = \"shaper.type\"\nvalues = [\"zv\", \"zvx\"]\n", {}, "", {"zvx", "\"zvdd\""}},
      {"compare without variants", "[study]\nname = \"hostile\"\nkind = \"compare\"\n", {}, "", {"[[variants]]"}},
      {"variant with bad value", "[study]\nname = \"hostile\"\nkind = \"compare\"\n[[variants]]\nname = \"x\"\n\"controller.kp\" = -4.0\n", {}, "", {"variants[0]", "controller.kp"}},
      {"frequency method unknown", kFrequency + "[frequency]\nmethod = \"bode\"\n" + kAfcVariant, {}, "", {"study.toml:5", "frequency.method", "\"linear\", \"sine\", \"both\""}},
      {"frequency above Nyquist", kFrequency + "[frequency]\nhigh = 600.0\n" + kAfcVariant, {}, "", {"study.toml:5", "frequency.high = 600", "500 Hz", "Nyquist"}},
      {"frequency default above Nyquist", kFrequency + "[controller]\nrate = 40.0\n" + kAfcVariant, {}, "", {"frequency.high = 30 (default)", "20 Hz"}},
      {"frequency low above high", kFrequency + "[frequency]\nlow = 40.0\nhigh = 20.0\n" + kAfcVariant, {}, "", {"frequency.high = 20", "> frequency.low = 40"}},
      {"frequency count one", kFrequency + "[frequency]\ncount = 1\n" + kAfcVariant, {}, "", {"frequency.count = 1", "[2, 100000]"}},
      {"frequency amplitude zero", kFrequency + "[frequency]\namplitude = 0.0\n" + kAfcVariant, {}, "", {"frequency.amplitude = 0.0", "(0, 1] m"}},
      {"frequency settle negative", kFrequency + "[frequency]\nsettle = -1.0\n" + kAfcVariant, {}, "", {"frequency.settle = -1.0", "[0, 10000] s"}},
      {"frequency unknown key", kFrequency + "[frequency]\nbands = 3\n" + kAfcVariant, {}, "", {"frequency.bands", "unknown key", "method"}},
      {"frequency not a table", "frequency = 3\n" + kFrequency + kAfcVariant, {}, "", {"study.toml:1", "frequency = 3", "[frequency]"}},
      {"frequency without variants", kFrequency + "[frequency]\nmethod = \"sine\"\n", {}, "", {"frequency", "[[variants]]"}},
      {"frequency variant named passive", kFrequency + "[[variants]]\nname = \"passive\"\n", {}, "", {"study.toml:5", "variants[0].name", "passive car"}},
      {"frequency set override", kFrequency + kAfcVariant, {}, "--set frequency.method=nyquist", {"--set frequency.method=nyquist", "\"both\""}},
      {"shaper design unknown", kHead + "[shaper]\ntype = \"zv\"\ndesign = \"open_loop\"\n", {}, "", {"study.toml:5", "shaper.design", "\"closed_loop\""}},
      {"shaper design without body mode", kHead + "[controller]\nkd = 1e6\n[shaper]\ntype = \"zv\"\ndesign = \"closed_loop\"\n", {}, "", {"study.toml:7", "shaper.design", "body"}},
      // Refused before parsing: the TOML parser recurses on these (a 100 KB study overflowed its stack).
      {"50 000-part dotted key", kHead + Repeat("a.", 50000) + "a = 1\n", {}, "", {"study.toml:3", "dotted key", "64 parts"}},
      {"50 000-part table name", kHead + "[" + Repeat("t.", 50000) + "t]\n", {}, "", {"study.toml:3", "dotted key"}},
      {"arrays nested 100 000 deep", kHead + "x = " + Repeat("[", 100000) + "\n", {}, "", {"study.toml:3", "nested", "64 deep"}},
      {"inline tables nested deep", kHead + "x = " + Repeat("{a = ", 1000) + "\n", {}, "", {"study.toml:3", "nested"}},
      {"deep value in --set", kHead, {}, "--set 'tune.x=" + Repeat("[", 5000) + "'", {"--set tune.x", "nested"}},
      {"line over 1 MiB", kHead + "# " + std::string(1100000, 'x') + "\n", {}, "", {"study.toml:3", "bytes"}},
      {"seed negative", kHead, {}, "--seed -1", {"--seed", "-1 not in range 0 to 9007199254740992"}},
      {"seed beyond 64 bits", kHead, {}, "--seed 99999999999999999999", {"--seed"}},
      {"fit trace with a NaN cell", kFitHead, {{"t.csv", kTraceHeader + TraceRow("0", "0") + TraceRow("0.001", "nan") + TraceRow("0.002", "0")}}, "", {"t.csv:3", "NaN"}},
      {"fit trace missing", kFitHead, {}, "", {"t.csv"}},
      {"compare baseline unknown", "[study]\nname = \"hostile\"\nkind = \"compare\"\n[compare]\nbaseline = \"AFCIS\"\n" + kAfcVariant, {}, "", {"study.toml:5", "compare.baseline", "\"passive\" or the name"}},
      {"section another kind reads", kSweep + "[[sweep.variables]]\npath = \"controller.kp\"\nlower = 1.0\nupper = 5.0\n[tune]\nmax_evals = 30\n", {}, "", {"study.toml:11", "tune.max_evals = 30", "[tune] is not read by a kind = \"sweep\" study"}},
      {"set into a section the kind ignores", kHead, {}, "--set tune.max_evals=30", {"--set tune.max_evals=30", "[tune] is not read by a kind = \"simulate\" study"}},
      {"sweep over scenarios", kSweep + "[[sweep.variables]]\npath = \"controller.kp\"\nlower = 1.0\nupper = 5.0\n[objective]\n" + kScenario, {}, "", {"objective.scenarios", "tune and pareto"}},
      {"scenario with an unknown key", kTune + "[[tune.variables]]\npath = \"controller.kp\"\nlower = 1.0\nupper = 5.0\n[[objective.scenarios]]\nname = \"x\"\n\"road.heigth\" = 0.1\n", {}, "", {"road.heigth"}},
      {"sweep too large for memory", "[study]\nname = \"hostile\"\nkind = \"sweep\"\n[sweep]\nmethod = \"random\"\nsamples = 100000000\n[[sweep.variables]]\npath = \"controller.kp\"\nlower = 1.0\nupper = 5.0\n", {}, "--max-memory 1GiB", {"memory", "--max-memory", "1 GiB"}},
      {"max-memory in hex", kHead, {}, "--max-memory 0x10", {"--max-memory", "size above 0"}},
      {"max-memory beyond 64 bits", kHead, {}, "--max-memory 18446744073709551616", {"--max-memory", "below 2^64 bytes"}},
      {"sine dwell too large for memory", kFrequency + "[controller]\nrate = 10000.0\n[frequency]\nmethod = \"sine\"\nlow = 0.01\nhigh = 1.0\ncount = 3\n" + kAfcVariant, {}, "--max-memory 16MiB --jobs 1", {"memory", "more than the limit of 16 MiB"}},
      {"NUL in a key", kHead + "[controller]\n\"k\\u0000p\" = 1.0\n", {}, "", {"study.toml:4", "controller.k\\x00p", "control character \\x00"}},
      {"NUL in a path", kHead + "[road]\ntype = \"csv\"\npath = \"road.csv\\u0000/etc/shadow\"\n", {{"road.csv", "time_s,road_m\n0,0\n1,0\n"}}, "", {"road.path", "control character \\x00"}},
      {"escape sequence in the description", "[study]\nname = \"hostile\"\ndescription = \"\\u001b[31mred\"\n", {}, "", {"study.description", "\\x1B"}},
      {"unwritable output", kHead, {}, "--out /proc/afcis_cannot", {"/proc/afcis_cannot", "output directory"}},
      {"output is a file", kHead, {{"a_file", "x"}}, "--out {dir}/a_file", {"a_file", "output directory", "Not a directory"}},
  };
}

std::string RunCommand(const std::string& command, int* status) {
  const cli_test::CliRun run = cli_test::RunShell(command);
  *status = run.status;
  return run.output;
}

std::vector<fs::path> Listing(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(BadInput, EveryHostileInputExitsWithTwoAndSaysWhereAndWhat) {
  const std::vector<BadInput> cases = Catalogue();
  ASSERT_GE(cases.size(), 40u);
  const fs::path root = fs::temp_directory_path() / ("afcis_bad_" + std::to_string(::getpid()));
  std::size_t validated_cases = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const BadInput& c = cases[i];
    const fs::path dir = root / std::to_string(i);
    fs::create_directories(dir);
    std::ofstream(dir / "study.toml") << c.study;
    for (const auto& [name, text] : c.files) std::ofstream(dir / name, std::ios::binary) << text;
    const std::vector<fs::path> before = Listing(dir);
    std::string args = c.args;
    if (const auto at = args.find("{dir}"); at != std::string::npos) args.replace(at, 5, dir.string());
    if (args.find("--out") == std::string::npos) args += " --out " + (dir / "out").string();
    int status = 0;
    const std::string out = RunCommand(cli_test::AfcisBinary() + " run " + (dir / "study.toml").string() +
                                    " --results " + (dir / "results").string() + " " + args,
                                &status);
    EXPECT_EQ(status, 2) << c.name << ": " << out;
    for (const std::string& fragment : c.expect)
      EXPECT_NE(out.find(fragment), std::string::npos) << c.name << ": no \"" << fragment << "\" in " << out;
    EXPECT_NE(out.find("afcis: error: "), std::string::npos) << c.name;
    EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << c.name << ": one line, got " << out;
    // Nothing written: no run directory, no catalogue row.
    EXPECT_FALSE(fs::exists(dir / "out")) << c.name;
    if (fs::exists(dir / "results" / "catalog.sqlite"))
      EXPECT_TRUE(Catalog(dir / "results" / "catalog.sqlite").ListRuns(std::nullopt).empty()) << c.name;
    const std::vector<fs::path> after = Listing(dir);
    for (const fs::path& p : after)
      EXPECT_TRUE(std::find(before.begin(), before.end(), p) != before.end() ||
                  p.string().find((dir / "results").string()) == 0)
          << c.name << ": wrote " << p;
    // `afcis validate` refuses the same input with the same message (cases
    // about the run's own options, --out and --seed, have no validate form).
    if (args.find("--out " + (dir / "out").string()) == std::string::npos || args.find("--seed") != std::string::npos)
      continue;
    const std::string options = args.substr(0, args.find("--out " + (dir / "out").string()));
    int validate_status = 0;
    const std::string validated = RunCommand(
        cli_test::AfcisBinary() + " validate " + (dir / "study.toml").string() + " " + options, &validate_status);
    EXPECT_EQ(validate_status, 2) << c.name << ": validate said " << validated;
    EXPECT_EQ(validated, out) << c.name;
    ++validated_cases;
  }
  EXPECT_GE(validated_cases, cases.size() - 6);
  fs::remove_all(root);
}

TEST(BadInput, CrlfLineEndsAreReadNotRejected) {
  // CRLF is a common, harmless form of a CSV: accepted and read as LF.
  const fs::path dir = fs::temp_directory_path() / ("afcis_crlf_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "study.toml") << kHead + kCsvRoad;
  std::ofstream(dir / "road.csv", std::ios::binary) << "time_s,road_m\r\n0,0\r\n0.5,0\r\n0.6,0.02\r\n0.7,0\r\n";
  int status = 0;
  const std::string out = RunCommand(cli_test::AfcisBinary() + " simulate " + (dir / "study.toml").string() +
                                  " --out " + (dir / "o").string(), &status);
  EXPECT_EQ(status, 0) << out;
  EXPECT_TRUE(fs::exists(dir / "o/summary.json"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace afcis
