# A program outside the workbench that uses its installed C++ library:
#   cmake --install build --prefix P      (in the workbench)
#   cmake -S examples/downstream -B build-downstream -DCMAKE_PREFIX_PATH=P
#   cmake --build build-downstream && build-downstream/simulate_study studies/paper_2008/afc.toml
cmake_minimum_required(VERSION 3.22)
project(afcis_downstream LANGUAGES CXX)

find_package(afcis 0.1 CONFIG REQUIRED)

add_executable(simulate_study main.cc)
target_compile_features(simulate_study PRIVATE cxx_std_17)
target_link_libraries(simulate_study PRIVATE afcis::afcis)
