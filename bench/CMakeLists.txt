# Google Benchmark programs (not part of ctest): one executable per bench_*.cpp.
find_package(benchmark REQUIRED)
file(GLOB GRASP_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
foreach(src ${GRASP_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/bench)
  target_link_libraries(${name} PRIVATE grasp::grasp grasp::certify benchmark::benchmark)
endforeach()
# The benchmark polygons as files, for whole-process runs of the CLI.
add_executable(star_polygon_file star_polygon_file.cpp)
target_include_directories(star_polygon_file PRIVATE ${PROJECT_SOURCE_DIR}/bench)
target_link_libraries(star_polygon_file PRIVATE grasp::grasp)
# bench_friction compares with a qhull evaluator (Debian libqhull-dev, reentrant libqhull_r).
find_library(GRASP_QHULL_R qhull_r REQUIRED)
target_link_libraries(bench_friction PRIVATE ${GRASP_QHULL_R})
