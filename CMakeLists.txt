cmake_minimum_required(VERSION 3.22)
project(afcis VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

option(AFCIS_NATIVE "Compile for this machine's CPU (-march=native, no FMA contraction)" OFF)
option(AFCIS_BUILD_TESTS "Build the GoogleTest suite" ON)
option(AFCIS_BUILD_BENCH "Build the Google Benchmark suite" ON)
option(AFCIS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(AFCIS_WITH_MPI "Spread sweeps over MPI ranks (OpenMPI) when MPI is found" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(NLopt REQUIRED)
find_package(Ceres REQUIRED)
find_package(SUNDIALS REQUIRED COMPONENTS cvode nvecserial sunmatrixdense sunlinsoldense)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(Threads REQUIRED)
find_package(Boost 1.70 REQUIRED)  # boost/random/sobol.hpp (header only)
find_package(pagmo REQUIRED)  # NSGA-II, MOEA/D and hypervolumes of Pareto fronts (2.18 on Debian 12)
if(AFCIS_WITH_MPI)
  find_package(MPI COMPONENTS CXX)
endif()
# The Python package (python/, README "Python") when Debian's pybind11-dev is
# installed, for Debian's interpreter (the python3 first on PATH may lack numpy).
# Not in a sanitizer build: the interpreter cannot load an ASan-instrumented module.
option(AFCIS_BUILD_PYTHON "Build the Python package afcis when pybind11 is found" ON)
if(AFCIS_SANITIZE)
  set(AFCIS_BUILD_PYTHON OFF)
endif()
if(AFCIS_BUILD_PYTHON)
  if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the afcis package")
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  if(Python3_Development.Module_FOUND)
    find_package(pybind11 2.6 CONFIG)
  endif()
endif()

# Warnings for our own code only (dependencies come in as SYSTEM includes).
add_library(afcis_warnings INTERFACE)
target_compile_options(afcis_warnings INTERFACE -Wall -Wextra)
if(AFCIS_NATIVE)
  # No FMA contraction: the batched kernel must round as the scalar one does, lane
  # by lane (src/sim/batch_simulator.h); the baseline x86-64 target has no FMA.
  target_compile_options(afcis_warnings INTERFACE -march=native -ffp-contract=off)
endif()
if(AFCIS_SANITIZE)
  target_compile_options(afcis_warnings INTERFACE -fsanitize=address,undefined
    -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(afcis_warnings INTERFACE -fsanitize=address,undefined)
  # Eigen picks its allocator by __SANITIZE_ADDRESS__; the one file built without
  # ASan below must pick the same one, or a matrix it allocates is freed wrongly.
  target_compile_definitions(afcis_warnings INTERFACE EIGEN_MALLOC_ALREADY_ALIGNED=0)
endif()

# The layers, bottom first (README "Layout"); each links only the ones below it,
# and tests/CMake's code-health check fails on an include from a higher layer.
# Threads and number formatting: what every layer may use.
file(GLOB AFCIS_BASE_SOURCES CONFIGURE_DEPENDS src/base/*.cc)
add_library(afcis_base STATIC ${AFCIS_BASE_SOURCES})
target_include_directories(afcis_base PUBLIC src)
# nlohmann-json through base/json.h, which every file includes instead of its header.
target_link_libraries(afcis_base PUBLIC afcis_warnings Threads::Threads nlohmann_json::nlohmann_json)

# Simulation kernel: model, control, road, sim, signal.
file(GLOB AFCIS_KERNEL_SOURCES CONFIGURE_DEPENDS
  src/model/*.cc src/control/*.cc src/road/*.cc src/sim/*.cc src/signal/*.cc)
add_library(afcis_kernel STATIC ${AFCIS_KERNEL_SOURCES})
target_link_libraries(afcis_kernel PUBLIC afcis_base PRIVATE Eigen3::Eigen
  SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
  SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared)

# Analyses of the kernel that are not searches: the linearised loop, frequency and
# sine responses, the closed-loop shaper design, ISO road RMS; numerics (spline).
file(GLOB AFCIS_ANALYSIS_SOURCES CONFIGURE_DEPENDS src/analysis/*.cc)
add_library(afcis_analysis STATIC ${AFCIS_ANALYSIS_SOURCES})
# Eigen: in linearised_loop.h. (ceres/jet.h, header only, from the system include path.)
target_link_libraries(afcis_analysis PUBLIC afcis_kernel Eigen3::Eigen)

# Metrics and composite objectives.
file(GLOB AFCIS_OBJECTIVES_SOURCES CONFIGURE_DEPENDS objectives/*.cc)
add_library(afcis_objectives STATIC ${AFCIS_OBJECTIVES_SOURCES})
target_include_directories(afcis_objectives PUBLIC .)
target_link_libraries(afcis_objectives PUBLIC afcis_kernel)

# Study files: TOML in, a validated Study out (reader, keys, variants, the design
# rule). No optimiser: the kinds' own sections are read by the engine.
file(GLOB AFCIS_STUDY_SOURCES CONFIGURE_DEPENDS src/study/*.cc)
add_library(afcis_study STATIC ${AFCIS_STUDY_SOURCES})
target_link_libraries(afcis_study PUBLIC afcis_analysis afcis_objectives tomlplusplus::tomlplusplus)

# Optimisers only: NLopt tuning, pagmo populations, epsilon constraint, sweep designs, the Ceres fit.
file(GLOB AFCIS_TUNERS_SOURCES CONFIGURE_DEPENDS tuners/*.cc)
add_library(afcis_tuners STATIC ${AFCIS_TUNERS_SOURCES})
target_include_directories(afcis_tuners PUBLIC .)
# Eigen: in the headers (hydraulic_fit.h); the rest in the sources only.
target_link_libraries(afcis_tuners PUBLIC afcis_objectives afcis_analysis Eigen3::Eigen
  PRIVATE NLopt::nlopt Ceres::ceres Boost::headers Pagmo::pagmo)
if(AFCIS_SANITIZE)
  # The Ceres fit instantiates the kernel on Jet by the thousand: instrumented,
  # GCC takes over 15 minutes on it on two cores. It stays uninstrumented (the
  # code it runs is the same kernel the other tests check instrumented).
  set_source_files_properties(tuners/hydraulic_fit.cc PROPERTIES COMPILE_OPTIONS "-fno-sanitize=all;-g0")
endif()

# The engine: a study resolved at a point (docs/model.md "Derived values"), for every kind and front end.
file(GLOB AFCIS_ENGINE_SOURCES CONFIGURE_DEPENDS src/engine/*.cc)
add_library(afcis_engine STATIC ${AFCIS_ENGINE_SOURCES})
# Reading each kind's own sections (tune, sweep, pareto, fit, compare, frequency) lives here too.
target_link_libraries(afcis_engine PUBLIC afcis_study afcis_tuners)

# Results: run folders, the SQLite catalogue, CSV/JSON/gnuplot/markdown writers, progress.
file(GLOB AFCIS_RESULTS_SOURCES CONFIGURE_DEPENDS src/results/*.cc)
add_library(afcis_results STATIC ${AFCIS_RESULTS_SOURCES})
target_compile_definitions(afcis_results PUBLIC AFCIS_VERSION="${PROJECT_VERSION}")
target_link_libraries(afcis_results PUBLIC afcis_engine PRIVATE SQLite::SQLite3)

# Parallel execution across processes: the MPI task farm and its wire format.
file(GLOB AFCIS_PARALLEL_SOURCES CONFIGURE_DEPENDS src/parallel/*.cc)
add_library(afcis_parallel STATIC ${AFCIS_PARALLEL_SOURCES})
target_link_libraries(afcis_parallel PUBLIC afcis_results)
if(AFCIS_WITH_MPI AND MPI_CXX_FOUND)
  target_compile_definitions(afcis_parallel PUBLIC AFCIS_WITH_MPI=1)
  target_link_libraries(afcis_parallel PRIVATE MPI::MPI_CXX)
  message(STATUS "afcis: MPI sweeps enabled (${MPI_CXX_LIBRARIES})")
endif()

# The command layer: one file per command or study kind, as a library the tests link.
file(GLOB AFCIS_APP_SOURCES CONFIGURE_DEPENDS src/app/*.cc src/app/paper/*.cc)
list(FILTER AFCIS_APP_SOURCES EXCLUDE REGEX ".*/main\\.cc$")
add_library(afcis_app STATIC ${AFCIS_APP_SOURCES})
target_link_libraries(afcis_app PUBLIC afcis_parallel)

add_executable(afcis src/app/main.cc)
target_link_libraries(afcis PRIVATE afcis_app CLI11::CLI11)

# The layers are linked into shared objects (the C++ library below, the Python
# extension): position independent (the afcis binary links the same objects).
set_target_properties(afcis_base afcis_kernel afcis_analysis afcis_objectives afcis_tuners afcis_study
  afcis_engine afcis_results afcis_parallel afcis_app PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The public C++ library (src/api/, README "C++ library"): libafcis.so with the
# public header <afcis/afcis.h>, standard types only. The layers and every
# third-party library are linked in PRIVATE and their symbols kept local
# (--exclude-libs), so a program using it needs none of their headers or
# packages: find_package(afcis) finds no dependency.
add_library(afcis_library SHARED src/api/afcis.cc src/api/bridge.cc)
add_library(afcis::afcis ALIAS afcis_library)
target_link_libraries(afcis_library PRIVATE afcis_app)
target_link_options(afcis_library PRIVATE -Wl,--exclude-libs,ALL)
target_compile_definitions(afcis_library PRIVATE AFCIS_BUILDING_LIBRARY)
target_compile_features(afcis_library INTERFACE cxx_std_17)
target_include_directories(afcis_library INTERFACE $<INSTALL_INTERFACE:include>)
set_target_properties(afcis_library PROPERTIES OUTPUT_NAME afcis EXPORT_NAME afcis
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

# cmake --install build --prefix P: P/bin/afcis, P/lib/libafcis.so,
# P/include/afcis/ and the package P/lib/cmake/afcis (examples/downstream/).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS afcis RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS afcis_library EXPORT afcisTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES src/api/afcis.h src/api/afcis_types.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/afcis)
set(AFCIS_CMAKE_PACKAGE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/afcis)
install(EXPORT afcisTargets NAMESPACE afcis:: DESTINATION ${AFCIS_CMAKE_PACKAGE_DIR})
configure_package_config_file(cmake/afcisConfig.cmake.in ${PROJECT_BINARY_DIR}/afcisConfig.cmake
  INSTALL_DESTINATION ${AFCIS_CMAKE_PACKAGE_DIR})
# 0.x: a minor version may change the API.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/afcisConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/afcisConfig.cmake ${PROJECT_BINARY_DIR}/afcisConfigVersion.cmake
  DESTINATION ${AFCIS_CMAKE_PACKAGE_DIR})

if(AFCIS_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  file(GLOB AFCIS_TEST_SOURCES CONFIGURE_DEPENDS tests/*_test.cc)
  if(AFCIS_SANITIZE)
    # The derivative through ceres::Jet instantiates the whole kernel on Jet:
    # instrumented, GCC takes over 14 minutes on it, so a sanitizer build could
    # only compile it uninstrumented, and then it would repeat the plain build's
    # test with nothing checked. It runs in the plain build only.
    list(FILTER AFCIS_TEST_SOURCES EXCLUDE REGEX ".*/jet_derivative_test\\.cc$")
  endif()
  add_executable(afcis_tests ${AFCIS_TEST_SOURCES})
  # What tests include themselves: sqlite3.h (a catalogue cut short), Eigen
  # (the plant's matrices), Boost's Sobol sequence, ceres/jet.h.
  target_link_libraries(afcis_tests PRIVATE afcis_app GTest::gtest_main
    SQLite::SQLite3 Eigen3::Eigen Boost::headers Ceres::ceres)
  # Where the tests read studies/ from. The mutation tool points its scratch
  # copy here at the original tree, so the test objects are the same and ccache serves them.
  set(AFCIS_TEST_SOURCE_DIR "${PROJECT_SOURCE_DIR}" CACHE PATH "Source tree the tests read studies from")
  target_compile_definitions(afcis_tests PRIVATE
    AFCIS_SOURCE_DIR="${AFCIS_TEST_SOURCE_DIR}")
  add_dependencies(afcis_tests afcis)
  include(GoogleTest)
  gtest_discover_tests(afcis_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
  # The layering and size rules of the README's "Layout" section.
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  add_test(NAME CodeHealth.LayersAndSizeLimits
           COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/cmake/check_code_health.py ${PROJECT_SOURCE_DIR})
  # Mutation testing (tests/mutation/, README "Mutation testing"): the tool runs
  # on demand; CI runs one mutation end to end. Small test programs, built only
  # on request, keep a mutation's rebuild to the files it touches:
  #  - the shaper probe: the input shaper and its test alone (three files: the CI check);
  #  - the kernel probe: the kernel's own sources compiled into it, so that a
  #    mutated kernel header rebuilds the few kernel files that include it and
  #    not the ~20 library files above the kernel that include it too;
  #  - the unit probe: unit tests of objectives, tuners and results on the libraries.
  add_executable(afcis_shaper_probe EXCLUDE_FROM_ALL tests/input_shaper_test.cc
                 src/control/input_shaper.cc src/control/shaper_sensitivity.cc)
  target_include_directories(afcis_shaper_probe PRIVATE src)
  target_link_libraries(afcis_shaper_probe PRIVATE GTest::gtest_main)
  add_executable(afcis_kernel_probe EXCLUDE_FROM_ALL ${AFCIS_KERNEL_SOURCES}
                 tests/afc_controller_test.cc tests/shaped_reference_test.cc tests/simulator_test.cc
                 tests/quarter_car_test.cc tests/road_test.cc tests/csv_road_test.cc
                 tests/mass_estimator_test.cc)
  target_link_libraries(afcis_kernel_probe PRIVATE afcis_base Eigen3::Eigen
    SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared
    SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared GTest::gtest_main)
  add_executable(afcis_unit_probe EXCLUDE_FROM_ALL tests/metrics_test.cc
                 tests/composite_objective_test.cc tests/nlopt_search_test.cc tests/pareto_front_test.cc
                 tests/catalog_test.cc tests/fnv_hash_test.cc tests/report_text_test.cc)
  target_link_libraries(afcis_unit_probe PRIVATE afcis_results GTest::gtest_main)
  if(NOT AFCIS_SANITIZE)
    add_test(NAME Mutation.ToolKillsOneMutation
             COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tests/mutation/mutate.py
                     --source ${PROJECT_SOURCE_DIR} --scratch ${PROJECT_BINARY_DIR}/mutation-check
                     --only zvdn-order-ignored --expect-killed)
    set_tests_properties(Mutation.ToolKillsOneMutation PROPERTIES LABELS mutation TIMEOUT 900)
  endif()
endif()

if(AFCIS_BUILD_PYTHON AND pybind11_FOUND)
  add_subdirectory(python)
endif()

if(AFCIS_BUILD_BENCH AND EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
