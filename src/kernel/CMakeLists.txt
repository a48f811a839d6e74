# The kernel: exact numbers, MPFI enclosures, polygon input and validation, the
# exact force-closure predicate, the grasp metrics and frictional grasps. CGAL only in
# simple_cgal.cpp, predicates.cpp and friction.cpp (its interval filter).
add_library(grasp_kernel STATIC
  number.cpp
  interval.cpp
  double_interval.cpp
  polygon.cpp
  polygon_io.cpp
  simple_cgal.cpp
  predicates.cpp
  grasp.cpp
  friction.cpp
  friction_least.cpp
  output.cpp
)
target_include_directories(grasp_kernel PUBLIC ${GRASP_PUBLIC_INCLUDE}
                                        PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(grasp_kernel PUBLIC PkgConfig::GRASP_GMP PkgConfig::GRASP_MPFR grasp_mpfi
                                   nlohmann_json::nlohmann_json
                                   PRIVATE CGAL::CGAL)
if(GRASP_EXPENSIVE_CHECKS)
  target_compile_definitions(grasp_kernel PUBLIC GRASP_EXPENSIVE_CHECKS=1)
endif()
