find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB GRASP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(grasp_tests ${GRASP_TEST_SOURCES})
# CGAL is used by one test translation unit only (the convex-hull cross-check).
target_link_libraries(grasp_tests PRIVATE grasp::grasp grasp::certify nlohmann_json::nlohmann_json
                                          CGAL::CGAL GTest::gtest_main)
target_include_directories(grasp_tests PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/bench)
target_compile_definitions(grasp_tests PRIVATE
  GRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GRASP_EXE="$<TARGET_FILE:grasp>")
add_dependencies(grasp_tests grasp)
# The bad-input cases are test parameters read from the manifest: rebuild (and so
# re-discover the tests) when it changes.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/test_bad_inputs.cpp PROPERTIES
  OBJECT_DEPENDS ${PROJECT_SOURCE_DIR}/datasets/bad/expected.tsv)
gtest_discover_tests(grasp_tests DISCOVERY_TIMEOUT 60)
# Label `no_sanitizer`: tests that cannot run in a sanitizer build; tools/ci-extra.sh skips
# them there (ctest -LE no_sanitizer), ./test runs them (docs/ROBUSTNESS.md, CI: why each).
# A discovered test is labelled by a script ctest reads after the discovered list.
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/no_sanitizer_labels.cmake
     "set_tests_properties(Issue10Limits.CertifyMemoryFollowsTheCertificate PROPERTIES LABELS no_sanitizer)\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/no_sanitizer_labels.cmake)

# Issue 9: install into a temporary prefix and build examples/consumer/ against it.
# ccache speeds the consumer's build where it is installed; without it the build runs plain
# (a not-found program must not reach CMAKE_CXX_COMPILER_LAUNCHER: issue 9's test failed on a
# machine without ccache, "GRASP_CCACHE-NOTFOUND: No such file or directory").
find_program(GRASP_CCACHE ccache)
set(GRASP_INSTALL_TEST_LAUNCHER "")
if(GRASP_CCACHE)
  set(GRASP_INSTALL_TEST_LAUNCHER -DLAUNCHER=${GRASP_CCACHE})
endif()
set(GRASP_INSTALL_TEST_PYTHON "")
if(GRASP_BUILD_PYTHON)  # the installed Python package is checked too
  set(GRASP_INSTALL_TEST_PYTHON -DPYTHON=${Python_EXECUTABLE} -DPYTHON_DIR=${GRASP_PYTHON_INSTALL_DIR})
endif()
add_test(NAME Issue9Install.Consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test_tmp ${GRASP_INSTALL_TEST_LAUNCHER}
                 ${GRASP_INSTALL_TEST_PYTHON} -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
set_tests_properties(Issue9Install.Consumer PROPERTIES LABELS no_sanitizer)
