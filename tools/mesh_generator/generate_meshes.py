#!/usr/bin/env python3
"""Writes the visual meshes of the robot models, models/<model>/meshes/*.obj, from primitives.

The shapes come from the model's URDF, so the sizes have one source: every link's collision
primitives become a rounded box (box), a UV sphere (sphere) or a capped cylinder (cylinder), in
the link frame, in metres, written to meshes/<link>.obj. A few decorative parts that have no
collision (the face plate and the ears) are added from the EXTRAS table below, placed relative to
the head's collision box, as meshes/<link>_<part>.obj. Every mesh the URDF's visuals name must be
one this program writes, and the other way round; it fails otherwise.

OBJ as written: a comment header, one `o` object, `v` positions, `vn` normals (one per vertex,
same index), `f v//vn` triangles counter-clockwise seen from outside. No materials: the URDF's
<material> names (robot_body, robot_gray, robot_dark) carry the colours, and the renderer gives
robot_body the team jacket. Output is deterministic (fixed formatting, no timestamps), so

    tools/mesh_generator/generate_meshes.py            # rewrite models/*/meshes/
    tools/mesh_generator/generate_meshes.py --check    # generate into a temporary folder and
                                                       # compare byte for byte (the ctest test)

Standard library only.
"""

import argparse
import filecmp
import math
import os
import sys
import tempfile
import xml.etree.ElementTree as ET

MODELS = ("ers7", "ers210")
ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))

ROUNDING = 0.3        # rounded-box corner radius as a fraction of the box's smallest side
EDGE_SEGMENTS = 1     # segments along each rounded edge (a box has 6 (2K+1)^2 quads); 1 keeps a
                      # 208x160 camera cheap: a robot covers few pixels
SPHERE_STACKS, SPHERE_SLICES = 6, 12
CYLINDER_SEGMENTS = 12

# Decorative parts in the head link, relative to the head's collision box (centre c, size s):
# (part, shape, centre as c + fraction * s per axis (+ offset [m]), size or radii [m]).
# The face plate stays behind the camera: its front is at most 0.5 mm past the skull's front face,
# and both URDFs place the camera more than 1 mm ahead of that face.
EXTRAS = {
    "ers7": {
        "head": [
            ("face", "rounded_box", ((0.5, -0.0020), (0.0, 0.0), (0.0, -0.004)), (0.005, 0.052, 0.036)),
            ("ears", "ellipsoid", ((-0.15, 0.0), (0.5, 0.004), (0.3, 0.0)), (0.020, 0.004, 0.013)),
            ("ears", "ellipsoid", ((-0.15, 0.0), (-0.5, -0.004), (0.3, 0.0)), (0.020, 0.004, 0.013)),
        ],
    },
    "ers210": {
        "head": [
            ("face", "rounded_box", ((0.5, -0.0020), (0.0, 0.0), (0.0, -0.006)), (0.005, 0.046, 0.030)),
            ("ears", "ellipsoid", ((-0.2, 0.0), (0.45, 0.0), (0.5, 0.010)), (0.010, 0.005, 0.015)),
            ("ears", "ellipsoid", ((-0.2, 0.0), (-0.45, 0.0), (0.5, 0.010)), (0.010, 0.005, 0.015)),
        ],
    },
}


# ------------------------------------------------------------------ small vector helpers

def rpy_matrix(roll, pitch, yaw):
    """URDF rpy: R = Rz(yaw) * Ry(pitch) * Rx(roll)."""
    cr, sr = math.cos(roll), math.sin(roll)
    cp, sp = math.cos(pitch), math.sin(pitch)
    cy, sy = math.cos(yaw), math.sin(yaw)
    return [
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ]


def rotate(m, v):
    return tuple(m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2] for i in range(3))


def normalized(v):
    n = math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
    return (v[0] / n, v[1] / n, v[2] / n)


class Mesh:
    """Vertices with one normal each, and triangles of vertex indices (0-based)."""

    def __init__(self):
        self.vertices = []
        self.normals = []
        self.triangles = []

    def add(self, position, normal):
        self.vertices.append(position)
        self.normals.append(normal)
        return len(self.vertices) - 1

    def extend(self, other, rotation, translation):
        base = len(self.vertices)
        for p, n in zip(other.vertices, other.normals):
            q = rotate(rotation, p)
            self.add((q[0] + translation[0], q[1] + translation[1], q[2] + translation[2]),
                     rotate(rotation, n))
        self.triangles.extend((a + base, b + base, c + base) for a, b, c in other.triangles)


# ------------------------------------------------------------------ primitives (own frame)

