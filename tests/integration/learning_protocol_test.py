"""The learning interface over TCP (docs/learning-protocol.md): every request type,
errors for malformed, oversized and out-of-range requests while the server keeps
serving, camera trials (frames, digests, the camera model as a parameter),
concurrent clients each with an instance of its own (and a refusal past the
limit), and a client killed mid-trial leaving nothing behind."""
import json
import os
import socket
import subprocess
import sys
import time

from harness import binary, check, main, ROOT

sys.path.insert(0, os.path.join(ROOT, "tools", "learning"))
import uchilsim_learn as L  # noqa: E402

os.environ.setdefault("UCHILSIM_LEARN", binary("uchilsim-learn"))


def server(max_clients=2):
    return L.LocalServer(max_clients=max_clients, binary=binary("uchilsim-learn"))


def session_processes(server_pid):
    """The server's child processes (one per session)."""
    out = subprocess.run(["pgrep", "-P", str(server_pid)], capture_output=True, text=True).stdout
    return [int(p) for p in out.split()]


def raw_line(sock_file, sock, data):
    sock.sendall(data)
    return json.loads(sock_file.readline())


def every_request_type_is_answered():
    with server() as s:
        check(s.host == "127.0.0.1", f"binds loopback by default, got {s.host}")
        c = s.client()
        check(c.hello["protocol"] == 2 and c.hello["model"] == "ERS-7", c.hello)
        params = c.request("get_params")
        for key in ("physics", "robot", "gait", "kick", "placement", "camera", "camera_optics"):
            check(key in params, f"get_params has {key}")
        check(params["gait"]["locus_length"] > 0 and len(params["gait"]["front"]["operation_point"]) == 3,
              "the gait's 20 parameters, as the gait file has them")
        c.request("set_params", physics={"friction": {"paw_carpet": 0.9}, "servos": {"leg_knee": {"max_torque": 3.0}}},
                  robot={"mass_scale": 1.05}, gait={"ground_speed": 0.5}, kick_name="kick_left_side")
        after = c.request("get_params")
        check(after["physics"]["friction"]["paw_carpet"] == 0.9 and after["robot"]["mass_scale"] == 1.05
              and after["gait"]["ground_speed"] == 0.5 and after["kick"]["name"] == "kick_left_side", after)
        c.request("set_params", kick={"keyframes": after["kick"]["keyframes"]})
        c.request("reset_params")
        check(c.request("get_params", which=["gait"])["gait"]["ground_speed"] == params["gait"]["ground_speed"],
              "reset_params brings back the shipped parameters")
        c.request("save_placement", name="centre_facing_left", placement={"x": 0.5, "y": 0.2, "yaw": 1.57})
        r = c.request("reset", placement="centre_facing_left")
        check(r["placement"]["x"] == 0.5, r)
        walk = c.request("trial", kind="walk", seconds=1.0, command=[0.3, 0, 0], seed=4)["measures"]
        for key in ("distance", "forward_speed", "heading_drift", "fell", "fell_at", "energy", "final_pose"):
            check(key in walk, f"walk measures have {key}")
        check(abs(walk["final_pose"][0] - 0.5) < 0.6 and abs(walk["final_pose"][2] - 1.57) < 0.4,
              f"the trial started at the placement: {walk['final_pose']}")
        c.request("reset", placement={"x": 0, "y": 0, "yaw": 0})
        kick = c.request("trial", kind="kick", seed=2, timeout=4)["measures"]
        check(kick["ball_distance"] > 0.2, f"the shipped kick moves the ball: {kick}")
        status = c.request("status")
        check(status["trials_run"] == 2 and status["sessions"] == 1, status)
        bye = c.request("bye")
        check(bye["ok"] and c.file.readline() == b"", "bye closes the connection")


def bad_requests_get_errors_naming_the_field_and_the_server_keeps_serving():
    with server() as s:
        sock = socket.create_connection((s.host, s.port), timeout=60)
        f = sock.makefile("rb")
        cases = [
            (b"this is not json\n", "malformed", "request"),
            (b'{"op": "trial", "seconds": -3}\n', "out_of_range", "seconds"),
            (b'{"op": "trial", "seed": "x"}\n', "malformed", "seed"),
            (b'{"op": "set_params", "physics": {"contact": {"stiffness": -1}}}\n', "out_of_range",
             "physics.contact.stiffness"),
            (b'{"op": "set_params", "gait": {"air_fraction": 0.9}}\n', "out_of_range", "gait.air_fraction"),
            (b'{"op": "set_params", "kick": {"keyframes": [[10, 999]]}}\n', "malformed", "kick.keyframes[0]"),
            (b'{"op": "teleport"}\n', "unknown_op", "op"),
            (b'{"op": "hello", "version": 7}\n', "unsupported", "version"),
            (b'{"op": "set_params", "camera": {"noise": {"sigma": 5}}}\n', "out_of_range", "camera.noise.sigma"),
            (b'{"op": "set_params", "camera": {"blurr": {}}}\n', "malformed", "camera.blurr"),
            (b'{"op": "trial", "kind": "kick", "cameras": 1}\n', "malformed", "cameras"),
            (b'{"op": "trial", "kind": "walk", "command": [0, 0, 1000]}\n', "out_of_range", "command[2]"),
            (b"{" + b" " * 200000 + b"}\n", "too_large", "request"),
        ]
        for data, code, field in cases:
            reply = json.loads(f.readline()) if sock.sendall(data) is None else None
            check(not reply["ok"] and reply["error"]["code"] == code and reply["error"]["field"] == field,
                  f"{data[:60]!r}: expected {code} on {field}, got {reply}")
        reply = raw_line(f, sock, b'{"op": "hello", "id": "still-here"}\n')
        check(reply["ok"] and reply["id"] == "still-here", "the same connection still serves")
        c = s.client()
        check(c.request("status")["ok"], "and so does a new one")


