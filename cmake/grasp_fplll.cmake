# fplll for grasp (integer relations of the exact M_w optimum, mw_exact.cpp), included by
# src/optimize/CMakeLists.txt and, installed beside it, by graspConfig.cmake; it needs
# the targets PkgConfig::GRASP_FPLLL, PkgConfig::GRASP_MPFR and PkgConfig::GRASP_GMP.
# fplll's shared library binds some 17,000 of its own symbols whenever a process that
# links it starts: half of `grasp --help` (8.2 -> 4.0 ms) and 6 of the 27 ms of `grasp
# optimize` at n = 100 (docs/PERFORMANCE.md, fourteenth session). Executables therefore
# link its static archive where there is one (Debian's holds position-independent
# executable code: fine for executables, not for shared objects such as the Python
# module, which keep the shared library): link
#   $<IF:$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>,grasp_fplll_for_executables,PkgConfig::GRASP_FPLLL>
if(NOT TARGET grasp_fplll_for_executables)
  find_package(Threads REQUIRED)
  find_library(GRASP_FPLLL_ARCHIVE NAMES libfplll.a)
  add_library(grasp_fplll_for_executables INTERFACE IMPORTED GLOBAL)
  if(GRASP_FPLLL_ARCHIVE)
    set_target_properties(grasp_fplll_for_executables PROPERTIES
                          INTERFACE_LINK_LIBRARIES "${GRASP_FPLLL_ARCHIVE};PkgConfig::GRASP_MPFR;PkgConfig::GRASP_GMP;Threads::Threads")
  else()
    set_target_properties(grasp_fplll_for_executables PROPERTIES INTERFACE_LINK_LIBRARIES PkgConfig::GRASP_FPLLL)
  endif()
endif()
