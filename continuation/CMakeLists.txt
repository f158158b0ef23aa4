# The generic continuation engine (prefix cont_). Knows nothing about vesicles:
# it must never include a vesflow header.
file(GLOB CONT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.c)
add_library(cont STATIC ${CONT_SOURCES})
target_include_directories(cont PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                PRIVATE ${UMFPACK_INCLUDE_DIR})
target_link_libraries(cont PUBLIC PkgConfig::LAPACKE PkgConfig::ARPACK ${UMFPACK_LIB}
                      ${LAPACK_LIB} ${BLAS_LIB} ${MATH_LIB})
