"""Frames of a dynamic object moving through the Cornell box's light field.

    vlf python pipelines/python/animate_object.py OUTPUT_FOLDER [--frames N] [--size WxH]
        [--shading simple|advanced|full|field] [--shadows none|hard|soft|full|field]

Builds the field of data/scenes/cornell-box.obj at draft quality with
vtkLightFieldBuilder, once, and moves a ball (vtkSphereSource) along an upright
circle in front of the tall block with vtkLightFieldDynamicObject: each frame
re-executes only that filter, which shades the ball from the field and casts
its shadow and bounce on the box. Renders, off screen, the box with the
object's influence and the ball in its own radiance, both through the PNG tone
map; with no X display (DISPLAY unset) the viewer's window draws through EGL,
so no X server is needed. Writes OUTPUT_FOLDER/frame_0000.png ... and
OUTPUT_FOLDER/energy.csv (one row per frame: the object's energy and the work
done), each file complete or not at all; when the window cannot draw, nothing
(exit status 1).
"""
import argparse
import math
import os
import sys

import vlfvtk
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkIOImage import vtkPNGWriter
from vtkmodules.vtkRenderingCore import vtkActor, vtkPolyDataMapper, vtkWindowToImageFilter

SCENE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "data", "scenes", "cornell-box.obj")
# The ball's path: an upright circle facing the camera, in front of the tall
# block and right of the short one, clear of the floor.
PATH_CENTRE = (370.0, 230.0, 130.0)
PATH_RADIUS = 100.0
BALL_RADIUS = 45.0
# The Cornell box's own camera (tests/vtk/check_animation.py projects the ball with it).
CAMERA_POSITION = (278.0, 273.0, -800.0)
CAMERA_FOCAL_POINT = (278.0, 273.0, 0.0)
CAMERA_VIEW_ANGLE = 39.3077  # vertical, degrees
SHADING = ["simple", "advanced", "full", "field"]
SHADOWS = ["none", "hard", "soft", "full", "field"]


def parse_arguments():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("output", help="folder for the frames and energy.csv (created if missing)")
    parser.add_argument("--frames", type=int, default=24, help="number of frames (default 24)")
    parser.add_argument("--size", default="320", help="frame size: N (square) or WIDTHxHEIGHT (default 320)")
    parser.add_argument("--shading", choices=SHADING, default="field", help="light the ball receives (default field)")
    parser.add_argument("--shadows", choices=SHADOWS, default="field",
                        help="what the ball does to the box (default field)")
    arguments = parser.parse_args()
    try:
        sides = [int(side) for side in arguments.size.lower().split("x")]
        width, height = sides * 2 if len(sides) == 1 else sides
        if width < 1 or height < 1:
            raise ValueError
    except ValueError:
        parser.error(f"--size {arguments.size}: expected N (square) or WIDTHxHEIGHT, such as 320 or 320x240")
    if arguments.frames < 1:
        parser.error(f"--frames {arguments.frames}: at least one frame")
    return arguments, width, height


def write_atomically(path, write):
    """Writes through `write(temporary_name)`, then renames over `path`."""
    temporary = os.path.join(os.path.dirname(path), "." + os.path.basename(path) + ".partial")
    try:
        if not write(temporary):
            raise RuntimeError(f"cannot write {path}")
        os.replace(temporary, path)
    finally:
        if os.path.exists(temporary):
            os.remove(temporary)


def make_dynamic_object(arguments):
    """The Cornell box's draft field and the ball placed in it."""
    reader = vlfvtk.vtkVLFSceneReader()
    reader.SetFileName(SCENE)
    builder = vlfvtk.vtkLightFieldBuilder()
    builder.SetInputConnection(reader.GetOutputPort())
    builder.SetQualityToDraft()

    ball_mesh = vtkSphereSource()
    ball_mesh.SetRadius(1.0)
    ball_mesh.SetThetaResolution(24)
    ball_mesh.SetPhiResolution(16)
    dynamic = vlfvtk.vtkLightFieldDynamicObject()
    dynamic.SetInputConnection(0, builder.GetOutputPort(1))
    dynamic.SetInputConnection(1, ball_mesh.GetOutputPort())
    dynamic.SetScale(BALL_RADIUS)
    dynamic.UseColorOn()
    dynamic.SetColor(0.75, 0.75, 0.75)
    dynamic.SetShadingMode(SHADING.index(arguments.shading))
    dynamic.SetShadowMode(SHADOWS.index(arguments.shadows))
    return builder, dynamic


