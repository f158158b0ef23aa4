# The vesicle model library (prefix vf_) and the vesflow command-line tool.
# One object library, two archives: libvesflow.a (target vesflow_lib, what the
# tests, benchmarks and the command link) and libvesflow.so (vesflow_shared).
file(GLOB VF_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.c)
add_library(vesflow_obj OBJECT ${VF_SOURCES})
set_target_properties(vesflow_obj PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(vesflow_obj PRIVATE ${PROJECT_SOURCE_DIR}/include
                           ${CMAKE_BINARY_DIR}/generated ${PROJECT_SOURCE_DIR}/continuation/include)
target_link_libraries(vesflow_obj PRIVATE vesflow_dep::model)

set(vf_iface $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
             $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/generated>
             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
add_library(vesflow_lib STATIC $<TARGET_OBJECTS:vesflow_obj>)
set_target_properties(vesflow_lib PROPERTIES OUTPUT_NAME vesflow EXPORT_NAME vesflow_static)
target_include_directories(vesflow_lib PUBLIC ${vf_iface})
target_link_libraries(vesflow_lib PUBLIC cont vesflow_dep::model)

add_library(vesflow_shared SHARED $<TARGET_OBJECTS:vesflow_obj>)
# INSTALL_RPATH $ORIGIN: the installed libvesflow.so finds libcont.so beside it
# (a program's RUNPATH does not apply to its libraries' own dependencies).
set_target_properties(vesflow_shared PROPERTIES OUTPUT_NAME vesflow EXPORT_NAME vesflow
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
                      INSTALL_RPATH "$ORIGIN")
target_include_directories(vesflow_shared PUBLIC ${vf_iface})
target_link_libraries(vesflow_shared PUBLIC cont_shared PRIVATE vesflow_dep::model)

add_library(vesflow::vesflow ALIAS vesflow_shared)
add_library(vesflow::vesflow_static ALIAS vesflow_lib)

file(GLOB VF_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.c)
if(VF_CLI_SOURCES)
  add_executable(vesflow ${VF_CLI_SOURCES})
  target_link_libraries(vesflow PRIVATE vesflow_lib)
  set_target_properties(vesflow PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  # data/ of an installed copy, relative to the binary (cli_figtable.c)
  file(RELATIVE_PATH vf_data_rel ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/vesflow/data)
  target_compile_definitions(vesflow PRIVATE VESFLOW_DATA_REL="${vf_data_rel}")
  if(VESFLOW_HAVE_MPI)
    # The distributed sweep (src/cli/cli_mpi.c); without it one process.
    target_link_libraries(vesflow PRIVATE MPI::MPI_C)
    target_compile_definitions(vesflow PRIVATE VESFLOW_HAVE_MPI=1)
  endif()
endif()
