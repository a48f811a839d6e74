# Random polygons on line arrangements and the exactness cases (issue 6).
# arrangement.cpp is the only CGAL translation unit here.
add_library(grasp_generate STATIC generate.cpp arrangement.cpp exactness.cpp)
target_include_directories(grasp_generate PUBLIC ${GRASP_PUBLIC_INCLUDE} PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(grasp_generate PUBLIC grasp_kernel PRIVATE CGAL::CGAL nlohmann_json::nlohmann_json)
