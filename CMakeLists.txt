cmake_minimum_required(VERSION 3.18)
project(vesflow VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(VESFLOW_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(VESFLOW_OPENMP "Use OpenMP for sweeps" ON)

add_compile_options(-Wall -Wextra -Wshadow -Wno-unused-parameter)
# _POSIX_C_SOURCE for isatty/getopt_long helpers; no GNU extensions in the numerics.
add_compile_definitions(_POSIX_C_SOURCE=200809L)
if(VESFLOW_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(GSL REQUIRED IMPORTED_TARGET gsl)
pkg_check_modules(LAPACKE REQUIRED IMPORTED_TARGET lapacke)
pkg_check_modules(ARPACK REQUIRED IMPORTED_TARGET arpack)
find_library(LAPACK_LIB NAMES lapack REQUIRED)
find_library(BLAS_LIB NAMES blas REQUIRED)
find_path(UMFPACK_INCLUDE_DIR umfpack.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(UMFPACK_LIB NAMES umfpack REQUIRED)
find_library(MATH_LIB m)
if(VESFLOW_OPENMP)
  find_package(OpenMP COMPONENTS C)
endif()

configure_file(include/vesflow/version.h.in ${CMAKE_BINARY_DIR}/generated/vesflow/version.h @ONLY)

enable_testing()
add_subdirectory(continuation)
add_subdirectory(src)
add_subdirectory(tests)
add_subdirectory(bench)
