# One deterministic program per module. tests/cont/ programs link the engine only
# (layering check: they cannot see vesflow headers); tests/vf/ link the model.
# A file named *_slow.c is labelled "slow" (run alone: ctest -L slow).
function(vf_register_tests dir lib)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/test_*.c)
  foreach(src ${srcs})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${name} PRIVATE ${lib})
    add_test(NAME ${dir}/${name} COMMAND ${name})
    set_tests_properties(${dir}/${name} PROPERTIES TIMEOUT 600
                         ENVIRONMENT "VESFLOW_BIN=${CMAKE_BINARY_DIR}/vesflow")
    if(name MATCHES "_slow$")
      set_tests_properties(${dir}/${name} PROPERTIES LABELS slow)
    endif()
  endforeach()
endfunction()
vf_register_tests(cont cont)
vf_register_tests(vf vesflow_lib)

# Command-line checks (bad input, exit codes) are shell scripts run against the binary.
file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_*.sh)
foreach(t ${cli_tests})
  get_filename_component(name ${t} NAME_WE)
  add_test(NAME cli/${name} COMMAND bash ${t} ${CMAKE_BINARY_DIR}/vesflow)
  set_tests_properties(cli/${name} PROPERTIES TIMEOUT 600)
  if(VESFLOW_SANITIZE)
    # instrumented binaries run several times slower: per-case time limits scale
    set_tests_properties(cli/${name} PROPERTIES TIMEOUT 1800
                         ENVIRONMENT "VESFLOW_TEST_SLOWDOWN=4")
  endif()
endforeach()

# The distributed sweep (VESFLOW_MPI=ON builds only): 1, 2 and 3 ranks give the
# single-process table byte for byte; a failing rank is reported.  Label mpi.
if(VESFLOW_HAVE_MPI)
  add_test(NAME mpi/sweep_ranks COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi/sweep_ranks.sh
           ${CMAKE_BINARY_DIR}/vesflow ${MPIEXEC_EXECUTABLE})
  set_tests_properties(mpi/sweep_ranks PROPERTIES TIMEOUT 600 LABELS mpi
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  # the noise ensembles of `vesflow paper` (Fig. 2) over 1, 2 and 3 ranks
  add_test(NAME mpi/paper_ranks COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi/paper_ranks.sh
           ${CMAKE_BINARY_DIR}/vesflow ${MPIEXEC_EXECUTABLE})
  set_tests_properties(mpi/paper_ranks PROPERTIES TIMEOUT 600 LABELS mpi
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
endif()
