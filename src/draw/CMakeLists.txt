# SVG figures (issue 6): plain text generation, no library.
add_library(grasp_draw STATIC draw.cpp friction_draw.cpp)
target_include_directories(grasp_draw PUBLIC ${GRASP_PUBLIC_INCLUDE} PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(grasp_draw PUBLIC grasp_kernel)
