"""Checks the output of pipelines/python/animate_object.py: every frame is
there; between consecutive frames the ball and its shadow move (a few per
cent of the pixels change a lot) while the box stays (the picture's mean
change is a small fraction of its brightness), and, the ball being in the
field's transport, its indirect light reaches far beyond its shadow (many
more pixels change a little than a lot); the energy table has a row per frame.

    vlf python tests/vtk/check_animation.py FOLDER FRAMES
"""
import os
import sys

from vtkmodules.vtkIOImage import vtkPNGReader


def pixels(path):
    """The pixels of a PNG file as a list of (r, g, b)."""
    reader = vtkPNGReader()
    reader.SetFileName(path)
    reader.Update()
    scalars = reader.GetOutput().GetPointData().GetScalars()
    return [scalars.GetTuple3(i) for i in range(scalars.GetNumberOfTuples())]


def main(folder, frames):
    images = [pixels(os.path.join(folder, f"frame_{frame:04d}.png")) for frame in range(frames)]
    assert not os.path.exists(os.path.join(folder, f"frame_{frames:04d}.png")), "one frame too many"
    brightness = sum(map(sum, images[0])) / (3 * len(images[0]))
    assert brightness > 20, "the first frame is black"
    for frame, (before, after) in enumerate(zip(images, images[1:])):
        pair = f"frames {frame} and {frame + 1}"
        n = len(before)
        # Measured at 320x320, draft field, field modes: 42-67% of the pixels
        # change at all, 3-5% by more than 16 levels, 1.5-2.3 levels on
        # average for a brightness of 54.
        changed = sum(1 for a, b in zip(before, after) if a != b) / n
        strongly = sum(1 for a, b in zip(before, after) if max(abs(x - y) for x, y in zip(a, b)) > 16) / n
        mean_change = sum(abs(x - y) for a, b in zip(before, after) for x, y in zip(a, b)) / (3 * n)
        assert strongly > 0.005, f"{pair}: the ball and its shadow did not move ({strongly:.2%} changed a lot)"
        assert strongly < 0.15, f"{pair}: {strongly:.0%} of the pixels changed a lot, not just the ball's"
        assert mean_change < 0.1 * brightness, f"{pair}: the picture changed by {mean_change:.1f} levels on average"
        assert changed > 3 * strongly, f"{pair}: the ball's light reaches no further than its shadow ({changed:.0%})"
    with open(os.path.join(folder, "energy.csv")) as table:
        header = table.readline().strip()
        rows = table.readlines()
    columns = header.split(",")
    for name in ("frame", "x", "y", "z", "intercepted", "absorbed", "reemitted", "static_received_change",
                 "evaluated_sides", "skipped_sides", "update_ms"):
        assert name in columns, f"energy.csv has no column {name}: {header}"
    assert len(rows) == frames, f"energy.csv has {len(rows)} rows for {frames} frames"
    intercepted = columns.index("intercepted")
    for row in rows:
        assert float(row.split(",")[intercepted]) > 0.0, f"the ball intercepts nothing: {row}"
    print(f"{frames} frames and the energy table are as expected")


if __name__ == "__main__":
    main(sys.argv[1], int(sys.argv[2]))
