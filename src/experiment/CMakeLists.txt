# The paper's §4 study (issue 6): optimize() on every polygon of a data set.
find_package(Threads REQUIRED)
add_library(grasp_experiment STATIC experiment.cpp)
target_include_directories(grasp_experiment PUBLIC ${GRASP_PUBLIC_INCLUDE} PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(grasp_experiment PUBLIC grasp_kernel grasp_optimize grasp_draw nlohmann_json::nlohmann_json
                                       PRIVATE Threads::Threads)
