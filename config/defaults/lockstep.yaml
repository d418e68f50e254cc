# Timing of the lockstep protocol on the process side (docs/lockstep.md).
start_timeout_ms: 60000   # say hello this long at most before giving up: no clock came
clock_timeout_ms: 10000   # after the first tick, this long without one means the clock is gone
input_timeout_ms: 2000    # a message a tick lists must arrive within this
hello_period_ms: 50       # how often to say hello during start-up
