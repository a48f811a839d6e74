# The Python module `grasp` (issue 9): the pybind11 extension _grasp plus the pure-Python
# package files, assembled in ${PROJECT_BINARY_DIR}/python/grasp/ (PYTHONPATH=build/python)
# and installed by cmake --install into GRASP_PYTHON_INSTALL_DIR.
find_package(pybind11 2.6 CONFIG REQUIRED)

pybind11_add_module(_grasp MODULE grasp_module.cpp)
target_link_libraries(_grasp PRIVATE grasp::grasp grasp::certify)
set(GRASP_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/grasp)
set_target_properties(_grasp PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${GRASP_PYTHON_PACKAGE_DIR})

set(GRASP_PYTHON_FILES __init__.py batch.py __init__.pyi batch.pyi py.typed)
foreach(f ${GRASP_PYTHON_FILES})
  configure_file(grasp/${f} ${GRASP_PYTHON_PACKAGE_DIR}/${f} COPYONLY)
  list(APPEND GRASP_PYTHON_BUILT ${GRASP_PYTHON_PACKAGE_DIR}/${f})
endforeach()

install(TARGETS _grasp LIBRARY DESTINATION ${GRASP_PYTHON_INSTALL_DIR}/grasp)
install(FILES ${GRASP_PYTHON_BUILT} DESTINATION ${GRASP_PYTHON_INSTALL_DIR}/grasp)

if(GRASP_BUILD_TESTS)
  # One ctest entry for the pytest suite in tests/python/ (<= 60 s).
  add_test(NAME Issue9Python.Pytest
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python)
  set(env "PYTHONPATH=${PROJECT_BINARY_DIR}/python;GRASP_EXE=$<TARGET_FILE:grasp>;GRASP_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  # Sanitizer builds (tools/ci-extra.sh): the interpreter is not instrumented, so the
  # sanitizer runtime is preloaded into it; CPython's own exit-time allocations are no leaks.
  if(GRASP_TEST_PRELOAD)
    string(APPEND env ";LD_PRELOAD=${GRASP_TEST_PRELOAD};ASAN_OPTIONS=detect_leaks=0")
  endif()
  set_tests_properties(Issue9Python.Pytest PROPERTIES ENVIRONMENT "${env}" TIMEOUT 300)
endif()
