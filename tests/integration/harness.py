"""Shared helpers for the integration tests: paths, one LCM URL per test, processes.

Every test runs inside tools/netns-run (ctest starts it so), on a multicast
port of its own, so tests never cross-talk and nothing leaves the machine.
"""
import json
import os
import subprocess
import sys
import tempfile
import time
import zlib

BIN = os.environ.get("UCHILE_BIN", "")
ROOT = os.environ.get("UCHILE_ROOT", os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))


def lcm_url(test_name):
    """A bus of the test's own: a port derived from its name."""
    port = 20000 + zlib.crc32(test_name.encode()) % 20000
    return f"udpm://239.255.76.67:{port}?ttl=0&recv_buf_size=2097152"


def binary(name):
    return os.path.join(BIN, name)


def start(args, **kwargs):
    return subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **kwargs)


def run(args, timeout=120, **kwargs):
    return subprocess.run(args, capture_output=True, text=True, timeout=timeout, **kwargs)


def driver(url, *extra, timeout=120):
    """Runs lockstep-driver --spawn; returns (completed process, summary dict or None)."""
    with tempfile.TemporaryDirectory() as tmp:
        summary_file = os.path.join(tmp, "summary.json")
        proc = run([binary("lockstep-driver"), "--spawn", "--lcm-url", url, "--json", summary_file, *extra],
                   timeout=timeout)
        summary = None
        if os.path.exists(summary_file):
            with open(summary_file) as f:
                summary = json.load(f)
        return proc, summary


class Failure(Exception):
    pass


def check(condition, message):
    if not condition:
        raise Failure(message)


def main(tests):
    """Runs each test function; prints a closing 'N passed, N failed' line."""
    passed = failed = 0
    for test in tests:
        started = time.monotonic()
        try:
            test()
            passed += 1
            print(f"[ OK ] {test.__name__} ({time.monotonic() - started:.2f} s)", flush=True)
        except Exception as error:  # report every failure, keep going
            failed += 1
            print(f"[FAIL] {test.__name__}: {error}", flush=True)
    print(f"{passed} passed, {failed} failed", flush=True)
    sys.exit(1 if failed else 0)
