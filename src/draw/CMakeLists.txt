# SVG figures (issue 6): plain text generation, no library.
add_library(grasp_draw STATIC draw.cpp)
target_include_directories(grasp_draw PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(grasp_draw PUBLIC grasp_kernel)
set(GRASP_CLI_LIBS ${GRASP_CLI_LIBS} grasp_draw PARENT_SCOPE)
