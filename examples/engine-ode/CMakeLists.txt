# Builds the example against an installed vesflow:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/path/to/prefix && cmake --build build
# Only the engine is needed: COMPONENTS cont (no vesicle library, no GSL).
cmake_minimum_required(VERSION 3.18)
project(engine_ode LANGUAGES C)
find_package(vesflow 0.1 REQUIRED COMPONENTS cont)
add_executable(engine_ode engine_ode.c)
target_link_libraries(engine_ode PRIVATE vesflow::cont)
# The same program against the static library.
add_executable(engine_ode_static engine_ode.c)
target_link_libraries(engine_ode_static PRIVATE vesflow::cont_static)
