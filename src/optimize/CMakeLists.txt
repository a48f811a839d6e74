# Optimizers (issues 3 and 4): every .cpp in this folder.
file(GLOB GRASP_OPTIMIZE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(grasp_optimize STATIC ${GRASP_OPTIMIZE_SOURCES})
target_include_directories(grasp_optimize PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(grasp_optimize PUBLIC grasp_kernel)
# The M_f optimizers use the M_f machinery in src/complex (added after this
# folder; CMake resolves the target name at generation time).
if(EXISTS ${PROJECT_SOURCE_DIR}/src/complex/CMakeLists.txt)
  target_link_libraries(grasp_optimize PUBLIC grasp_complex)
endif()
set(GRASP_CLI_LIBS ${GRASP_CLI_LIBS} grasp_optimize PARENT_SCOPE)
