"""Client of UCHILSIM's learning interface (docs/learning-protocol.md) and the
parallel evaluators the learning tools share.

- Client: one TCP connection, one simulator instance on the server side.
- LocalServer: starts build/default/bin/uchilsim-learn on a free loopback port.
- LocalPool: N clients of one local server, N trials at once (threads).
- RayPool: N Ray actors, each with a server and a client of its own (one
  simulator per Ray worker); local Ray by default, a cluster with
  ray_address (README.md: "Learning on a Ray cluster").

A job is a dict {"params": <set_params fields>, "trial": <trial fields>};
evaluating it resets the session's parameters, sets the job's and runs the
trial, so a job's result depends on the job alone. Results are the trial's
reply ("measures", ...) or {"error": {...}} when the server refused it.

Gait vectors: the 20 parameters of report §4 (motion/gait.h) as a vector
normalised to [0, 1] per parameter (GAIT_PARAMETERS gives each one's range),
and back to a gait file.
"""
import json
import math
import os
import socket
import subprocess
import threading
from concurrent.futures import ThreadPoolExecutor

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
PROTOCOL = 2  # cameras in walk trials and the camera model as a parameter (1 still served)


def default_binary():
    return os.environ.get("UCHILSIM_LEARN", os.path.join(os.environ.get("UCHILE_BIN", os.path.join(ROOT, "build/default/bin")), "uchilsim-learn"))


class ServerError(Exception):
    """An error reply: code, field, message."""

    def __init__(self, error):
        super().__init__(f"{error.get('code')}: {error.get('field')}: {error.get('message')}")
        self.error = error


class Client:
    """One connection to uchilsim-learn; request() sends one JSON line and reads one."""

    def __init__(self, host="127.0.0.1", port=0, timeout=600):
        self.sock = socket.create_connection((host, port), timeout=timeout)
        self.file = self.sock.makefile("rb")
        self.next_id = 1
        reply = self.request("hello", version=PROTOCOL)
        self.hello = reply

    def send_raw(self, data):
        self.sock.sendall(data)

    def read_reply(self):
        line = self.file.readline()
        if not line:
            raise ConnectionError("the server closed the connection")
        return json.loads(line)

    def request(self, op, check=True, **fields):
        message = {"op": op, "id": self.next_id, **fields}
        self.next_id += 1
        self.sock.sendall((json.dumps(message) + "\n").encode())
        reply = self.read_reply()
        if check and not reply.get("ok"):
            raise ServerError(reply.get("error", {}))
        return reply

    def run_job(self, job):
        """Fresh parameters, the job's, then its trial; the reply, or {"error": ...}."""
        try:
            self.request("reset_params")
            if job.get("params"):
                self.request("set_params", **job["params"])
            return self.request("trial", **job["trial"])
        except ServerError as e:
            return {"ok": False, "error": e.error}

    def camera_trial(self, **trial):
        """A walk trial with the robot's camera rendered: (measures, camera measures).

        The camera measures: frames, period_ticks, width_px, height_px, digest
        (hex, of every frame's YUV bytes), mean_luminance, render_time [s],
        render_time_per_frame [s]. The camera model is set with
        request("set_params", camera={...}) (config/defaults/camera_model.yaml's keys)."""
        reply = self.request("trial", **{"kind": "walk", **trial, "cameras": True})
        return reply["measures"], reply["cameras"]

    def close(self):
        try:
            self.request("bye", check=False)
        except OSError:
            pass
        self.sock.close()