def rounded_box(size, radius):
    """A box of full extents `size` with edges and corners rounded to `radius`, centred at 0.

    Each face is a grid on the cube of half extents h; a grid point p moves to
    c + radius * (p - c) / |p - c| with c = p clamped to the inner box h - radius, so flat parts
    stay flat and the rounded parts are arcs sampled at equal angles.
    """
    mesh = Mesh()
    half = [s / 2 for s in size]
    inner = [h - radius for h in half]
    k = EDGE_SEGMENTS

    def coordinates(axis):
        a = inner[axis]
        arc = [radius * math.tan(i * (math.pi / 4) / k) for i in range(k + 1)]
        return [-a - t for t in reversed(arc)] + [a + t for t in arc]

    for axis in range(3):
        u_axis, v_axis = (axis + 1) % 3, (axis + 2) % 3
        for sign in (1.0, -1.0):
            us, vs = coordinates(u_axis), coordinates(v_axis)
            index = {}
            for i, u in enumerate(us):
                for j, v in enumerate(vs):
                    p = [0.0, 0.0, 0.0]
                    p[axis], p[u_axis], p[v_axis] = sign * half[axis], u, v
                    c = [max(-inner[d], min(inner[d], p[d])) for d in range(3)]
                    n = normalized([p[d] - c[d] for d in range(3)])
                    index[i, j] = mesh.add(tuple(c[d] + radius * n[d] for d in range(3)), n)
            for i in range(len(us) - 1):
                for j in range(len(vs) - 1):
                    a, b, c, d = index[i, j], index[i + 1, j], index[i + 1, j + 1], index[i, j + 1]
                    # u x v = +axis, so (i,j) -> (i+1,j) -> (i+1,j+1) is counter-clockwise seen
                    # from +axis; flip on the negative face.
                    if sign > 0:
                        mesh.triangles += [(a, b, c), (a, c, d)]
                    else:
                        mesh.triangles += [(a, c, b), (a, d, c)]
    return mesh


def ellipsoid(radii):
    mesh = Mesh()
    rows = []
    for i in range(SPHERE_STACKS + 1):
        theta = math.pi * i / SPHERE_STACKS
        row = []
        for j in range(SPHERE_SLICES + 1):
            phi = 2 * math.pi * j / SPHERE_SLICES
            unit = (math.sin(theta) * math.cos(phi), math.sin(theta) * math.sin(phi), math.cos(theta))
            p = tuple(radii[d] * unit[d] for d in range(3))
            n = normalized([p[d] / (radii[d] * radii[d]) for d in range(3)])
            row.append(mesh.add(p, n))
        rows.append(row)
    for i in range(SPHERE_STACKS):
        for j in range(SPHERE_SLICES):
            a, b = rows[i][j], rows[i][j + 1]
            c, d = rows[i + 1][j + 1], rows[i + 1][j]
            # Rows run from +z down, columns counter-clockwise about +z.
            if i > 0:
                mesh.triangles.append((a, d, b))
            if i < SPHERE_STACKS - 1:
                mesh.triangles.append((b, d, c))
    return mesh


def cylinder(radius, length):
    """Capped cylinder along z, centred at 0."""
    mesh = Mesh()
    m = CYLINDER_SEGMENTS
    z0, z1 = -length / 2, length / 2
    ring = [(math.cos(2 * math.pi * j / m), math.sin(2 * math.pi * j / m)) for j in range(m + 1)]
    bottom = [mesh.add((radius * c, radius * s, z0), (c, s, 0.0)) for c, s in ring]
    top = [mesh.add((radius * c, radius * s, z1), (c, s, 0.0)) for c, s in ring]
    for j in range(m):
        mesh.triangles += [(bottom[j], bottom[j + 1], top[j + 1]), (bottom[j], top[j + 1], top[j])]
    for z, normal in ((z1, 1.0), (z0, -1.0)):
        centre = mesh.add((0.0, 0.0, z), (0.0, 0.0, normal))
        rim = [mesh.add((radius * c, radius * s, z), (0.0, 0.0, normal)) for c, s in ring]
        for j in range(m):
            if normal > 0:
                mesh.triangles.append((centre, rim[j], rim[j + 1]))
            else:
                mesh.triangles.append((centre, rim[j + 1], rim[j]))
    return mesh


# ------------------------------------------------------------------ URDF -> meshes

def floats(text, default):
    return tuple(float(v) for v in text.split()) if text else default


def collision_shapes(link):
    """(mesh in its own frame, rotation, translation) for each collision of a URDF link element."""
    shapes = []
    for collision in link.findall("collision"):
        origin = collision.find("origin")
        xyz = floats(origin.get("xyz") if origin is not None else None, (0.0, 0.0, 0.0))
        rpy = floats(origin.get("rpy") if origin is not None else None, (0.0, 0.0, 0.0))
        geometry = collision.find("geometry")
        box, sphere, cyl = geometry.find("box"), geometry.find("sphere"), geometry.find("cylinder")
        if box is not None:
            size = floats(box.get("size"), None)
            shape = rounded_box(size, ROUNDING * min(size))
        elif sphere is not None:
            r = float(sphere.get("radius"))
            shape = ellipsoid((r, r, r))
        elif cyl is not None:
            shape = cylinder(float(cyl.get("radius")), float(cyl.get("length")))
        else:
            raise SystemExit(f"link '{link.get('name')}': only box, sphere and cylinder collisions")
        shapes.append((shape, rpy_matrix(*rpy), xyz))
    return shapes


