"""Reading and writing LCM log files with the standard library only (the event
format of lcm-logger: sync word 0xEDA1DA01, event number, timestamp [us],
channel length, data length, channel, data; all big-endian)."""
import math
import struct

SYNC = 0xEDA1DA01
HEADER = struct.Struct(">IqqII")


def read_events(path):
    """Yields (event number, timestamp, channel, data) of every event."""
    with open(path, "rb") as f:
        blob = f.read()
    at = 0
    while at + HEADER.size <= len(blob):
        sync, number, timestamp, channel_len, data_len = HEADER.unpack_from(blob, at)
        if sync != SYNC:
            raise ValueError(f"{path}: bad sync word at byte {at}")
        at += HEADER.size
        channel = blob[at:at + channel_len].decode()
        at += channel_len
        data = blob[at:at + data_len]
        at += data_len
        yield number, timestamp, channel, data


def write_events(path, events):
    """Writes (timestamp, channel, data) events, numbered from 0."""
    with open(path, "wb") as f:
        for number, (timestamp, channel, data) in enumerate(events):
            name = channel.encode()
            f.write(HEADER.pack(SYNC, number, timestamp, len(name), len(data)))
            f.write(name)
            f.write(data)


def percept_object_counts(data):
    """num_objects of an encoded vision_percepts_t (after the 8-byte fingerprint:
    utime, frame_index, five floats, then int16 num_objects)."""
    return struct.unpack_from(">h", data, 8 + 8 + 8 + 5 * 4)[0]


def ground_truth(data):
    """(utime, {body: (x, y, yaw)}) of an encoded ground_truth_t (platform/msgs/ground_truth_t.lcm,
    decoded by hand after the 8-byte fingerprint), in the field frame F."""
    utime, count = struct.unpack_from(">qh", data, 8)
    at, poses = 18, {}
    for _ in range(count):
        (name_len,) = struct.unpack_from(">i", data, at)
        name = data[at + 4:at + 4 + name_len - 1].decode()
        at += 4 + name_len
        v = struct.unpack_from(">13d", data, at)
        at += 13 * 8
        w, qx, qy, qz = v[3:7]
        poses[name] = (v[0], v[1], math.atan2(2 * (w * qz + qx * qy), 1 - 2 * (qy * qy + qz * qz)))
    return utime, poses


def strategy_status(data):
    """strategy_status_t (platform/msgs/strategy_status_t.lcm), decoded by hand after the fingerprint;
    the pose and destination in the team's frame W."""
    utime, role, state, behaviour, activity, x, y, theta, has_destination, dx, dy, kicks = struct.unpack_from(
        ">q4b3db2dh", data, 8)
    return {"t": utime * 1e-6, "role": role, "state": state, "behaviour": behaviour, "activity": activity,
            "x": x, "y": y, "theta": theta, "has_destination": bool(has_destination), "destination": (dx, dy),
            "kicks": kicks}


def game_state(data):
    """The leading fields of game_state_t (platform/msgs/game_state_t.lcm) after the fingerprint:
    utime, phase, half, seconds_remaining, kickoff_team, score[2], blue_goal_color."""
    utime, phase, half, seconds, kickoff, blue, red, blue_goal_color = struct.unpack_from(">qbbibhhb", data, 8)
    return {"t": utime * 1e-6, "phase": phase, "half": half, "seconds_remaining": seconds,
            "kickoff_team": kickoff, "score": (blue, red), "blue_goal_color": blue_goal_color}
