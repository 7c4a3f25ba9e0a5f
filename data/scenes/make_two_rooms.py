#!/usr/bin/env python3
"""Writes two scenes of two rooms of 500 x 400 x 500 mm joined by a doorway
in the 20 mm wall between them. Room A (x < 500) has a ceiling emitter; room B
(x > 520) is lit only through the door.
  two-rooms.obj/.mtl          the rooms alone;
  rooms-with-blocks.obj/.mtl  the same with blocks standing on the floor in
                              both rooms, one of them against the partition
                              (the contacts that issue #13's elements follow).
Every face is wound counter-clockwise seen from the side light reaches (the
rooms' insides, the solids' outsides), and no two faces coincide."""
import os

quads = []  # (material, corners)

def quad(material, a, b, c, d):
    quads.append((material, (a, b, c, d)))

def box_inward(x0, x1, y0, y1, z0, z1, floor, walls, ceiling):
    # Floor (normal +y), ceiling (-y), walls facing inwards.
    quad(floor, (x0, y0, z0), (x0, y0, z1), (x1, y0, z1), (x1, y0, z0))
    quad(ceiling, (x0, y1, z0), (x1, y1, z0), (x1, y1, z1), (x0, y1, z1))
    quad(walls, (x0, y0, z0), (x1, y0, z0), (x1, y1, z0), (x0, y1, z0))   # z = z0, normal +z
    quad(walls, (x0, y0, z1), (x0, y1, z1), (x1, y1, z1), (x1, y0, z1))   # z = z1, normal -z
    quad(walls, (x0, y0, z0), (x0, y1, z0), (x0, y1, z1), (x0, y0, z1))   # x = x0, normal +x
    quad(walls, (x1, y0, z0), (x1, y0, z1), (x1, y1, z1), (x1, y1, z0))   # x = x1, normal -x

def slab_faces(x0, x1, y0, y1, z0, z1, material, faces):
    # Outward faces of a solid box, only those named (the others lie on a room's surfaces).
    if "x0" in faces: quad(material, (x0, y0, z0), (x0, y0, z1), (x0, y1, z1), (x0, y1, z0))
    if "x1" in faces: quad(material, (x1, y0, z0), (x1, y1, z0), (x1, y1, z1), (x1, y0, z1))
    if "z0" in faces: quad(material, (x0, y0, z0), (x0, y1, z0), (x1, y1, z0), (x1, y0, z0))
    if "z1" in faces: quad(material, (x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1))
    if "y0" in faces: quad(material, (x0, y0, z0), (x1, y0, z0), (x1, y0, z1), (x0, y0, z1))
    if "y1" in faces: quad(material, (x0, y1, z0), (x0, y1, z1), (x1, y1, z1), (x1, y1, z0))

def block(x0, x1, z0, z1, height, material, against=()):
    # A block standing on the floor; the faces named in `against` lie on a wall and are left out.
    slab_faces(x0, x1, 0.0, height, z0, z1, material, {"x0", "x1", "z0", "z1", "y1"} - set(against))

W, H, D, T = 500.0, 400.0, 500.0, 20.0
door_z0, door_z1, door_h = 200.0, 320.0, 300.0

def rooms():
    box_inward(0, 2 * W + T, 0, H, 0, D, "floor", "white", "white")
    slab_faces(W, W + T, 0, H, 0, door_z0, "white", {"x0", "x1", "z1"})
    slab_faces(W, W + T, 0, H, door_z1, D, "white", {"x0", "x1", "z0"})
    slab_faces(W, W + T, door_h, H, door_z0, door_z1, "white", {"x0", "x1", "y0"})
    # The emitter, 130 mm square, 0.5 mm below room A's ceiling, facing down.
    y = H - 0.5
    quad("light", (185, y, 185), (315, y, 185), (315, y, 315), (185, y, 315))

def blocks():
    block(120, 240, 70, 190, 160, "block")                  # room A, in the light
    block(420, W, 360, 460, 120, "block", against={"x1"})   # room A, against the partition
    block(700, 800, 60, 160, 220, "block")                  # room B, tall
    block(640, 780, 350, 430, 60, "block")                  # room B, low, facing the door

MATERIALS = (("white", "0.72 0.72 0.72", None), ("floor", "0.6 0.55 0.5", None),
             ("block", "0.5 0.62 0.7", None), ("light", "0.78 0.78 0.78", "34 24 8"))

def write(name, title):
    here = os.path.dirname(os.path.abspath(__file__))
    used = {material for material, _ in quads}
    with open(os.path.join(here, name + ".mtl"), "w") as m:
        m.write("# Made by make_two_rooms.py\n")
        for material, kd, ke in MATERIALS:
            if material in used:
                m.write(f"newmtl {material}\nKd {kd}\n" + (f"Ke {ke}\n" if ke else "") + "\n")
    with open(os.path.join(here, name + ".obj"), "w") as o:
        o.write(f"# {title}; made by make_two_rooms.py\nmtllib {name}.mtl\n")
        for _, corners in quads:
            for x, y, z in corners:
                o.write(f"v {x:g} {y:g} {z:g}\n")
        current = None
        for i, (material, _) in enumerate(quads):
            if material != current:
                o.write(f"usemtl {material}\n")
                current = material
            b = 4 * i + 1
            o.write(f"f {b} {b + 1} {b + 2} {b + 3}\n")

rooms()
write("two-rooms", "Two rooms joined by a doorway")
quads.clear()
rooms()
blocks()
write("rooms-with-blocks", "Two rooms joined by a doorway, blocks standing on the floor")
