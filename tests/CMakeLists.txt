find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB GRASP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(grasp_tests ${GRASP_TEST_SOURCES})
target_link_libraries(grasp_tests PRIVATE grasp_kernel grasp_certify nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(grasp_tests PRIVATE
  GRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GRASP_EXE="$<TARGET_FILE:grasp>")
add_dependencies(grasp_tests grasp)
gtest_discover_tests(grasp_tests DISCOVERY_TIMEOUT 60)