def extra_shapes(link, parts):
    """Decorative parts placed relative to the link's first collision box."""
    box = link.find("collision/geometry/box")
    origin = link.find("collision/origin")
    if box is None:
        raise SystemExit(f"link '{link.get('name')}': EXTRAS need a collision box to place them on")
    size = floats(box.get("size"), None)
    centre = floats(origin.get("xyz") if origin is not None else None, (0.0, 0.0, 0.0))
    identity = rpy_matrix(0.0, 0.0, 0.0)
    by_part = {}
    for part, kind, placement, dims in parts:
        at = tuple(centre[d] + placement[d][0] * size[d] + placement[d][1] for d in range(3))
        if kind == "rounded_box":
            shape = rounded_box(dims, ROUNDING * min(dims))
        else:
            shape = ellipsoid(dims)
        by_part.setdefault(part, []).append((shape, identity, at))
    return by_part


def fmt(value, digits):
    text = f"{value:.{digits}f}"
    return "0." + "0" * digits if text == "-0." + "0" * digits else text


def obj_text(model, urdf_name, name, shapes):
    mesh = Mesh()
    for shape, rotation, translation in shapes:
        mesh.extend(shape, rotation, translation)
    lines = [
        f"# {model} {name}: generated by tools/mesh_generator/generate_meshes.py from "
        f"models/{model}/{urdf_name}; do not edit",
        f"# link frame, metres; {len(mesh.vertices)} vertices, {len(mesh.triangles)} triangles",
        f"o {name}",
    ]
    lines += ["v " + " ".join(fmt(c, 6) for c in p) for p in mesh.vertices]
    lines += ["vn " + " ".join(fmt(c, 5) for c in n) for n in mesh.normals]
    lines += [f"f {a + 1}//{a + 1} {b + 1}//{b + 1} {c + 1}//{c + 1}" for a, b, c in mesh.triangles]
    return "\n".join(lines) + "\n"


def generate(model, out_folder):
    """Writes <out_folder>/*.obj for one model; returns the file names written."""
    urdf_name = f"{model}.urdf"
    root = ET.parse(os.path.join(ROOT, "models", model, urdf_name)).getroot()
    files = {}
    for link in root.findall("link"):
        name = link.get("name")
        shapes = collision_shapes(link)
        if shapes:
            files[f"{name}.obj"] = obj_text(model, urdf_name, name, shapes)
        if name in EXTRAS.get(model, {}):
            for part, part_shapes in extra_shapes(link, EXTRAS[model][name]).items():
                files[f"{name}_{part}.obj"] = obj_text(model, urdf_name, f"{name}_{part}", part_shapes)
    referenced = {os.path.basename(m.get("filename")) for m in root.iter("mesh")}
    if referenced != set(files):
        raise SystemExit(f"{model}: the URDF names meshes {sorted(referenced - set(files))} that are "
                         f"not generated, and {sorted(set(files) - referenced)} are generated but "
                         "not named")
    os.makedirs(out_folder, exist_ok=True)
    for file_name, text in sorted(files.items()):
        with open(os.path.join(out_folder, file_name), "w", encoding="ascii", newline="\n") as f:
            f.write(text)
    return sorted(files)


def check():
    """Generates into a temporary folder and compares with models/*/meshes byte for byte."""
    problems = []
    with tempfile.TemporaryDirectory() as tmp:
        for model in MODELS:
            fresh = os.path.join(tmp, model)
            names = generate(model, fresh)
            committed = os.path.join(ROOT, "models", model, "meshes")
            present = sorted(f for f in os.listdir(committed) if f.endswith(".obj")) \
                if os.path.isdir(committed) else []
            for extra in sorted(set(present) - set(names)):
                problems.append(f"models/{model}/meshes/{extra}: not made by the generator")
            for name in names:
                path = os.path.join(committed, name)
                if not os.path.exists(path):
                    problems.append(f"models/{model}/meshes/{name}: missing")
                elif not filecmp.cmp(path, os.path.join(fresh, name), shallow=False):
                    problems.append(f"models/{model}/meshes/{name}: differs from the generator's output")
            print(f"{model}: {len(names)} meshes compared")
    for problem in problems:
        print(problem, file=sys.stderr)
    if problems:
        print("run tools/mesh_generator/generate_meshes.py and commit the meshes", file=sys.stderr)
        return 1
    print("all meshes match the generator's output")
    return 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--check", action="store_true",
                        help="generate into a temporary folder and compare with the committed meshes")
    args = parser.parse_args()
    if args.check:
        return check()
    for model in MODELS:
        names = generate(model, os.path.join(ROOT, "models", model, "meshes"))
        print(f"models/{model}/meshes: {len(names)} meshes written")
    return 0


if __name__ == "__main__":
    sys.exit(main())
