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

find_package(PkgConfig REQUIRED)
pkg_check_modules(GRASP_GMP REQUIRED IMPORTED_TARGET gmp gmpxx)
pkg_check_modules(GRASP_MPFR REQUIRED IMPORTED_TARGET mpfr)
find_library(MPFI_LIBRARY mpfi REQUIRED)
find_path(MPFI_INCLUDE_DIR mpfi.h REQUIRED)
find_package(CGAL 5.5 REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(nlohmann_json 3.10 REQUIRED)

add_compile_options(-Wall -Wextra)
# CGAL's assertions stay on in Release unless NDEBUG-style flags say otherwise.

# ---- kernel: numbers, polygon, wrenches, predicates, grasp quality ----------
add_library(grasp_kernel STATIC
  src/kernel/number.cpp
  src/kernel/interval.cpp
  src/kernel/polygon.cpp
  src/kernel/polygon_io.cpp
  src/kernel/simple_cgal.cpp
  src/kernel/predicates.cpp
  src/kernel/grasp.cpp
)
target_include_directories(grasp_kernel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${MPFI_INCLUDE_DIR}
                                        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(grasp_kernel PUBLIC PkgConfig::GRASP_GMP PkgConfig::GRASP_MPFR ${MPFI_LIBRARY}
                                   PRIVATE CGAL::CGAL nlohmann_json::nlohmann_json)
if(GRASP_EXPENSIVE_CHECKS)
  target_compile_definitions(grasp_kernel PUBLIC GRASP_EXPENSIVE_CHECKS=1)
endif()

# ---- the rest of the layers --------------------------------------------------
set(GRASP_SUBDIRS src/metrics src/optimize src/complex src/generate src/experiment src/draw)
foreach(d ${GRASP_SUBDIRS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()
add_subdirectory(certify)

# ---- the command-line tool ---------------------------------------------------
file(GLOB GRASP_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/cli/*.cpp)
add_executable(grasp ${GRASP_CLI_SOURCES})
target_include_directories(grasp PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(grasp PRIVATE grasp_kernel Boost::program_options nlohmann_json::nlohmann_json)
foreach(lib ${GRASP_CLI_LIBS})
  target_link_libraries(grasp PRIVATE ${lib})
endforeach()
if(TARGET grasp_certify)
  target_link_libraries(grasp PRIVATE grasp_certify)
endif()

if(GRASP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GRASP_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
