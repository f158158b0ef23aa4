# The vesicle model library (prefix vf_) and the vesflow command-line tool.
file(GLOB VF_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_library(vesflow_lib STATIC ${VF_SOURCES})
set_target_properties(vesflow_lib PROPERTIES OUTPUT_NAME vesflow)
target_include_directories(vesflow_lib PUBLIC ${PROJECT_SOURCE_DIR}/include
                                       ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(vesflow_lib PUBLIC cont PkgConfig::GSL ${MATH_LIB})
if(OpenMP_C_FOUND)
  target_link_libraries(vesflow_lib PUBLIC OpenMP::OpenMP_C)
endif()

file(GLOB VF_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.c)
if(VF_CLI_SOURCES)
  add_executable(vesflow ${VF_CLI_SOURCES})
  target_link_libraries(vesflow PRIVATE vesflow_lib)
  set_target_properties(vesflow PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endif()
