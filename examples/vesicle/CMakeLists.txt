# Builds the example against an installed vesflow:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/path/to/prefix && cmake --build build
cmake_minimum_required(VERSION 3.18)
project(vesicle_example LANGUAGES C)
find_package(vesflow 0.1 REQUIRED)
add_executable(vesicle vesicle.c)
target_link_libraries(vesicle PRIVATE vesflow::vesflow)
add_executable(vesicle_static vesicle.c)
target_link_libraries(vesicle_static PRIVATE vesflow::vesflow_static)
