/* parallel_internal.h -- private to the library: the number of OpenMP
 * threads a driver's parallel region runs on. */
#ifndef VESFLOW_PARALLEL_INTERNAL_H
#define VESFLOW_PARALLEL_INTERNAL_H

#ifdef _OPENMP
#include <omp.h>
#endif

/* The thread count of a params field n_threads: n > 0 is taken as given,
 * 0 (or less) means the OpenMP default (omp_get_max_threads); 1 without
 * OpenMP. */
static inline int vf__thread_count(int n) {
#ifdef _OPENMP
  return n > 0 ? n : omp_get_max_threads();
#else
  (void)n;
  return 1;
#endif
}

#endif
