#!/usr/bin/env python3
"""Writes a building of ROOMS x ROOMS rooms for scaling studies (issue 14), as
OBJ + MTL (the .mtl beside the .obj, same name).

Each room is 4 x 3 x 4 m (millimetres, as the Cornell box), joined to its
neighbours by doorways in zero-thickness partitions. Every other room has an
emitter 1 mm below its ceiling; the others are lit through their doors. Each
room holds BLOCKS furniture-like blocks standing on the floor and a sphere,
an icosahedron subdivided LEVEL times (20 * 4^LEVEL triangles), on a
pedestal: the finely tessellated curved surface that the element count must
not follow. The triangle count is printed and grows as
    4 (two slabs) + partitions + rooms * (emitter 2 + 10 BLOCKS + pedestal 10 + 20 * 4^LEVEL)
e.g. --rooms 8 --level 6: 5.2 M triangles; --rooms 4 --level 6: 1.3 M.

With --bunny FILE the sphere and its pedestal give way to a scanned mesh: the
Stanford bunny of npm's public-domain `bunny` package (3,674 triangles,
closed), 1.2 m tall on the floor. FILE is the package's index.js:
    npm pack bunny@1.0.1 && tar xzf bunny-1.0.1.tgz package/index.js

Faces are wound counter-clockwise seen from where light reaches them (the
rooms' insides, the solids' outsides). Deterministic: the same arguments
write the same bytes. Both files appear complete or not at all."""
import argparse
import json
import math
import os
import re
import sys
import tempfile

ROOM_W, ROOM_H, ROOM_D = 4000.0, 3000.0, 4000.0
DOOR_W, DOOR_H = 1000.0, 2200.0
LAMP = 600.0  # emitter side


class Mesh:
    def __init__(self):
        self.vertices = []
        self.faces = []  # (material, (i, j, k)), 0-based
        self.index = {}

    def vertex(self, p):
        key = tuple(round(c, 6) for c in p)
        found = self.index.get(key)
        if found is None:
            found = self.index[key] = len(self.vertices)
            self.vertices.append(key)
        return found

    def triangle(self, material, a, b, c):
        self.faces.append((material, (self.vertex(a), self.vertex(b), self.vertex(c))))

    def quad(self, material, a, b, c, d):
        self.triangle(material, a, b, c)
        self.triangle(material, a, c, d)


def box(mesh, lo, hi, material, faces=("x0", "x1", "z0", "z1", "y1")):
    """Outward faces of a solid box standing on y = lo[1]; its bottom lies on the floor and is left out."""
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    if "x0" in faces: mesh.quad(material, (x0, y0, z0), (x0, y0, z1), (x0, y1, z1), (x0, y1, z0))
    if "x1" in faces: mesh.quad(material, (x1, y0, z0), (x1, y1, z0), (x1, y1, z1), (x1, y0, z1))
    if "z0" in faces: mesh.quad(material, (x0, y0, z0), (x0, y1, z0), (x1, y1, z0), (x1, y0, z0))
    if "z1" in faces: mesh.quad(material, (x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1))
    if "y1" in faces: mesh.quad(material, (x0, y1, z0), (x0, y1, z1), (x1, y1, z1), (x1, y1, z0))


def partition(mesh, fixed, start, end, door_centre, x_normal):
    """A zero-thickness wall across the building at x = fixed (x_normal) or z = fixed, from
    start to end along the other axis, with a doorway centred at door_centre (None: none)."""
    def at(s, y):
        return (fixed, y, s) if x_normal else (s, y, fixed)

    def panel(s0, s1, y0, y1):
        # Both sides reflect; one quad serves both (winding only matters for emitters).
        mesh.quad("wall", at(s0, y0), at(s1, y0), at(s1, y1), at(s0, y1))

    if door_centre is None:
        panel(start, end, 0.0, ROOM_H)
        return
    d0, d1 = door_centre - DOOR_W / 2, door_centre + DOOR_W / 2
    panel(start, d0, 0.0, ROOM_H)
    panel(d1, end, 0.0, ROOM_H)
    panel(d0, d1, DOOR_H, ROOM_H)