def camera_trials_render_frames_that_follow_the_seed_and_the_camera_model():
    with server() as s:
        c = s.client()
        check(c.request("hello", version=1)["protocol"] == 2, "a protocol-1 client is still served")
        period = c.request("get_params", which=["camera_optics"])["camera_optics"]["period_ticks"]
        trial = {"seconds": 0.5, "settle": 0, "command": [0.25, 0, 0], "seed": 3}
        measures, cams = c.camera_trial(**trial)
        check(cams["frames"] == (62 + 62) // period, f"a frame every {period} motion frames: {cams}")
        check(10 < cams["mean_luminance"] < 245 and cams["render_time"] > 0, cams)
        headless = c.request("trial", **trial)
        check("cameras" not in headless and headless["measures"]["distance"] == measures["distance"],
              "headless by default, and the cameras do not change the walk")
        check(c.camera_trial(**trial)[1]["digest"] == cams["digest"], "same seed, same digest")
        c.request("set_params", camera={"noise": {"sigma": 0.03}})
        check(c.request("get_params", which=["camera"])["camera"]["noise"]["sigma"] == 0.03, "the camera model is set")
        changed = c.camera_trial(**trial)[1]["digest"]
        check(changed != cams["digest"], "a changed camera model changes the digest")
        bad = c.request("set_params", check=False, camera={"blur": {"radius_px": 50}})
        check(not bad["ok"] and bad["error"]["field"] == "camera.blur.radius_px", bad)
        check(c.camera_trial(**trial)[1]["digest"] == changed, "a refused set_params commits nothing")
        c.request("reset_params")
        check(c.camera_trial(**trial)[1]["digest"] == cams["digest"], "reset_params restores the camera model")


def concurrent_clients_each_have_their_own_instance_and_one_more_is_refused():
    with server(max_clients=2) as s:
        a, b = s.client(), s.client()
        a.request("set_params", physics={"friction": {"paw_carpet": 0.5}})
        check(b.request("get_params", which=["physics"])["physics"]["friction"]["paw_carpet"] == 1.0,
              "b's instance does not see a's parameters")
        sock = socket.create_connection((s.host, s.port), timeout=30)
        refusal = json.loads(sock.makefile("rb").readline())
        check(not refusal["ok"] and refusal["error"]["code"] == "busy", f"a third client is refused: {refusal}")
        # Both trials at once, each with the result it gives alone.
        job = {"trial": {"kind": "walk", "seconds": 2, "command": [0.3, 0, 0], "seed": 9}}
        alone = b.run_job(job)["measures"]["distance"]
        pool = L.ThreadPoolExecutor(2)
        ra, rb = pool.map(lambda c: c.run_job(job), [a, b])
        check(ra["measures"]["distance"] == alone == rb["measures"]["distance"],
              f"concurrent trials match the lone one: {ra['measures']['distance']} {rb['measures']['distance']} {alone}")
        a.close()
        time.sleep(0.5)
        c = s.client()  # a's place is free again
        check(c.request("status")["sessions"] == 2, "two sessions: b and c")


def a_client_killed_mid_trial_leaves_nothing_behind():
    with server(max_clients=2) as s:
        script = ("import sys; sys.path.insert(0, %r); import uchilsim_learn as L; c = L.Client('127.0.0.1', %d); "
                  "print('started', flush=True); c.request('trial', kind='walk', seconds=500, command=[0.3, 0, 0])"
                  % (os.path.join(ROOT, "tools", "learning"), s.port))
        victim = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True)
        check(victim.stdout.readline().strip() == "started", "the victim connected")
        time.sleep(1.0)  # mid-trial: 500 s of simulation take far longer than this
        check(len(session_processes(s.proc.pid)) == 1, "its session runs")
        victim.kill()
        victim.wait()
        deadline = time.monotonic() + 5
        while session_processes(s.proc.pid) and time.monotonic() < deadline:
            time.sleep(0.1)
        check(not session_processes(s.proc.pid), "its session process is gone")
        c = s.client()
        status = c.request("status")
        check(status["sessions"] == 1 and status["sessions_served"] == 2, status)
        check(c.request("trial", seconds=0.5, command=[0.2, 0, 0])["ok"], "the server still runs trials")


if __name__ == "__main__":
    main([every_request_type_is_answered,
          bad_requests_get_errors_naming_the_field_and_the_server_keeps_serving,
          camera_trials_render_frames_that_follow_the_seed_and_the_camera_model,
          concurrent_clients_each_have_their_own_instance_and_one_more_is_refused,
          a_client_killed_mid_trial_leaves_nothing_behind])
