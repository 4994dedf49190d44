// The afcis extension module (python/afcis/_afcis), one file per concept:
// study_binding.cc (Study, load_study, StudyError), simulate_binding.cc
// (simulate, Result over the C++ trace), simulate_many_binding.cc (points
// through the batched kernel), objective_binding.cc (the tune objective for
// scipy), run_binding.cc (afcis run). Every call that simulates releases the GIL.
#pragma once

#include <pybind11/pybind11.h>

namespace afcis::python {

void RegisterStudy(pybind11::module_& m);
void RegisterSimulate(pybind11::module_& m);
void RegisterSimulateMany(pybind11::module_& m);
void RegisterObjective(pybind11::module_& m);
void RegisterRun(pybind11::module_& m);

// pybind11 gives an instance that __new__ made without __init__ a C++ object
// of uninitialised memory (allocated on first use: a crash or garbage). For a
// class only afcis makes (no __init__), `cls.__new__` raises TypeError instead,
// saying how to get one; afcis's own objects are made in C++, not by __new__.
void RefuseNew(pybind11::handle cls, const char* how_to_get_one);

}  // namespace afcis::python
