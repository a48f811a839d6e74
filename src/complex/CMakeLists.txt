# The M_f machinery (issue 4): exact polynomials, the small exact/float LP, the
# per-assignment M_f data and programs, the power diagrams (the only CGAL
# translation unit here: power_diagram_cgal.cpp) and the cell complex.
file(GLOB GRASP_COMPLEX_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(grasp_complex STATIC ${GRASP_COMPLEX_SOURCES})
target_include_directories(grasp_complex PUBLIC ${GRASP_PUBLIC_INCLUDE} PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(grasp_complex PUBLIC grasp_kernel PRIVATE CGAL::CGAL)
