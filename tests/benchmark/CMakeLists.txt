uchile_add_benchmark(lockstep_benchmark
  SOURCES lockstep_benchmark.cc
  LABELS protocol
  LIBS uchile_lockstep_driver
  NETNS)