def icosphere(mesh, centre, radius, level, material):
    t = (1.0 + math.sqrt(5.0)) / 2.0
    points = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t),
              (0, -1, -t), (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    points = [tuple(c / math.sqrt(1 + t * t) for c in p) for p in points]
    faces = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
             (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
             (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    for _ in range(level):
        middle = {}

        def midpoint(i, j):
            key = (min(i, j), max(i, j))
            if key not in middle:
                p = [(a + b) / 2 for a, b in zip(points[i], points[j])]
                norm = math.sqrt(sum(c * c for c in p))
                middle[key] = len(points)
                points.append(tuple(c / norm for c in p))
            return middle[key]

        finer = []
        for a, b, c in faces:
            ab, bc, ca = midpoint(a, b), midpoint(b, c), midpoint(c, a)
            finer += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        faces = finer
    world = [tuple(centre[k] + radius * p[k] for k in range(3)) for p in points]
    for a, b, c in faces:
        mesh.triangle(material, world[a], world[b], world[c])


BUNNY_HEIGHT = 1200.0


def read_bunny(path):
    """The bunny's (positions, cells) from the `bunny` package's index.js, which sets
    exports.positions and exports.cells to JSON arrays; ValueError naming the file."""
    try:
        with open(path) as source:
            text = source.read()
    except OSError as error:
        raise ValueError(f"--bunny {path}: {error.strerror}")
    found = re.fullmatch(r"\s*exports\.positions\s*=\s*(\[.*?\])\s*;?\s*exports\.cells\s*=\s*(\[.*\])\s*;?\s*",
                         text, re.DOTALL)
    try:
        positions, cells = json.loads(found.group(1)), json.loads(found.group(2))
    except (AttributeError, json.JSONDecodeError):
        raise ValueError(f"--bunny {path}: not the bunny package's index.js (exports.positions, exports.cells)")
    if (not positions or not all(len(p) == 3 and all(isinstance(c, (int, float)) for c in p) for p in positions)
            or not cells or not all(len(c) == 3 and all(isinstance(k, int) and 0 <= k < len(positions) for k in c)
                                    for c in cells)):
        raise ValueError(f"--bunny {path}: its positions or cells are not triangles over its vertices")
    return positions, cells


def bunny(mesh, centre, shape, material):
    """The bunny standing on the floor at (centre x, 0, centre z), BUNNY_HEIGHT tall (y up)."""
    positions, cells = shape
    low = [min(p[k] for p in positions) for k in range(3)]
    high = [max(p[k] for p in positions) for k in range(3)]
    scale = BUNNY_HEIGHT / (high[1] - low[1])
    mid = [(low[k] + high[k]) / 2 for k in range(3)]
    world = [(centre[0] + scale * (p[0] - mid[0]), scale * (p[1] - low[1]), centre[2] + scale * (p[2] - mid[2]))
             for p in positions]
    for a, b, c in cells:
        mesh.triangle(material, world[a], world[b], world[c])


def room(mesh, i, j, blocks, level, scanned=None):
    x0, z0 = i * ROOM_W, j * ROOM_D
    if (i + j) % 2 == 0:  # every other room lit, facing down
        y = ROOM_H - 1.0
        cx, cz = x0 + ROOM_W / 2, z0 + ROOM_D / 2
        mesh.quad("light", (cx - LAMP / 2, y, cz - LAMP / 2), (cx + LAMP / 2, y, cz - LAMP / 2),
                  (cx + LAMP / 2, y, cz + LAMP / 2), (cx - LAMP / 2, y, cz + LAMP / 2))
    # Blocks along the walls away from the doors, heights varying with the room.
    for b in range(blocks):
        side = b % 4
        slot = b // 4
        size, height = 500.0, 400.0 + 300.0 * ((i * 7 + j * 3 + b) % 4)
        offset = 300.0 + slot * (size + 200.0)
        if offset + size > ROOM_W / 2 - DOOR_W / 2:
            raise ValueError(f"--blocks {blocks}: more than fit along a room's walls")
        if side == 0: lo = (x0 + offset, 0.0, z0 + 200.0)
        elif side == 1: lo = (x0 + ROOM_W - 200.0 - size, 0.0, z0 + offset)
        elif side == 2: lo = (x0 + ROOM_W - offset - size, 0.0, z0 + ROOM_D - 200.0 - size)
        else: lo = (x0 + 200.0, 0.0, z0 + ROOM_D - offset - size)
        box(mesh, lo, (lo[0] + size, height, lo[2] + size), "block")
    # A sphere on a pedestal, or the bunny, off the room's centre (under the lamp's edge).
    px, pz, pedestal, radius = x0 + ROOM_W * 0.62, z0 + ROOM_D * 0.4, 700.0, 350.0
    if scanned:
        bunny(mesh, (px, 0.0, pz), scanned, "sphere")
        return
    box(mesh, (px - 250.0, 0.0, pz - 250.0), (px + 250.0, pedestal, pz + 250.0), "block")
    icosphere(mesh, (px, pedestal + radius, pz), radius, level, "sphere")


def building(rooms, blocks, level, scanned=None):
    mesh = Mesh()
    w, d = rooms * ROOM_W, rooms * ROOM_D
    # Floor facing up and ceiling facing down, one quad each: the rooms' walls stand on them.
    mesh.quad("floor", (0, 0, 0), (0, 0, d), (w, 0, d), (w, 0, 0))
    mesh.quad("wall", (0, ROOM_H, 0), (w, ROOM_H, 0), (w, ROOM_H, d), (0, ROOM_H, d))
    for k in range(rooms + 1):
        outer = k in (0, rooms)
        for r in range(rooms):
            # Walls at x = k W between rooms (k - 1, r) and (k, r); doors only inside.
            partition(mesh, k * ROOM_W, r * ROOM_D, (r + 1) * ROOM_D,
                      None if outer else r * ROOM_D + ROOM_D / 2, True)
            partition(mesh, k * ROOM_D, r * ROOM_W, (r + 1) * ROOM_W,
                      None if outer else r * ROOM_W + ROOM_W / 2, False)
    for i in range(rooms):
        for j in range(rooms):
            room(mesh, i, j, blocks, level, scanned)
    return mesh


MATERIALS = (("wall", "0.72 0.72 0.72", None), ("floor", "0.6 0.55 0.5", None),
             ("block", "0.5 0.62 0.7", None), ("sphere", "0.7 0.45 0.3", None),
             ("light", "0.78 0.78 0.78", "17 12 4"))


def write_atomically(path, text):
    folder = os.path.dirname(os.path.abspath(path))
    handle, temporary = tempfile.mkstemp(dir=folder, prefix="." + os.path.basename(path) + ".")
    try:
        with os.fdopen(handle, "w") as out:
            out.write(text)
        # mkstemp makes the file private; the output is an ordinary file.
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(temporary, 0o666 & ~umask)
        os.replace(temporary, path)
    except BaseException:
        os.unlink(temporary)
        raise


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("-o", "--output", required=True, help="the .obj to write (its .mtl goes beside it)")
    parser.add_argument("--rooms", type=int, default=2, help="rooms along each side (default 2)")
    parser.add_argument("--blocks", type=int, default=4, help="blocks per room (default 4, at most 8)")
    parser.add_argument("--level", type=int, default=3, help="subdivisions of each room's sphere (default 3)")
    parser.add_argument("--bunny", help="the bunny package's index.js: the scanned bunny in place of the spheres")
    args = parser.parse_args()
    if not args.output.endswith(".obj"):
        parser.error(f"--output {args.output}: must end in .obj")
    if args.rooms < 1 or args.rooms > 64:
        parser.error(f"--rooms {args.rooms}: must be 1 to 64")
    if args.blocks < 0:
        parser.error(f"--blocks {args.blocks}: must not be negative")
    if args.level < 0 or args.level > 8:
        parser.error(f"--level {args.level}: must be 0 to 8")
    folder = os.path.dirname(os.path.abspath(args.output))
    if not os.path.isdir(folder):
        parser.error(f"--output {args.output}: no folder {folder}")
    try:
        mesh = building(args.rooms, args.blocks, args.level, read_bunny(args.bunny) if args.bunny else None)
    except ValueError as error:
        parser.error(str(error))

    mtl_path = args.output[:-4] + ".mtl"
    mtl = []
    for name, kd, ke in MATERIALS:
        mtl += [f"newmtl {name}", f"Kd {kd}"] + ([f"Ke {ke}"] if ke else []) + [""]
    shapes = "the Stanford bunny (npm bunny 1.0.1)" if args.bunny else f"spheres of level {args.level}"
    lines = [f"# vlf building: {args.rooms} x {args.rooms} rooms, {args.blocks} blocks each, "
             f"{shapes}; {len(mesh.faces)} triangles",
             f"mtllib {os.path.basename(mtl_path)}"]
    lines += [f"v {x:.6g} {y:.6g} {z:.6g}" for x, y, z in mesh.vertices]
    current = None
    for material, (a, b, c) in sorted(mesh.faces, key=lambda f: f[0]):
        if material != current:
            lines.append(f"usemtl {material}")
            current = material
        lines.append(f"f {a + 1} {b + 1} {c + 1}")
    write_atomically(mtl_path, "\n".join(mtl))
    write_atomically(args.output, "\n".join(lines) + "\n")
    print(f"{args.output}: {len(mesh.faces)} triangles, {len(mesh.vertices)} vertices")


if __name__ == "__main__":
    sys.exit(main())
