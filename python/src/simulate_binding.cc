// afcis.simulate and afcis.Result: one simulation as `afcis simulate` runs it
// (SimulateTrace, then the trace form of the metrics), with the GIL released.
// Result.trace hands out the C++ trace itself: the rows are TraceRow<double>
// structs (sim/trace.h), so column c of row k sits at
//   data + k * sizeof(TraceRow<double>) + offset of column c,
// and each column is a strided, read-only numpy view of that buffer whose
// base is the Result (no copy; the Result lives while a view does).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cstdint>
#include <memory>

#include "engine/simulate.h"
#include "bindings.h"
#include "objectives/metrics.h"
#include "py_study.h"
#include "sim/measurement_noise.h"
#include "sim/simulator.h"
#include "study/study_error.h"

namespace afcis::python {

namespace py = pybind11;

namespace {

struct PyResult {
  std::string study;
  TraceResult run;
  Metrics metrics;
  double wall_time_s = 0;
};

py::dict MetricsDict(const Metrics& m) {
  py::dict d;
  for (const MetricInfo& info : kMetricTable) d[py::str(std::string(info.name))] = m.*info.member;
  return d;
}

// Column c as a view of the trace buffer, owned by `self`.
py::array ColumnView(const py::object& self, const PyResult& r, int c) {
  const Trace<double>& trace = r.run.trace;
  const double* first = trace.empty() ? nullptr : &(trace.front().*kTraceSchema<double>[c].member);
  py::array view(py::dtype::of<double>(), {static_cast<py::ssize_t>(trace.size())},
                 {static_cast<py::ssize_t>(sizeof(TraceRow<double>))}, first, self);
  py::detail::array_proxy(view.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return view;
}

py::dict TraceDict(const py::object& self) {
  const PyResult& r = self.cast<const PyResult&>();
  py::dict d;
  for (int c = 0; c < kTraceColumns; ++c)
    d[py::str(std::string(kTraceSchema<double>[c].name))] = ColumnView(self, r, c);
  return d;
}

std::unique_ptr<PyResult> SimulateStudy(const PyStudy& s, double noise, std::uint64_t noise_seed) {
  if (!(noise >= 0.0 && noise <= 1.0))
    throw StudyError("noise = " + py::repr(py::float_(noise)).cast<std::string>() +
                     ": must be in [0, 1] (a fraction of each column's RMS)");
  const std::shared_ptr<const Study> study = s.Get();
  auto r = std::make_unique<PyResult>();
  r->study = study->meta.name;
  {
    py::gil_scoped_release release;
    SimulationRun one = SimulateStudy(*study);
    r->run = std::move(one.run);
    r->metrics = one.metrics;
    r->wall_time_s = one.wall_time_s;
    if (noise > 0) AddMeasurementNoise(r->run.trace, noise, noise_seed);
  }
  return r;
}

}  // namespace

void RegisterSimulate(py::module_& m) {
  py::class_<PyResult>(m, "Result", "One simulation: trace, metrics and outcome (see afcis.simulate).")
      .def_property_readonly("trace", &TraceDict)
      .def_property_readonly("metrics", [](const PyResult& r) { return MetricsDict(r.metrics); })
      .def_property_readonly("diverged", [](const PyResult& r) { return r.run.outcome.diverged; })
      .def_property_readonly("reason", [](const PyResult& r) -> py::object {
        if (!r.run.outcome.diverged) return py::none();
        return py::str(std::string(FaultName(r.run.outcome.fault)));
      })
      .def_property_readonly("divergence_time", [](const PyResult& r) -> py::object {
        if (!r.run.outcome.diverged) return py::none();
        return py::float_(r.run.outcome.divergence_time);
      })
      .def_property_readonly("rows", [](const PyResult& r) { return r.run.trace.size(); })
      .def_property_readonly("wall_time_s", [](const PyResult& r) { return r.wall_time_s; })
      .def_property_readonly("study", [](const PyResult& r) { return r.study; })
      .def_property_readonly("columns", [](const PyResult&) {
        py::list names;
        for (const auto& spec : kTraceSchema<double>) names.append(py::str(std::string(spec.name)));
        return names;
      })
      .def("_trace_buffer", [](const PyResult& r) {
        // (address of row 0, bytes per row, rows): what the zero-copy test checks the views against
        return py::make_tuple(reinterpret_cast<std::uintptr_t>(r.run.trace.data()), sizeof(TraceRow<double>),
                              r.run.trace.size());
      })
      .def("to_pandas", [](const py::object& self) {
        const py::object pandas = py::module_::import("pandas");
        return pandas.attr("DataFrame")(TraceDict(self));  // a copy: pandas owns its blocks
      })
      .def("__repr__", [](const PyResult& r) {
        return "<afcis.Result " + r.study + ": " + std::to_string(r.run.trace.size()) + " rows" +
               (r.run.outcome.diverged ? ", diverged>" : ">");
      });
  RefuseNew(m.attr("Result"), "use afcis.simulate(study)");
  m.def("simulate", &SimulateStudy, py::arg("study"), py::kw_only(), py::arg("noise") = 0.0,
        py::arg("noise_seed") = 1,
        "One simulation, as `afcis simulate` (GIL released). noise: Gaussian noise on the trace,\n"
        "a fraction of each column's RMS (--noise); the metrics are those of the noise-free run.\n"
        "A diverged simulation is a Result with diverged = True, not an exception.");
}

}  // namespace afcis::python
