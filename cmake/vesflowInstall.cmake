# Install rules: libraries (shared and static), public headers, the CMake
# package (find_package(vesflow [COMPONENTS cont vesflow])), pkg-config files
# (cont.pc, vesflow.pc), the vesflow command and its man pages.  Every path is
# relative to the prefix (GNUInstallDirs), so the tree can be moved.
include(CMakePackageConfigHelpers)
set(VESFLOW_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/vesflow)

install(TARGETS cont_shared cont EXPORT vesflowContTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS vesflow_shared vesflow_lib EXPORT vesflowModelTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
if(TARGET vesflow)
  install(TARGETS vesflow RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  # published observations (data/README.md); found by the command relative to its binary
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/vesflow/data)
endif()
install(DIRECTORY ${PROJECT_SOURCE_DIR}/continuation/include/cont
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/vesflow
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(FILES ${CMAKE_BINARY_DIR}/generated/vesflow/version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/vesflow)

# The engine and the model are separate export sets: a consumer of
# vesflow::cont never sees the model library or GSL.
install(EXPORT vesflowContTargets NAMESPACE vesflow:: FILE vesflowContTargets.cmake
        DESTINATION ${VESFLOW_CMAKE_DIR})
install(EXPORT vesflowModelTargets NAMESPACE vesflow:: FILE vesflowModelTargets.cmake
        DESTINATION ${VESFLOW_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/vesflowConfig.cmake.in
  ${CMAKE_BINARY_DIR}/cmake/vesflowConfig.cmake INSTALL_DESTINATION ${VESFLOW_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/cmake/vesflowConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/cmake/vesflowConfig.cmake
              ${CMAKE_BINARY_DIR}/cmake/vesflowConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/vesflowDependencies.cmake
        DESTINATION ${VESFLOW_CMAKE_DIR})

# pkg-config: prefix found from the .pc file's own place (${pcfiledir}).
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
  set(VESFLOW_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
  set(VESFLOW_PC_LIBDIR "${CMAKE_INSTALL_LIBDIR}")
else()
  set(VESFLOW_PC_PREFIX "\${pcfiledir}/..")
  string(REPLACE "/" ";" _vf_parts "${CMAKE_INSTALL_LIBDIR}")
  foreach(_vf_part ${_vf_parts})
    string(APPEND VESFLOW_PC_PREFIX "/..")
  endforeach()
  set(VESFLOW_PC_LIBDIR "\${prefix}/${CMAKE_INSTALL_LIBDIR}")
endif()
if(IS_ABSOLUTE "${CMAKE_INSTALL_INCLUDEDIR}")
  set(VESFLOW_PC_INCLUDEDIR "${CMAKE_INSTALL_INCLUDEDIR}")
else()
  set(VESFLOW_PC_INCLUDEDIR "\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}")
endif()
set(VESFLOW_PC_OPENMP "")
if(VESFLOW_DEP_OPENMP)
  set(VESFLOW_PC_OPENMP "${OpenMP_C_FLAGS}")
endif()
foreach(pc cont vesflow)
  configure_file(${PROJECT_SOURCE_DIR}/cmake/${pc}.pc.in ${CMAKE_BINARY_DIR}/pkgconfig/${pc}.pc @ONLY)
  install(FILES ${CMAKE_BINARY_DIR}/pkgconfig/${pc}.pc
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endforeach()

# Man pages vesflow(1) and vesflow-<command>(1), from the --help texts.
find_program(HELP2MAN_EXECUTABLE help2man)
if(TARGET vesflow AND HELP2MAN_EXECUTABLE)
  add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/man/vesflow.1
    COMMAND ${CMAKE_COMMAND} -DVESFLOW_BIN=$<TARGET_FILE:vesflow>
            -DHELP2MAN=${HELP2MAN_EXECUTABLE} -DOUT_DIR=${CMAKE_BINARY_DIR}/man
            -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/vesflowMan.cmake
    DEPENDS vesflow ${PROJECT_SOURCE_DIR}/cmake/vesflowMan.cmake
    COMMENT "Man pages from vesflow --help (help2man)")
  add_custom_target(man ALL DEPENDS ${CMAKE_BINARY_DIR}/man/vesflow.1)
  install(DIRECTORY ${CMAKE_BINARY_DIR}/man/ DESTINATION ${CMAKE_INSTALL_MANDIR}/man1
          FILES_MATCHING PATTERN "*.1")
elseif(TARGET vesflow)
  message(STATUS "help2man not found: no man pages (scripts/install-deps.sh installs it)")
endif()
