# grasp_certify: the independent certificate checker (issue 5, docs/CERTIFICATE.md).
# It links the kernel only for its public Polygon / Rational / Interval types; its
# public header is include/grasp/certify.hpp.
add_library(grasp_certify STATIC src/parse.cpp src/bounds.cpp src/frontier.cpp src/friction.cpp src/certify.cpp)
target_include_directories(grasp_certify PUBLIC ${GRASP_PUBLIC_INCLUDE} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(grasp_certify PUBLIC grasp_kernel PRIVATE nlohmann_json::nlohmann_json simdjson::simdjson)
# The double-interval filter widens every rounded operation; no fused contractions.
target_compile_options(grasp_certify PRIVATE -ffp-contract=off)