class LocalServer:
    """uchilsim-learn on 127.0.0.1 and a free port, stopped by close()."""

    def __init__(self, max_clients=4, binary=None, root=None, extra=()):
        args = [binary or default_binary(), "--address", "127.0.0.1", "--port", "0",
                "--max-clients", str(max_clients)]
        if root:
            args += ["--root", root]
        self.proc = subprocess.Popen(args + list(extra), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        line = self.proc.stdout.readline()
        if not line.startswith("listening on "):
            self.proc.kill()
            raise RuntimeError(f"uchilsim-learn did not start: {line}{self.proc.stderr.read()}")
        self.host, port = line.split()[2].rsplit(":", 1)
        self.port = int(port)

    def client(self):
        return Client(self.host, self.port)

    def close(self):
        if self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


class LocalPool:
    """`workers` simulator instances of one local server, evaluated in parallel threads."""

    def __init__(self, workers=2, binary=None, root=None):
        self.workers = workers
        self.server = LocalServer(max_clients=workers, binary=binary, root=root)
        self.clients = [self.server.client() for _ in range(workers)]
        self.free = list(self.clients)
        self.lock = threading.Lock()
        self.executor = ThreadPoolExecutor(max_workers=workers)

    def _run(self, job):
        with self.lock:
            client = self.free.pop()
        try:
            return client.run_job(job)
        finally:
            with self.lock:
                self.free.append(client)

    def map(self, jobs):
        return list(self.executor.map(self._run, jobs))

    def close(self):
        self.executor.shutdown()
        for c in self.clients:
            c.close()
        self.server.close()


def init_ray(num_cpus, ray_address=None, binary=None):
    """Ray, once per process: a local instance with `num_cpus` CPUs (nothing outside this
    machine), or the cluster at `ray_address` ("auto", "ray://HOST:10001")."""
    # A loaded machine starts Ray slowly: more time than the default for its processes to come up.
    os.environ.setdefault("RAY_raylet_start_wait_time_s", "180")
    import ray

    if ray.is_initialized():
        return
    if ray_address:
        ray.init(address=ray_address, runtime_env={"py_modules": [os.path.join(HERE, "uchilsim_learn.py")]})
    else:
        # Its workers import this module and find the server through the environment.
        ray.init(num_cpus=num_cpus, include_dashboard=False, logging_level="ERROR", _node_ip_address="127.0.0.1",
                 runtime_env={"env_vars": {"PYTHONPATH": HERE, "UCHILSIM_LEARN": binary or default_binary()}})


class RayPool:
    """`workers` Ray actors, one simulator each. ray_address None: a local Ray
    instance started here (no cluster set-up); "auto" or "ray://HOST:10001": a cluster."""

    def __init__(self, workers=2, ray_address=None, binary=None, root=None):
        import ray

        self.ray = ray
        init_ray(workers, ray_address, binary)

        @ray.remote(num_cpus=1)
        class SimulatorActor:
            def __init__(self, binary, root):
                self.server = LocalServer(max_clients=1, binary=binary, root=root)
                self.client = self.server.client()

            def run_job(self, job):
                return self.client.run_job(job)

            def stop(self):
                self.client.close()
                self.server.close()

        self.workers = workers
        # The server's path as the driver sees it: every node has the tree at the same path.
        self.actors = [SimulatorActor.remote(binary or default_binary(), root) for _ in range(workers)]
        ray.get([a.run_job.remote({"trial": {"kind": "walk", "seconds": 0.008}}) for a in self.actors])

    def map(self, jobs):
        # Each actor takes the next job as soon as it is done with one.
        results = [None] * len(jobs)
        pending = {}
        queue = list(enumerate(jobs))
        for actor in self.actors:
            if queue:
                i, job = queue.pop(0)
                pending[actor.run_job.remote(job)] = (i, actor)
        while pending:
            done, _ = self.ray.wait(list(pending), num_returns=1)
            i, actor = pending.pop(done[0])
            results[i] = self.ray.get(done[0])
            if queue:
                j, job = queue.pop(0)
                pending[actor.run_job.remote(job)] = (j, actor)
        return results

    def close(self):
        self.ray.get([a.stop.remote() for a in self.actors])
        for a in self.actors:
            self.ray.kill(a)


def make_pool(backend="local", workers=2, ray_address=None, binary=None, root=None):
    if backend == "ray":
        return RayPool(workers, ray_address=ray_address, binary=binary, root=root)
    if backend == "local":
        return LocalPool(workers, binary=binary, root=root)
    raise ValueError(f"--backend: local or ray, got {backend!r}")


# ---- the 20 gait parameters (report §4, motion/gait.h) ----

# (path in the gait file, low, high); operation points are [x, y, z] lists.
GAIT_PARAMETERS = [
    (("locus_length",), 0.03, 0.18),
    (("front", "lift_height"), 0.0, 0.05),
    (("front", "air_height"), 0.0, 0.05),
    (("front", "descend_height"), 0.0, 0.05),
    (("rear", "lift_height"), 0.0, 0.05),
    (("rear", "air_height"), 0.0, 0.05),
    (("rear", "descend_height"), 0.0, 0.05),
    (("shape_factor",), 0.0, 1.0),
    (("lift_factor",), 0.0, 1.0),
    (("front", "operation_point", 0), 0.03, 0.12),
    (("front", "operation_point", 1), 0.06, 0.12),
    (("front", "operation_point", 2), -0.135, -0.085),
    (("rear", "operation_point", 0), -0.13, -0.05),
    (("rear", "operation_point", 1), 0.06, 0.12),
    (("rear", "operation_point", 2), -0.135, -0.085),
    (("skew_multiplier",), 0.5, 3.0),
    (("ground_speed",), 0.2, 1.4),
    (("air_fraction",), 0.1, 0.5),
    (("lift_time",), 0.005, 0.05),
    (("air_points",), 2, 12),
]
GAIT_NAMES = [".".join(str(p) for p in path) for path, _, _ in GAIT_PARAMETERS]


def _get(tree, path):
    for key in path:
        tree = tree[key]
    return tree


def _set(tree, path, value):
    for key in path[:-1]:
        tree = tree[key]
    tree[path[-1]] = value


def gait_to_vector(gait):
    """The 20 parameters of a gait tree, each scaled to [0, 1] of its range."""
    return [min(1.0, max(0.0, (_get(gait, p) - lo) / (hi - lo))) for p, lo, hi in GAIT_PARAMETERS]


def vector_to_gait(vector, base):
    """A copy of `base` (a gait tree) with the 20 parameters of `vector` (clipped to [0, 1])."""
    gait = json.loads(json.dumps(base))
    for x, (path, lo, hi) in zip(vector, GAIT_PARAMETERS):
        value = lo + min(1.0, max(0.0, float(x))) * (hi - lo)
        _set(gait, path, int(round(value)) if path == ("air_points",) else round(value, 5))
    # lift_time must stay under half the air time (motion/gait.cc): kept below 45 % of it.
    period = gait["locus_length"] / gait["ground_speed"] / (1 - gait["air_fraction"])
    air_time = gait["air_fraction"] * period
    gait["lift_time"] = round(min(gait["lift_time"], 0.45 * air_time), 5)
    return gait


def gait_file_text(gait, header):
    """A gait file (config/gaits/*.yaml format) for a gait tree."""
    def number(v):
        return str(int(v)) if isinstance(v, int) else repr(round(float(v), 5))

    def triple(v):
        return "[" + ", ".join(number(x) for x in v) + "]"

    lines = ["# " + line for line in header.splitlines()]
    lines.append(f"name: {gait['name']}")
    for key in ("locus_length", "shape_factor", "lift_factor"):
        lines.append(f"{key}: {number(gait[key])}")
    for end in ("front", "rear"):
        lines.append(f"{end}:")
        for key in ("lift_height", "air_height", "descend_height"):
            lines.append(f"  {key}: {number(gait[end][key])}")
        lines.append(f"  operation_point: {triple(gait[end]['operation_point'])}")
    for key in ("skew_multiplier", "ground_speed", "air_fraction", "lift_time", "air_points"):
        lines.append(f"{key}: {number(gait[key])}")
    c = gait.get("calibration", {})
    if c:
        lines.append("calibration:")
        for key in ("gain", "drift", "offset"):
            if key in c:
                lines.append(f"  {key}: {triple(c[key])}")
    for block in ("max_speed", "max_acceleration"):
        if block in gait:
            b = gait[block]
            lines.append(f"{block}: {{forward: {number(b['forward'])}, left: {number(b['left'])}, turn: {number(b['turn'])}}}")
    if "gains" in gait:
        g = gait["gains"]
        lines.append(f"gains: {{p: {number(g['p'])}, i: {number(g['i'])}, d: {number(g['d'])}}}")
    return "\n".join(lines) + "\n"


def full_stroke(gait):
    """The gait with its speed limit lifted so a forward command walks the locus's full stroke."""
    gait = json.loads(json.dumps(gait))
    gait["max_speed"]["forward"] = 10.0
    return gait


def walk_fitness(measures, seconds, drift_bound=0.05):
    """To minimise: minus the forward speed [m/s], plus penalties for a fall (more the earlier),
    for turning faster than `drift_bound` [rad/s] and for sideways drift beyond 0.05 m/s."""
    if measures is None:
        return 2.0
    f = -measures["forward_speed"]
    if measures["fell"]:
        f = 1.0 + max(0.0, 1.0 - measures["measured_time"] / seconds)
    f += 2.0 * max(0.0, abs(measures["turn_speed"]) - drift_bound)
    f += 2.0 * max(0.0, abs(measures["left_speed"]) - 0.05)
    return f


def is_stable(measures, drift_bound=0.05):
    return (measures is not None and not measures["fell"] and abs(measures["turn_speed"]) <= drift_bound
            and abs(measures["left_speed"]) <= 0.05)


def finite(x):
    return x is not None and math.isfinite(x)
