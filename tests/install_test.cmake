# Issue 9: the installed CMake package works for a project of its own.
#   cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... [-DLAUNCHER=ccache] -P install_test.cmake
# Installs the existing build tree (no rebuild) into WORK_DIR/prefix, configures and builds
# examples/consumer/ against it with find_package(grasp CONFIG REQUIRED), runs it on the
# 2 x 1 rectangle and checks its output: area 2 and rho^2 = (2^2 + 1^2)/12 = 5/12 exactly
# (derived by hand), and an M_w optimum equal to the installed `grasp optimize --json`'s.
# WORK_DIR is removed at the end, also when a step fails.
cmake_minimum_required(VERSION 3.18)
foreach(v BUILD_DIR SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "install_test.cmake: -D${v}=... is required")
  endif()
endforeach()

function(fail msg)
  file(REMOVE_RECURSE "${WORK_DIR}")
  message(FATAL_ERROR "Issue9Install: ${msg}")
endfunction()

function(run_step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    fail("${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
set(cbuild "${WORK_DIR}/consumer-build")
run_step("cmake --install" ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")
foreach(f include/grasp/polygon.hpp include/grasp/optimize.hpp lib/cmake/grasp/graspConfig.cmake
          lib/cmake/grasp/graspConfigVersion.cmake lib/cmake/grasp/graspTargets.cmake bin/grasp)
  if(NOT EXISTS "${prefix}/${f}")
    fail("${f} was not installed")
  endif()
endforeach()
set(launcher "")
if(LAUNCHER)  # false for "" and for a find_program result ending in -NOTFOUND
  set(launcher "-DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER}")
endif()
run_step("configuring examples/consumer" ${CMAKE_COMMAND} -S "${SOURCE_DIR}/examples/consumer" -B "${cbuild}"
         -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=${prefix}" ${launcher})
run_step("building examples/consumer" ${CMAKE_COMMAND} --build "${cbuild}")
set(poly "${SOURCE_DIR}/datasets/shapes/rectangle_2x1.txt")
run_step("running the consumer" "${cbuild}/consumer" "${poly}")
set(out "${step_output}")
foreach(line "vertices 4" "area 2 (exact)" "rho^2 5/12 (exact)" "found yes")
  string(FIND "${out}" "${line}\n" at)
  if(at LESS 0)
    fail("the consumer's output lacks '${line}':\n${out}")
  endif()
endforeach()
string(REGEX MATCH "quality_enclosure ([^\n]*) \\(enclosure\\)" _ "${out}")
set(consumer_enclosure "${CMAKE_MATCH_1}")
run_step("the installed grasp optimize" "${prefix}/bin/grasp" optimize "${poly}" --json --threads 1 --quiet)
string(JSON lo GET "${step_output}" quality_enclosure lo)
string(JSON hi GET "${step_output}" quality_enclosure hi)
if(NOT consumer_enclosure STREQUAL "{\"lo\":\"${lo}\",\"hi\":\"${hi}\"}")
  fail("the consumer's optimum ${consumer_enclosure} differs from grasp optimize's [${lo}, ${hi}]")
endif()
# With the Python module built (-DPYTHON=interpreter -DPYTHON_DIR=its install folder):
# the installed package imports from the prefix, with its stubs beside it.
if(DEFINED PYTHON AND NOT PYTHON STREQUAL "")
  set(site "${prefix}/${PYTHON_DIR}")
  foreach(f grasp/__init__.py grasp/__init__.pyi grasp/batch.py grasp/py.typed)
    if(NOT EXISTS "${site}/${f}")
      fail("the Python package file ${f} was not installed into ${site}")
    endif()
  endforeach()
  run_step("importing the installed grasp" ${CMAKE_COMMAND} -E env "PYTHONPATH=${site}" "${PYTHON}" -c
           "import grasp, os; from fractions import Fraction as F; P = grasp.Polygon.read('${poly}'); \
assert grasp.__file__.startswith('${site}'), grasp.__file__; assert (P.area, P.rho2) == (F(2), F(5, 12)); print('ok')")
endif()
file(REMOVE_RECURSE "${WORK_DIR}")
message(STATUS "Issue9Install: consumer built against ${prefix}: area 2, rho^2 5/12, M_w in [${lo}, ${hi}]")
