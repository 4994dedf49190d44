#include "base/json.h"
#include "parallel/wire_format.h"

#include <cmath>
#include <limits>

namespace afcis {
namespace {

using json = nlohmann::json;

json Number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}

double NumberOf(const json& j) {
  if (!j.is_string()) return j.get<double>();
  const std::string s = j.get<std::string>();
  if (s == "inf") return std::numeric_limits<double>::infinity();
  if (s == "-inf") return -std::numeric_limits<double>::infinity();
  return std::numeric_limits<double>::quiet_NaN();
}

json Numbers(const std::vector<double>& v) {
  json j = json::array();
  for (double x : v) j.push_back(Number(x));
  return j;
}

std::vector<double> NumbersOf(const json& j) {
  std::vector<double> v;
  for (const json& x : j) v.push_back(NumberOf(x));
  return v;
}

}  // namespace

std::string EncodeRows(const std::vector<EvaluationRow>& rows) {
  json j = json::array();
  for (const EvaluationRow& r : rows)
    j.push_back({r.idx, r.start, r.parameters, Number(r.objective), r.feasible, r.diverged, r.metrics});
  return j.dump();
}

std::vector<EvaluationRow> DecodeRows(const std::string& text) {
  std::vector<EvaluationRow> rows;
  for (const json& e : json::parse(text))
    rows.push_back({e[0].get<long>(), e[1].get<int>(), e[2].get<std::string>(), NumberOf(e[3]),
                    e[4].get<bool>(), e[5].get<bool>(), e[6].get<std::string>()});
  return rows;
}

std::string EncodeStartRun(const StartRun& run) {
  json history = json::array();
  for (const EvaluationRecord& r : run.history)
    history.push_back({r.index, Numbers(r.x), Number(r.value.objective), Numbers(r.value.constraints),
                       r.value.diverged, Numbers(r.value.extras), r.feasible, Number(r.merit)});
  const StartOutcome& o = run.outcome;
  return json{{"start", o.start},           {"x0", Numbers(o.x0)},
              {"nlopt_code", o.nlopt_code}, {"message", o.message},
              {"evaluations", o.evaluations}, {"interrupted", run.interrupted},
              {"history", history}}
      .dump();
}

StartRun DecodeStartRun(const std::string& text) {
  const json j = json::parse(text);
  StartRun run;
  run.outcome.start = j.at("start").get<int>();
  run.outcome.x0 = NumbersOf(j.at("x0"));
  run.outcome.nlopt_code = j.at("nlopt_code").get<int>();
  run.outcome.message = j.at("message").get<std::string>();
  run.outcome.evaluations = j.at("evaluations").get<long>();
  run.interrupted = j.at("interrupted").get<bool>();
  for (const json& e : j.at("history")) {
    EvaluationRecord r;
    r.start = run.outcome.start;
    r.index = e[0].get<long>();
    r.x = NumbersOf(e[1]);
    r.value.objective = NumberOf(e[2]);
    r.value.constraints = NumbersOf(e[3]);
    r.value.diverged = e[4].get<bool>();
    r.value.extras = NumbersOf(e[5]);
    r.feasible = e[6].get<bool>();
    r.merit = NumberOf(e[7]);
    run.history.push_back(std::move(r));
  }
  return run;
}

}  // namespace afcis
