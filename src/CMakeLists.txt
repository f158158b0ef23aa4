# The vesicle model library (prefix vf_) and the vesflow command-line tool.
# One object library, two archives: libvesflow.a (target vesflow_lib, what the
# tests, benchmarks and the command link) and libvesflow.so (vesflow_shared).
# Every source is listed: a new file is added here on purpose.
set(VF_SOURCES
    boundary.c
    boundary_classify.c
    boundary_eval.c
    boundary_outside.c
    boundary_problem.c
    boundary_seed.c
    boundary_special.c
    boundary_trace.c
    boundary_tsline.c
    chebyshev.c
    classify.c
    continue.c
    cycles.c
    cycles_chart.c
    cycles_end.c
    cycles_start.c
    dynamics.c
    energy.c
    figures.c
    figures_fig2.c
    figures_fig3.c
    figures_phase.c
    figures_phase_bisect.c
    figures_phase_window.c
    figures_points.c
    fixed_points.c
    geometry.c
    keller_skalak.c
    model.c
    model_qs.c
    noise.c
    ode.c
    problem.c
    qs_cycles.c
    redcell.c
    shape_table.c
    status.c
    sweep.c
    tsconnect.c
    tsconnect_end.c)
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

set(VF_CLI_SOURCES
    cli/cli_figplot.c
    cli/cli_figtable.c
    cli/cli_model.c
    cli/cli_mpi.c
    cli/cli_opts.c
    cli/cli_output.c
    cli/cli_plot.c
    cli/cli_progress.c
    cli/cli_tsv.c
    cli/cli_vary.c
    cli/cmd_boundary.c
    cli/cmd_compare.c
    cli/cmd_continue.c
    cli/cmd_cycles.c
    cli/cmd_fig1b.c
    cli/cmd_fixed_points.c
    cli/cmd_paper.c
    cli/cmd_phase_diagram.c
    cli/cmd_phase_diagram_plot.c
    cli/cmd_plot.c
    cli/cmd_redcell.c
    cli/cmd_redcell_data.c
    cli/cmd_redcell_tst.c
    cli/cmd_run.c
    cli/cmd_shape.c
    cli/cmd_sweep.c
    cli/cmd_tsline.c
    cli/main.c)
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
