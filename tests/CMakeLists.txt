# One deterministic program per module. tests/cont/ programs link the engine only
# (layering check: they cannot see vesflow headers); tests/vf/ link the model.
# A file named *_slow.c is labelled "slow" (run alone: ctest -L slow).
function(vf_register_tests dir lib)
  foreach(name ${ARGN})
    add_executable(${name} ${dir}/${name}.c)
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
vf_register_tests(cont cont
    test_bp_general
    test_bp_polish
    test_bp_switch
    test_bratu
    test_codim2_ab
    test_codim2_chain
    test_codim2_errors
    test_codim2_n3
    test_codim2_normal_forms
    test_curve
    test_curve_state
    test_curve_weights
    test_eigs
    test_engine_contract
    test_engine_units
    test_eq_ab
    test_eq_api
    test_eq_brusselator
    test_eq_failure
    test_eq_normal_forms
    test_fd_jac_reuse
    test_io
    test_normal_form
    test_param_domain
    test_po_branch
    test_po_event
    test_po_floquet
    test_po_orbit
    test_po_pdns
    test_scaling
    test_sparse
    test_splu_band
    test_step_control)
vf_register_tests(vf vesflow_lib
    test_boundary
    test_boundary_codim2
    test_boundary_failure
    test_boundary_ts_slow
    test_boundary_tsline_slow
    test_classify
    test_classify_hopf
    test_classify_tsline
    test_continue
    test_continue_boundary_slow
    test_continue_driver
    test_continue_failure
    test_cycles
    test_cycles_chart
    test_cycles_levels
    test_dynamics
    test_energy
    test_figures
    test_figures_phase
    test_figures_models
    test_figures_slow
    test_fixed_points
    test_geometry
    test_heun
    test_keller_skalak
    test_model
    test_model_levels
    test_model_limit
    test_model_qs
    test_model_stats
    test_noise
    test_noise_split
    test_ode
    test_problem
    test_qs_cycles
    test_qs_cycles_line
    test_redcell
    test_redcell_ks
    test_shape_table
    test_sweep
    test_sweep_partition
    test_tsconnect
    test_tsconnect_end
    test_tsconnect_slow
    test_work_limit)

# The build lists its sources explicitly: every .c and test file must be named.
add_test(NAME build/source_lists
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/build/test_source_lists.sh ${PROJECT_SOURCE_DIR})

# Command-line checks (bad input, exit codes) are shell scripts run against the binary.
set(cli_tests
    test_bad_input
    test_boundary
    test_compare_ts
    test_continue
    test_cycles
    test_failures
    test_fig1b
    test_fig1b_methods
    test_fixed_points
    test_fuzz
    test_help_table
    test_models
    test_models_figures
    test_na_markers
    test_output_safety
    test_paper
    test_phase_diagram
    test_phase_diagram_data
    test_plot
    test_progress
    test_range_edges
    test_reset_rule
    test_shape_redcell
    test_shape_values
    test_small_things
    test_sweep
    test_tables
    test_tsline
    test_validation)
foreach(name ${cli_tests})
  add_test(NAME cli/${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/${name}.sh
           ${CMAKE_BINARY_DIR}/vesflow)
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