def make_viewer(builder, dynamic, width, height):
    """The off-screen viewer of the box with the ball's shadow and bounce, and
    the list its window's errors go to."""
    viewer = vlfvtk.vtkLightFieldViewer()
    viewer.SetMeshConnection(dynamic.GetOutputPort(1))
    viewer.SetFieldConnection(builder.GetOutputPort(1))
    viewer.SetShowStatus(False)
    window = viewer.GetRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetSize(width, height)
    # The window's errors (no OpenGL context, say) end the script before a
    # frame is written rather than leave pictures of nothing.
    errors = []

    @calldata_type(VTK_STRING)
    def keep_error(caller, event, message):
        errors.append(message.strip().split("): ", 1)[-1])

    window.AddObserver("ErrorEvent", keep_error)
    camera = viewer.GetRenderer().GetActiveCamera()
    camera.SetPosition(CAMERA_POSITION)
    camera.SetFocalPoint(CAMERA_FOCAL_POINT)
    camera.SetViewUp(0.0, 1.0, 0.0)
    camera.SetViewAngle(CAMERA_VIEW_ANGLE)
    return viewer, errors


def add_ball(viewer, dynamic):
    """The ball drawn in its own radiance, tone-mapped."""
    colours = vlfvtk.vtkLightFieldToneMap()
    colours.SetInputConnection(dynamic.GetOutputPort(0))
    mapper = vtkPolyDataMapper()
    mapper.SetInputConnection(colours.GetOutputPort())
    mapper.SetScalarModeToUsePointFieldData()
    mapper.SelectColorArray("srgb")
    mapper.SetColorModeToDirectScalars()
    ball = vtkActor()
    ball.SetMapper(mapper)
    ball.GetProperty().LightingOff()
    viewer.GetRenderer().AddActor(ball)


def frame_writer(window):
    """A function that writes the window's frame to a PNG file name."""
    grab = vtkWindowToImageFilter()
    grab.SetInput(window)
    grab.SetInputBufferTypeToRGB()
    grab.ReadFrontBufferOff()
    png = vtkPNGWriter()
    png.SetInputConnection(grab.GetOutputPort())

    def write_png(name):
        grab.Modified()
        png.SetFileName(name)
        png.Write()
        return png.GetErrorCode() == 0

    return write_png


def animate(arguments, viewer, errors, dynamic):
    """Each frame along the path written; the energy table's header and rows."""
    write_png = frame_writer(viewer.GetRenderWindow())
    header = None
    rows = []
    for frame in range(arguments.frames):
        angle = 2.0 * math.pi * frame / arguments.frames
        point = (PATH_CENTRE[0] + PATH_RADIUS * math.cos(angle), PATH_CENTRE[1] + PATH_RADIUS * math.sin(angle),
                 PATH_CENTRE[2])
        dynamic.SetTranslation(point)
        viewer.Render()
        if errors:
            sys.exit(f"cannot draw the frames: {errors[0]}")
        os.makedirs(arguments.output, exist_ok=True)
        write_atomically(os.path.join(arguments.output, f"frame_{frame:04d}.png"), write_png)
        energy = dynamic.GetEnergy()
        names = [energy.GetColumnName(c) for c in range(energy.GetNumberOfColumns())]
        if header is None:
            header = ["frame", "x", "y", "z"] + names
        rows.append([str(frame)] + [repr(v) for v in point] +
                    [repr(energy.GetValue(0, c).ToDouble()) for c in range(len(names))])
        print(f"frame {frame}: object update {dynamic.GetLastUpdateTime():.0f} ms")
    return header, rows


def main():
    arguments, width, height = parse_arguments()
    builder, dynamic = make_dynamic_object(arguments)
    viewer, errors = make_viewer(builder, dynamic, width, height)
    add_ball(viewer, dynamic)
    header, rows = animate(arguments, viewer, errors, dynamic)

    def write_csv(name):
        with open(name, "w") as table:
            table.write(",".join(header) + "\n")
            for row in rows:
                table.write(",".join(row) + "\n")
        return True

    write_atomically(os.path.join(arguments.output, "energy.csv"), write_csv)
    print(f"wrote {arguments.frames} frames and energy.csv to {arguments.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
