# libFuzzer targets for the parsers users feed by hand: the study file, the
# CSV reader (roads, reference traces) and `--set` overrides. A project of its
# own because it needs clang (Debian clang, libclang-rt-14-dev):
#   cmake -S tests/fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ && cmake --build build-fuzz -j2
#   build-fuzz/study_parser_fuzz -max_total_time=60 tests/fuzz/corpus/study
# A crash found here becomes a case in tests/bad_input_test.cc or tests/study_file_test.cc.
cmake_minimum_required(VERSION 3.22)
project(afcis_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the fuzz targets need clang: -DCMAKE_CXX_COMPILER=clang++")
endif()
find_package(tomlplusplus REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

set(ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../..)
set(SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=undefined -g -O1)
# The study layer and every layer under it (README "Layout"), found by folder so
# that files moving inside a layer do not break this build: no optimiser.
find_package(SUNDIALS REQUIRED COMPONENTS cvode nvecserial sunmatrixdense sunlinsoldense)
find_package(nlohmann_json 3 REQUIRED)
file(GLOB PARSER_SOURCES
  ${ROOT}/src/base/*.cc ${ROOT}/src/model/*.cc ${ROOT}/src/control/*.cc ${ROOT}/src/road/*.cc
  ${ROOT}/src/sim/*.cc ${ROOT}/src/signal/*.cc ${ROOT}/src/analysis/*.cc ${ROOT}/objectives/*.cc
  ${ROOT}/src/study/*.cc)
add_library(afcis_parsers STATIC ${PARSER_SOURCES})
target_include_directories(afcis_parsers PUBLIC ${ROOT}/src ${ROOT})
target_compile_options(afcis_parsers PUBLIC ${SANITIZE} -fsanitize=fuzzer-no-link)
target_link_options(afcis_parsers PUBLIC -fsanitize=address,undefined)
target_link_libraries(afcis_parsers PUBLIC tomlplusplus::tomlplusplus Eigen3::Eigen
  nlohmann_json::nlohmann_json SUNDIALS::cvode_shared
  SUNDIALS::nvecserial_shared SUNDIALS::sunmatrixdense_shared SUNDIALS::sunlinsoldense_shared)

foreach(target study_parser_fuzz csv_reader_fuzz set_override_fuzz)
  add_executable(${target} ${target}.cc)
  target_link_libraries(${target} PRIVATE afcis_parsers)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
