"""A process that dies or stays silent is named and the run stops, non-zero,
within 2 s, with no hang; bad command lines, configs and models are clear
errors with a non-zero exit."""
import os
import shutil
import signal
import tempfile
import time

from harness import binary, check, lcm_url, main, run, start, ROOT


def _robot_processes(url, *extra):
    return [start([binary(name), "--robot", "blue1", "--lcm-url", url, *extra]) for name in ("perceptual", "engine")]


def killing_a_process_makes_the_driver_name_it_and_exit_non_zero_within_2_s():
    url = lcm_url("failure-kill")
    perceptual, engine = _robot_processes(url)
    drv = start([binary("lockstep-driver"), "--lcm-url", url, "--ticks", "100000000"])
    try:
        time.sleep(1.0)  # hello, start, and some hundreds of ticks
        check(drv.poll() is None, "the driver is running")
        killed = time.monotonic()
        engine.send_signal(signal.SIGKILL)
        _, err = drv.communicate(timeout=10)
        elapsed = time.monotonic() - killed
        check(drv.returncode == 3, f"driver exit {drv.returncode}, expected 3: {err[-1000:]}")
        check("blue1/engine" in err and f"pid {engine.pid}" in err, f"the engine is named: {err[-1000:]}")
        check(elapsed < 2.0, f"the driver stopped {elapsed:.2f} s after the kill")
    finally:
        for p in (perceptual, engine, drv):
            if p.poll() is None:
                p.kill()
            p.wait()
    # The orphaned perceptual process stops by itself once the clock is gone
    # (its clock timeout), instead of hanging: checked in the next test.


def a_robot_process_exits_when_the_clock_goes_silent():
    with tempfile.TemporaryDirectory() as config:
        os.makedirs(os.path.join(config, "defaults"))
        with open(os.path.join(config, "defaults", "lockstep.yaml"), "w") as f:
            f.write("start_timeout_ms: 500\nclock_timeout_ms: 300\n")
        started = time.monotonic()
        proc = run([binary("perceptual"), "--lcm-url", lcm_url("failure-no-clock"), "--config", config], timeout=10)
        check(proc.returncode == 3, f"exit {proc.returncode}: {proc.stderr}")
        check("no tick from the clock within 500 ms" in proc.stderr, proc.stderr)
        check(time.monotonic() - started < 5, "it gave up promptly")


def a_spawned_process_that_dies_is_named_at_once():
    url = lcm_url("failure-spawned")
    drv = start([binary("lockstep-driver"), "--spawn", "--lcm-url", url, "--ticks", "100000000",
                 "--ack-timeout-ms", "5000"])
    try:
        time.sleep(1.0)
        out = run(["pgrep", "-P", str(drv.pid), "-x", "perceptual"])
        check(out.returncode == 0, "the driver spawned perceptual")
        pid = int(out.stdout.split()[0])
        killed = time.monotonic()
        os.kill(pid, signal.SIGKILL)
        _, err = drv.communicate(timeout=10)
        check(drv.returncode == 3, f"driver exit {drv.returncode}: {err[-1000:]}")
        check(f"blue1/perceptual (pid {pid}) was killed by signal 9" in err, err[-1000:])
        check(time.monotonic() - killed < 2.0, "named well before the 5 s ack timeout")
    finally:
        if drv.poll() is None:
            drv.kill()
        drv.wait()


