# The learning interface's sessions in-process (real ODE trials: sim integration).
uchile_add_test(learning_session_test SOURCES learning_session_test.cc LABELS sim integration
                LIBS uchile_sim_learn TIMEOUT 120)
