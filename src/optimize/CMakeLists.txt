# Optimizers (issues 3 and 4), their certificate writers and the result JSON.
file(GLOB GRASP_OPTIMIZE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(grasp_optimize STATIC ${GRASP_OPTIMIZE_SOURCES})
target_include_directories(grasp_optimize PUBLIC ${GRASP_PUBLIC_INCLUDE} PRIVATE ${PROJECT_SOURCE_DIR}/src)
# The certificate writer walks the checker's own traversal (certify::Frontier), so that
# its records are exactly the ones the checker asks for.
target_link_libraries(grasp_optimize PUBLIC grasp_kernel grasp_complex grasp_certify)
# Integer relations for the exact M_w optimum (mw_exact.cpp, issue 13): fplll's LLL.
pkg_check_modules(GRASP_FPLLL REQUIRED IMPORTED_TARGET fplll)
include(${PROJECT_SOURCE_DIR}/cmake/grasp_fplll.cmake)  # executables: its static archive
target_link_libraries(grasp_optimize PRIVATE
                      $<IF:$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>,grasp_fplll_for_executables,PkgConfig::GRASP_FPLLL>)
