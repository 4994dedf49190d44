# The Python package afcis (README "Python"): the C++ kernel, tuning and sweeps
# as a pybind11 extension, built into build/python/afcis/ beside its
# __init__.py, so that PYTHONPATH=build/python imports it. `pip install .`
# (pyproject.toml, setup.py) builds this target and installs the package.
# The root CMakeLists.txt found Python3 (Debian's /usr/bin/python3) and pybind11.

set(AFCIS_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/afcis)
file(GLOB AFCIS_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
pybind11_add_module(afcis_python MODULE NO_EXTRAS ${AFCIS_PYTHON_SOURCES})
target_link_libraries(afcis_python PRIVATE afcis_app)
set_target_properties(afcis_python PROPERTIES
  OUTPUT_NAME _afcis
  LIBRARY_OUTPUT_DIRECTORY ${AFCIS_PYTHON_PACKAGE_DIR})

# The pure-Python part, copied on every build (an edit needs no re-configure).
set(AFCIS_PYTHON_FILES __init__.py __init__.pyi py.typed)
add_custom_target(afcis_python_files ALL
  COMMAND ${CMAKE_COMMAND} -E make_directory ${AFCIS_PYTHON_PACKAGE_DIR}
  COMMAND ${CMAKE_COMMAND} -E copy_if_different
          ${CMAKE_CURRENT_SOURCE_DIR}/afcis/__init__.py ${CMAKE_CURRENT_SOURCE_DIR}/afcis/__init__.pyi
          ${CMAKE_CURRENT_SOURCE_DIR}/afcis/py.typed ${AFCIS_PYTHON_PACKAGE_DIR}/
  COMMENT "afcis Python package files")
add_dependencies(afcis_python afcis_python_files)

# The pytest suite (tests/python/), against the afcis binary of this build;
# building afcis_tests builds the package too, so ctest finds what it tests.
if(AFCIS_BUILD_TESTS)
  add_dependencies(afcis_tests afcis_python)
  set(AFCIS_PYTEST_ENV "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;AFCIS_BINARY=$<TARGET_FILE:afcis>;AFCIS_SOURCE_DIR=${PROJECT_SOURCE_DIR};MPLBACKEND=Agg")
  add_test(NAME Python.pytest
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python
                   --ignore=${PROJECT_SOURCE_DIR}/tests/python/test_gil.py)
  set_tests_properties(Python.pytest PROPERTIES TIMEOUT 300 ENVIRONMENT "${AFCIS_PYTEST_ENV}")
  # RUN_SERIAL: test_gil measures two threads against one on the machine's two
  # cores; with another test beside it (ctest -j2) it would measure the load.
  # The rest of the suite runs beside other tests.
  add_test(NAME Python.pytest_gil
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python/test_gil.py)
  set_tests_properties(Python.pytest_gil PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE ENVIRONMENT "${AFCIS_PYTEST_ENV}")
endif()
