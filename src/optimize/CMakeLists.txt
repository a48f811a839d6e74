# Optimizers (issues 3 and 4), their certificate writers and the result JSON.
file(GLOB GRASP_OPTIMIZE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(grasp_optimize STATIC ${GRASP_OPTIMIZE_SOURCES})
target_include_directories(grasp_optimize PUBLIC ${GRASP_PUBLIC_INCLUDE} PRIVATE ${PROJECT_SOURCE_DIR}/src)
# The certificate writer walks the checker's own traversal (certify::Frontier), so that
# its records are exactly the ones the checker asks for.
target_link_libraries(grasp_optimize PUBLIC grasp_kernel grasp_complex grasp_certify)
# Integer relations for the exact M_w optimum (mw_exact.cpp, issue 13): fplll's LLL.
pkg_check_modules(GRASP_FPLLL REQUIRED IMPORTED_TARGET fplll)
# fplll's shared library binds some 17,000 of its own symbols whenever a process that
# links it starts: half of `grasp --help` (8.2 -> 4.2 ms) and 6 of the 27 ms of `grasp
# optimize` at n = 100 (docs/PERFORMANCE.md, fourteenth session). Executables therefore
# link its static archive, where Debian ships one (position-independent executable code:
# fine for executables, not for shared objects such as the Python module, which keep the
# shared library). The same choice is made in the installed graspConfig.cmake.
find_library(GRASP_FPLLL_ARCHIVE NAMES libfplll.a)
find_package(Threads REQUIRED)
add_library(grasp_fplll_for_executables INTERFACE IMPORTED GLOBAL)
if(GRASP_FPLLL_ARCHIVE)
  set_target_properties(grasp_fplll_for_executables PROPERTIES
                        INTERFACE_LINK_LIBRARIES "${GRASP_FPLLL_ARCHIVE};PkgConfig::GRASP_MPFR;PkgConfig::GRASP_GMP;Threads::Threads")
else()
  set_target_properties(grasp_fplll_for_executables PROPERTIES INTERFACE_LINK_LIBRARIES PkgConfig::GRASP_FPLLL)
endif()
target_link_libraries(grasp_optimize PRIVATE
                      $<IF:$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>,grasp_fplll_for_executables,PkgConfig::GRASP_FPLLL>)
