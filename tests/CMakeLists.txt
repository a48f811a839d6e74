find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB GRASP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(grasp_tests ${GRASP_TEST_SOURCES})
# CGAL is used by one test translation unit only (the convex-hull cross-check).
target_link_libraries(grasp_tests PRIVATE grasp_kernel GTest::gtest_main nlohmann_json::nlohmann_json CGAL::CGAL)
target_compile_definitions(grasp_tests PRIVATE
  GRASP_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GRASP_EXE="$<TARGET_FILE:grasp>")
add_dependencies(grasp_tests grasp)
gtest_discover_tests(grasp_tests DISCOVERY_TIMEOUT 60)
