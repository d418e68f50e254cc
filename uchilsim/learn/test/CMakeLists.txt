# The learning interface's sessions in-process (real ODE trials: sim integration).
uchile_add_test(learning_session_test SOURCES learning_session_test.cc LABELS sim integration
                LIBS uchile_sim_learn TIMEOUT 120)
# A walk trial headless and with cameras, in-process (docs/learning-protocol.md, trial).
uchile_add_benchmark(learning_trial_benchmark SOURCES ../learning_trial_benchmark.cc LABELS sim
                     LIBS uchile_sim_learn SMOKE_ARGS --benchmark_min_time=0.05)
