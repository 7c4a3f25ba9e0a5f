"""Checks the output of pipelines/python/animate_object.py against where the
ball is (energy.csv's x, y, z, projected with the script's camera): between
consecutive frames the pixels the ball came to or left all change; away from
the ball, the strong changes (its shadow) lie below it, the light being on the
ceiling; and, the ball being in the field's transport, its light and shadow
change much of the rest of the picture a little; the energy table has a row
per frame.

    vlf python tests/vtk/check_animation.py FOLDER FRAMES
"""
import math
import os
import sys

from vtkmodules.vtkIOImage import vtkPNGReader

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "pipelines", "python"))
import animate_object  # noqa: E402  (its camera and ball)

# Pixels within this of the ball's rim are partly covered.
EDGE = 1.5
STRONG = 16  # levels, in any channel


def read_png(path):
    """Width, height and the pixels of a PNG file as (r, g, b), rows from the top."""
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    image = reader.GetOutput()
    width, height, _ = image.GetDimensions()
    scalars = image.GetPointData().GetScalars()
    # VTK's rows go up.
    return width, height, [scalars.GetTuple3((height - 1 - row) * width + column)
                           for row in range(height) for column in range(width)]


def ball_disc(centre, width, height):
    """The ball's picture, centre (x, y from the top left, in pixels) and radius."""
    eye = animate_object.CAMERA_POSITION
    assert animate_object.CAMERA_FOCAL_POINT[:2] == eye[:2], "the check assumes the camera looks along +z"
    tan_half = math.tan(math.radians(animate_object.CAMERA_VIEW_ANGLE) / 2.0)

    def project(x, y, z):
        # Looking along +z with y up, +x is to the left.
        depth = z - eye[2]
        return (width / 2.0 * (1.0 - (x - eye[0]) / depth / (tan_half * width / height)),
                height / 2.0 * (1.0 - (y - eye[1]) / depth / tan_half))

    middle = project(*centre)
    rim = project(centre[0] + animate_object.BALL_RADIUS, centre[1], centre[2])
    return middle, math.dist(middle, rim)


def check_pair(pair, before, after, discs, width):
    """Measured at 320x320, draft field, field modes: every pixel the ball came
    to or left changes (2553-2564 of them); 40-66% of the others change; the
    strong changes among those lie 29-70 pixels below the higher ball's centre."""
    uncovered = uncovered_changed = outside = outside_changed = strongly_above = 0
    highest = min(disc[0][1] for disc in discs)
    for p, (a, b) in enumerate(zip(before, after)):
        pixel = (p % width + 0.5, p // width + 0.5)
        rims = [math.dist(pixel, disc[0]) - disc[1] for disc in discs]
        difference = max(abs(x - y) for x, y in zip(a, b))
        if min(abs(r) for r in rims) <= EDGE:
            continue
        if (rims[0] < 0) != (rims[1] < 0):
            uncovered += 1
            uncovered_changed += difference > 0
        elif rims[0] > 0:
            outside += 1
            outside_changed += difference > 0
            strongly_above += difference > STRONG and pixel[1] < highest
    assert uncovered > 100, f"{pair}: the ball hardly moved ({uncovered} pixels uncovered)"
    assert uncovered_changed >= 0.99 * uncovered, \
        f"{pair}: of the {uncovered} pixels the ball came to or left, {uncovered_changed} changed"
    assert strongly_above == 0, f"{pair}: {strongly_above} pixels above the ball changed by more than {STRONG} levels"
    assert outside_changed > 0.25 * outside, \
        f"{pair}: the ball's light reaches {outside_changed / outside:.0%} of the picture away from it"


def main(folder, frames):
    images = [read_png(os.path.join(folder, f"frame_{frame:04d}.png")) for frame in range(frames)]
    assert not os.path.exists(os.path.join(folder, f"frame_{frames:04d}.png")), "one frame too many"
    width, height, first = images[0]
    brightness = sum(map(sum, first)) / (3 * len(first))
    assert brightness > 20, "the first frame is black"
    with open(os.path.join(folder, "energy.csv")) as table:
        header = table.readline().strip()
        rows = [line.strip().split(",") for line in table]
    columns = header.split(",")
    for name in ("frame", "x", "y", "z", "intercepted", "absorbed", "reemitted", "static_received_change",
                 "evaluated_sides", "skipped_sides", "update_ms"):
        assert name in columns, f"energy.csv has no column {name}: {header}"
    assert len(rows) == frames, f"energy.csv has {len(rows)} rows for {frames} frames"
    intercepted = columns.index("intercepted")
    for row in rows:
        assert float(row[intercepted]) > 0.0, f"the ball intercepts nothing: {row}"
    position = [columns.index(axis) for axis in ("x", "y", "z")]
    discs = [ball_disc([float(row[i]) for i in position], width, height) for row in rows]
    for frame in range(frames - 1):
        check_pair(f"frames {frame} and {frame + 1}", images[frame][2], images[frame + 1][2],
                   discs[frame:frame + 2], width)
    print(f"{frames} frames and the energy table are as expected")


if __name__ == "__main__":
    main(sys.argv[1], int(sys.argv[2]))
