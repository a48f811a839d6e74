# A project that uses an installed grasp (issue 9):
#   cmake -S examples/consumer -B consumer-build -DCMAKE_PREFIX_PATH=<grasp prefix>
cmake_minimum_required(VERSION 3.18)
project(grasp_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(grasp 0.1 CONFIG REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE grasp::grasp)
