uchile_add_benchmark(lockstep_benchmark
  SOURCES lockstep_benchmark.cc
  LABELS protocol
  LIBS uchile_lockstep_driver
  NETNS)

# One full localization update per frame (EKF, single landmark, MCL with lines,
# ball EKF) beside a bare 50-particle MCL, alternated frame by frame.
uchile_add_benchmark(localization_benchmark
  SOURCES localization_benchmark.cc
  LABELS localization
  LIBS uchile_localization
  SMOKE_ARGS --benchmark_min_time=0.05)
