#include <pybind11/pybind11.h>

#include <cstring>
#include <string>

#include "bindings.h"
#include "study/study_error.h"

namespace py = pybind11;

void afcis::python::RefuseNew(py::handle cls, const char* how_to_get_one) {
  const std::string message = py::str(cls.attr("__name__")).cast<std::string>() +
                              " cannot be made directly (its __new__ would give an empty object): " + how_to_get_one;
  cls.attr("__new__") = py::cpp_function([message](const py::args&, const py::kwargs&) -> py::object {
    throw py::type_error(message);
  });
}

// The StudyError subclass of ValueError first: every binding may raise it. Its
// message is the one `afcis` prints after "afcis: error: " before exit 2, bytes
// that are not UTF-8 (an override's) as surrogate escapes, as os.fsdecode reads argv.
PYBIND11_MODULE(_afcis, m) {
  m.doc() = "The AFCIS workbench's C++ kernel, tuning and sweeps (see the afcis package).";
  static py::exception<afcis::StudyError> study_error(m, "StudyError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const afcis::StudyError& e) {
      PyObject* message = PyUnicode_DecodeUTF8(e.what(), static_cast<Py_ssize_t>(std::strlen(e.what())),
                                               "surrogateescape");
      PyErr_SetObject(study_error.ptr(), message);
      Py_XDECREF(message);
    }
  });
  m.attr("__version__") = AFCIS_VERSION;
  afcis::python::RegisterStudy(m);
  afcis::python::RegisterSimulate(m);
  afcis::python::RegisterSimulateMany(m);
  afcis::python::RegisterObjective(m);
  afcis::python::RegisterRun(m);
}
