#!/usr/bin/env python3
"""Recomputes the <inertial> of every link of a URDF from its collision primitives.

UCHILSIM models each rigid body with a uniform mass distribution (UChile1 2005 technical report,
section 6.2). This tool takes each link's <mass> as given and spreads it uniformly over the link's
collision primitives (box, sphere, cylinder; mass split by volume, overlaps counted twice), then
writes the centre of mass as the inertial <origin xyz> (rpy 0: the tensor is in link axes) and the
tensor about it as <inertia>.

    tools/urdf_inertials/urdf_inertials.py models/ers7/ers7.urdf           # print the blocks
    tools/urdf_inertials/urdf_inertials.py --write models/ers7/ers7.urdf   # rewrite them in place

--write edits only the <origin .../> and <inertia .../> elements inside each <inertial>, so the
comments and layout of the file stay as they are. Links without <inertial>, or without collisions,
are left alone. The unit test uchilsim/model/test/model_files_test.cc checks that the committed
URDFs agree with this computation within 1 %. Standard library only.
"""

import argparse
import math
import re
import sys
import xml.etree.ElementTree as ET
import os

# The URDF rpy convention is written once, in the mesh generator.
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "mesh_generator"))
from generate_meshes import rpy_matrix  # noqa: E402


def numbers(text, count, default):
    if text is None:
        return list(default)
    values = [float(v) for v in text.split()]
    if len(values) != count:
        raise ValueError(f"expected {count} numbers, got '{text}'")
    return values


def primitive(geometry):
    """(volume, inertia tensor per unit mass about the primitive's centre, in its own axes)."""
    box = geometry.find("box")
    sphere = geometry.find("sphere")
    cylinder = geometry.find("cylinder")
    if box is not None:
        a, b, c = numbers(box.get("size"), 3, None)
        return a * b * c, [(b * b + c * c) / 12, (a * a + c * c) / 12, (a * a + b * b) / 12]
    if sphere is not None:
        r = float(sphere.get("radius"))
        return 4.0 / 3.0 * math.pi * r ** 3, [0.4 * r * r] * 3
    if cylinder is not None:
        r, length = float(cylinder.get("radius")), float(cylinder.get("length"))
        side = (3 * r * r + length * length) / 12
        return math.pi * r * r * length, [side, side, 0.5 * r * r]
    raise ValueError("only box, sphere and cylinder collisions carry mass")


def uniform_inertial(mass, collisions):
    """Centre of mass and 3x3 inertia about it, in link axes, for `mass` spread over `collisions`."""
    parts = []
    for collision in collisions:
        origin = collision.find("origin")
        xyz = numbers(origin.get("xyz") if origin is not None else None, 3, (0, 0, 0))
        rpy = numbers(origin.get("rpy") if origin is not None else None, 3, (0, 0, 0))
        volume, unit = primitive(collision.find("geometry"))
        parts.append((xyz, rpy_matrix(*rpy), volume, unit))
    total_volume = sum(p[2] for p in parts)
    com = [sum(p[0][k] * p[2] for p in parts) / total_volume for k in range(3)]
    inertia = [[0.0] * 3 for _ in range(3)]
    for xyz, rot, volume, unit in parts:
        m = mass * volume / total_volume
        d = [xyz[k] - com[k] for k in range(3)]
        dd = sum(v * v for v in d)
        for i in range(3):
            for j in range(3):
                # R diag(unit) R^T, then the parallel-axis term.
                value = sum(rot[i][k] * unit[k] * rot[j][k] for k in range(3)) * m
                value += m * ((dd if i == j else 0.0) - d[i] * d[j])
                inertia[i][j] += value
    return com, inertia


def fmt(value):
    if abs(value) < 1e-15:
        return "0"
    return f"{value:.6g}"


def blocks(urdf_text):
    """Yields (link name, inertial origin element text, inertia element text) per massive link."""
    root = ET.fromstring(urdf_text)
    for link in root.findall("link"):
        inertial = link.find("inertial")
        collisions = link.findall("collision")
        if inertial is None or not collisions:
            continue
        mass = float(inertial.find("mass").get("value"))
        com, inertia = uniform_inertial(mass, collisions)
        origin = f'<origin xyz="{fmt(com[0])} {fmt(com[1])} {fmt(com[2])}" rpy="0 0 0"/>'
        tensor = (f'<inertia ixx="{fmt(inertia[0][0])}" ixy="{fmt(inertia[0][1])}" '
                  f'ixz="{fmt(inertia[0][2])}" iyy="{fmt(inertia[1][1])}" '
                  f'iyz="{fmt(inertia[1][2])}" izz="{fmt(inertia[2][2])}"/>')
        yield link.get("name"), origin, tensor


def rewrite(urdf_text):
    out = urdf_text
    for name, origin, tensor in blocks(urdf_text):
        link = re.search(r'<link\s+name="' + re.escape(name) + r'"\s*>.*?</link>', out, re.S)
        inertial = re.search(r"<inertial>.*?</inertial>", link.group(0), re.S)
        body = inertial.group(0)
        if re.search(r"<origin[^>]*/>", body):
            body = re.sub(r"<origin[^>]*/>", origin, body, count=1)
        else:
            body = body.replace("<inertial>", "<inertial>\n        " + origin, 1)
        body = re.sub(r"<inertia\s[^>]*/>", tensor, body, count=1)
        start = link.start() + inertial.start()
        end = link.start() + inertial.end()
        out = out[:start] + body + out[end:]
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("urdf", nargs="+")
    parser.add_argument("--write", action="store_true", help="rewrite the files in place")
    args = parser.parse_args()
    for path in args.urdf:
        with open(path, encoding="utf-8") as f:
            text = f.read()
        if args.write:
            new = rewrite(text)
            if new != text:
                with open(path, "w", encoding="utf-8") as f:
                    f.write(new)
                print(f"{path}: inertials rewritten")
            else:
                print(f"{path}: inertials already up to date")
        else:
            for name, origin, tensor in blocks(text):
                print(f"{name}:\n  {origin}\n  {tensor}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
