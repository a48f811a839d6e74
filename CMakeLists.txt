cmake_minimum_required(VERSION 3.18)
project(grasp VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(GRASP_BUILD_TESTS "Build the GoogleTest suite (ctest)" ON)
option(GRASP_BUILD_BENCH "Build the Google Benchmark programs in bench/" ON)
option(GRASP_EXPENSIVE_CHECKS "Check expensive postconditions (CGAL style)" OFF)
option(GRASP_BUILD_FUZZ "Build the libFuzzer programs in tests/fuzz/ (clang; tools/ci-extra.sh)" OFF)

find_package(PkgConfig REQUIRED)
pkg_check_modules(GRASP_GMP REQUIRED IMPORTED_TARGET gmp gmpxx)
pkg_check_modules(GRASP_MPFR REQUIRED IMPORTED_TARGET mpfr)
# MPFI has no pkg-config file on Debian: an imported target of our own.
find_library(MPFI_LIBRARY mpfi REQUIRED)
find_path(MPFI_INCLUDE_DIR mpfi.h REQUIRED)
if(NOT TARGET grasp_mpfi)
  add_library(grasp_mpfi UNKNOWN IMPORTED)
  set_target_properties(grasp_mpfi PROPERTIES IMPORTED_LOCATION "${MPFI_LIBRARY}"
                                              INTERFACE_INCLUDE_DIRECTORIES "${MPFI_INCLUDE_DIR}")
endif()
find_package(CGAL 5.5 REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(nlohmann_json 3.10 REQUIRED)

add_compile_options(-Wall -Wextra)
# CGAL's assertions stay on in Release unless NDEBUG-style flags say otherwise.

# ---- the layers (docs/ARCHITECTURE.md), each a library in its folder ------------
# Public headers live in include/grasp/, each owned by the target that implements it.
set(GRASP_PUBLIC_INCLUDE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
add_subdirectory(src/kernel)      # grasp_kernel: numbers, intervals, polygon, grasp evaluation
add_subdirectory(src/complex)     # grasp_complex: the M_f machinery and the cell complex
add_subdirectory(src/optimize)    # grasp_optimize: optimizers, certificate writers, result JSON
add_subdirectory(src/draw)        # grasp_draw: SVG pictures
add_subdirectory(src/generate)    # grasp_generate: data sets
add_subdirectory(src/experiment)  # grasp_experiment: the paper's study
add_subdirectory(certify)         # grasp_certify: the independent checker

# The whole library in one target (grasp::grasp); the checker stays separate.
add_library(grasp_all INTERFACE)
target_link_libraries(grasp_all INTERFACE grasp_kernel grasp_complex grasp_optimize grasp_draw grasp_generate
                                          grasp_experiment)
add_library(grasp::grasp ALIAS grasp_all)
add_library(grasp::certify ALIAS grasp_certify)

# ---- the command-line tool: public headers only -------------------------------
file(GLOB GRASP_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(grasp ${GRASP_CLI_SOURCES})
target_include_directories(grasp PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/cli)
target_link_libraries(grasp PRIVATE grasp::grasp grasp::certify Boost::program_options nlohmann_json::nlohmann_json)

if(GRASP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GRASP_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(GRASP_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
