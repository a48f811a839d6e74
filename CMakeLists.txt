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
# The minimum versions, also written into the installed graspConfig.cmake.
set(GRASP_CGAL_MIN 5.5)
set(GRASP_BOOST_MIN 1.74)
set(GRASP_JSON_MIN 3.10)
set(GRASP_SIMDJSON_MIN 3.0)  # the checker's reader (certify/src/parse.cpp)
find_package(CGAL ${GRASP_CGAL_MIN} REQUIRED)
find_package(Boost ${GRASP_BOOST_MIN} REQUIRED COMPONENTS program_options)
find_package(nlohmann_json ${GRASP_JSON_MIN} REQUIRED)
find_package(simdjson ${GRASP_SIMDJSON_MIN} REQUIRED)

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

# ---- install: headers, static libraries, the executable, the CMake package -----
# cmake --install build --prefix P; then find_package(grasp CONFIG REQUIRED) with
# CMAKE_PREFIX_PATH=P gives grasp::grasp and grasp::certify (examples/consumer/).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(GRASP_LIBRARIES grasp_kernel grasp_complex grasp_optimize grasp_draw grasp_generate grasp_experiment grasp_certify)
foreach(lib ${GRASP_LIBRARIES})
  string(REPLACE "grasp_" "" short ${lib})
  set_target_properties(${lib} PROPERTIES EXPORT_NAME ${short})  # grasp::kernel, ..., grasp::certify
endforeach()
set_target_properties(grasp_all PROPERTIES EXPORT_NAME grasp)     # grasp::grasp
install(TARGETS ${GRASP_LIBRARIES} grasp_all EXPORT graspTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS grasp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/grasp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set(GRASP_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/grasp)
install(EXPORT graspTargets NAMESPACE grasp:: DESTINATION ${GRASP_CMAKE_DIR})
configure_package_config_file(cmake/graspConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/graspConfig.cmake
                              INSTALL_DESTINATION ${GRASP_CMAKE_DIR} PATH_VARS CMAKE_INSTALL_INCLUDEDIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/graspConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/graspConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/graspConfigVersion.cmake
              cmake/grasp_fplll.cmake DESTINATION ${GRASP_CMAKE_DIR})

# ---- the Python module (python/): default ON when pybind11 is found ---------------
# The Debian interpreter, whose python3-numpy/-pytest/-distributed tools/setup.sh installs.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
option(GRASP_BUILD_PYTHON "Build the Python module grasp (python/)" ${pybind11_FOUND})
set(GRASP_PYTHON_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages"
    CACHE STRING "where cmake --install puts the package grasp (relative to the prefix)")
# The static libraries also go into the Python extension (a shared object).
set_target_properties(${GRASP_LIBRARIES} PROPERTIES POSITION_INDEPENDENT_CODE ON)

if(GRASP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GRASP_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(GRASP_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(GRASP_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