def bad_command_lines_are_clear_errors():
    for args, expected in [(["--robot", "green7"], "--robot: 'green7' is not a robot name"),
                           (["--bogus"], "unknown option '--bogus'"),
                           (["--lcm-url"], "option --lcm-url needs a value"),
                           (["--model", "ERS-9"], "robot model 'ERS-9'"),
                           (["--replay", "/nonexistent.lcm"], "--replay /nonexistent.lcm: no such log file")]:
        for program in ("perceptual", "engine"):
            proc = run([binary(program), *args], timeout=10)
            check(proc.returncode == 2, f"{program} {args}: exit {proc.returncode}")
            check(expected in proc.stderr, f"{program} {args}: {proc.stderr!r}")
    proc = run([binary("lockstep-driver"), "--ticks", "many"], timeout=10)
    check(proc.returncode == 2 and "--ticks: expected a whole number, got 'many'" in proc.stderr, proc.stderr)
    for program in ("perceptual", "engine", "lockstep-driver", "log-compare"):
        proc = run([binary(program), "--help"], timeout=10)
        check(proc.returncode == 0 and "Usage:" in proc.stdout, f"{program} --help")
    for args, expected in [(["--walk-in", "0.1,0,0"], "--walk-in wants F,L,T,S"),
                           (["--walk-in", "0,0,0.3,2", "--spawned", "x.yaml"], "not with --spawned")]:
        proc = run([binary("itinerary-tuner"), *args], timeout=10)
        check(proc.returncode == 2 and expected in proc.stderr, f"itinerary-tuner {args}: {proc.stderr!r}")
    for program in ("uchile-match", "uchilsim-learn", "colour-trainer", "field-picture",
                    "localization-picture", "vision-picture", "render-demo", "walk-probe", "itinerary-tuner"):
        proc = run([binary(program), "--help"], timeout=10)
        check(proc.returncode == 0 and "usage" in proc.stdout.lower(), f"{program} --help: exit {proc.returncode}")


def config_errors_name_the_file_and_the_key():
    with tempfile.TemporaryDirectory() as config:
        robot_dir = os.path.join(config, "robots", "blue1")
        os.makedirs(robot_dir)
        os.makedirs(os.path.join(config, "defaults"))
        for folder in ("gaits", "motions"):
            shutil.copytree(os.path.join(ROOT, "config", folder), os.path.join(config, folder))
        bad = os.path.join(robot_dir, "motion_engine.yaml")
        with open(bad, "w") as f:
            f.write("fall_time: 0.3\nfal_angle: 1\n")
        proc = run([binary("engine"), "--config", config, "--lcm-url", lcm_url("failure-config")], timeout=10)
        check(proc.returncode == 2, f"exit {proc.returncode}")
        check(f"{bad}: fal_angle: unknown key" in proc.stderr, proc.stderr)
        with open(bad, "w") as f:
            f.write("head_gains: {p: left}\n")
        proc = run([binary("engine"), "--config", config, "--lcm-url", lcm_url("failure-config")], timeout=10)
        check(proc.returncode == 2 and f"{bad}: head_gains.p: expected a number, got 'left'" in proc.stderr,
              proc.stderr)
        # A broken gait file is named with its key.
        os.remove(bad)
        gait = os.path.join(config, "gaits", "ers7.yaml")
        with open(gait) as f:
            text = f.read()
        with open(gait, "w") as f:
            f.write(text.replace("air_points: 6", "air_points: six"))
        proc = run([binary("engine"), "--config", config, "--lcm-url", lcm_url("failure-config")], timeout=10)
        check(proc.returncode == 2 and f"{gait}: air_points: expected" in proc.stderr, proc.stderr)


def model_errors_name_the_file_and_the_field():
    with tempfile.TemporaryDirectory() as tmp:
        source = open(os.path.join(ROOT, "models", "ers7", "interface.yaml")).read()
        bad = os.path.join(tmp, "interface.yaml")
        with open(bad, "w") as f:
            f.write(source.replace("width_px: 208", "width_px: -208"))
        proc = run([binary("perceptual"), "--model", bad, "--lcm-url", lcm_url("failure-model")], timeout=10)
        check(proc.returncode == 2 and f"{bad}: camera.width_px" in proc.stderr, proc.stderr)


if __name__ == "__main__":
    main([killing_a_process_makes_the_driver_name_it_and_exit_non_zero_within_2_s,
          a_robot_process_exits_when_the_clock_goes_silent,
          a_spawned_process_that_dies_is_named_at_once,
          bad_command_lines_are_clear_errors,
          config_errors_name_the_file_and_the_key,
          model_errors_name_the_file_and_the_field])
