# Benchmarks: not tests. Each bench_*.c becomes an executable; scripts/bench runs them.
set(bench_names
    bench_boundary
    bench_classify
    bench_cont
    bench_cont2
    bench_cycles
    bench_dynamics
    bench_figures
    bench_fixed_points
    bench_model
    bench_models
    bench_po
    bench_sparse
    bench_tsline)
foreach(name ${bench_names})
  add_executable(${name} ${name}.c)
  target_link_libraries(${name} PRIVATE vesflow_lib)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
endforeach()
