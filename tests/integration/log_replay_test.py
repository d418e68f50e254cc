"""The stock lcm-logger records a lockstep run; the recording replayed into a
fresh perceptual process (through LCM's file:// provider with --replay, and
through the stock lcm-logplayer) gives byte-identical outputs."""
import collections
import os
import signal
import sys
import tempfile
import time

from harness import Failure, binary, check, driver, lcm_url, main, run, start

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "vision"))
import lcm_log  # noqa: E402

OUTPUTS = "blue1/(percepts|localization)"
INPUTS = "^(blue1/(camera|odometry|tick)|clock)$"
FRAMES = 72  # camera frames in 300 ticks


def _record(tmp):
    """A recording with every camera frame and every output of the run. The stock logger on a
    loaded machine may miss a datagram; the recording, not the replay, is then done again."""
    url = lcm_url("replay-record")
    log = os.path.join(tmp, "run.lcm")
    for _ in range(3):
        logger = start(["lcm-logger", "-q", "-f", f"--lcm-url={url}", log])
        time.sleep(0.5)
        # Paced to the wall clock so that the logger, a third process on two cores, keeps up.
        proc, s = driver(url, "--ticks", "300", "--paced")
        check(proc.returncode == 0 and s["clean"], f"recorded run failed: {proc.stderr[-1000:]}")
        time.sleep(0.5)
        logger.send_signal(signal.SIGINT)
        logger.wait(timeout=10)
        counts = collections.Counter(channel for _, _, channel, _ in lcm_log.read_events(log))
        if all(counts[c] == FRAMES for c in ("blue1/camera", "blue1/percepts", "blue1/localization")):
            return log
        print(f"    the logger missed messages ({dict(counts)}); recording again", flush=True)
    raise Failure("three recordings in a row missed messages")


def _same(a, b):
    proc = run([binary("log-compare"), "--channels", OUTPUTS, a, b])
    check(proc.returncode == 0, f"outputs differ:\n{proc.stdout}{proc.stderr}")
    check(f"blue1/percepts: {FRAMES} vs {FRAMES} messages, identical" in proc.stdout, proc.stdout)


def a_replayed_log_reproduces_the_perceptual_outputs_byte_for_byte():
    with tempfile.TemporaryDirectory() as tmp:
        log = _record(tmp)
        # Through the log-replay backend (LCM's file:// provider), outputs to a log file.
        out = os.path.join(tmp, "replay.lcm")
        proc = run([binary("perceptual"), "--replay", log, "--output-url", f"file://{out}?mode=w"])
        check(proc.returncode == 0 and f"end of run after {FRAMES} ticks" in proc.stderr, proc.stderr)
        _same(log, out)

        # Through the stock lcm-logplayer into a live process on a fresh bus, recorded by lcm-logger.
        url = lcm_url("replay-logplayer")
        perceptual = start([binary("perceptual"), "--lcm-url", url])
        recorded = os.path.join(tmp, "logplayer.lcm")
        logger = start(["lcm-logger", "-q", "-f", f"--lcm-url={url}", "-c", OUTPUTS, recorded])
        time.sleep(0.5)
        player = run(["lcm-logplayer", f"--lcm-url={url}", f"--regexp={INPUTS}", log], timeout=60)
        check(player.returncode == 0, f"lcm-logplayer: {player.stderr}")
        _, err = perceptual.communicate(timeout=20)  # exits at the recorded end of run
        check(perceptual.returncode == 0, f"perceptual exit {perceptual.returncode}: {err[-1000:]}")
        time.sleep(0.3)
        logger.send_signal(signal.SIGINT)
        logger.wait(timeout=10)
        _same(log, recorded)


def a_truncated_or_garbage_log_is_handled_cleanly():
    with tempfile.TemporaryDirectory() as tmp:
        log = _record(tmp)
        cut = os.path.join(tmp, "cut.lcm")
        with open(log, "rb") as src, open(cut, "wb") as dst:
            data = src.read()
            dst.write(data[: len(data) // 2 + 17])  # ends inside an event
        out = os.path.join(tmp, "out.lcm")
        proc = run([binary("perceptual"), "--replay", cut, "--output-url", f"file://{out}?mode=w"], timeout=30)
        check(proc.returncode == 0, f"exit {proc.returncode}: {proc.stderr[-1000:]}")
        garbage = os.path.join(tmp, "garbage.lcm")
        with open(garbage, "wb") as f:
            f.write(os.urandom(4096))
        proc = run([binary("perceptual"), "--replay", garbage, "--output-url", f"file://{out}?mode=w"], timeout=30)
        check(proc.returncode == 2 and f"{garbage}?speed=0': LCM could not open it (not an LCM log" in proc.stderr,
              proc.stderr)


if __name__ == "__main__":
    main([a_replayed_log_reproduces_the_perceptual_outputs_byte_for_byte,
          a_truncated_or_garbage_log_is_handled_cleanly])
