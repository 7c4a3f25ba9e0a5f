"""The Cornell box's light field in ParaView, from a script.

    vlf pvpython pipelines/python/paraview_cornell.py OUTPUT_FOLDER [--quality draft|default|high]
        [--frames N] [--size N]

(or `vlf pvbatch`, the same off screen). With the VLFLightField plugin, in
ParaView's own pipeline: opens data/scenes/cornell-box.obj (VLFSceneReader),
builds its field (VLFFieldBuilder), probes the light arriving at the box's
centre (VLFProbe), slices the subfield looking straight down (VLFSlice),
tabulates the energy ledger (VLFEnergy) and moves a ball (VLFDynamicObject)
along an upright circle in front of the tall block. Writes into
OUTPUT_FOLDER: field.png (the lit field), probe.png (the probe's sphere, as
seen from outside), probe.vti (the lat-long image), slice.vti, energy.csv and
energy.png (ParaView's line chart), frame_0000.png ... (the ball's path).
"""
import argparse
import math
import os

from paraview import simple

import vlfparaview

SCENE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "data", "scenes", "cornell-box.obj")
CAMERA = ((278.0, 273.0, -800.0), (278.0, 273.0, 0.0), (0.0, 1.0, 0.0), 39.3077)
CENTRE = [278.0, 273.0, 279.0]
# The ball's path, as pipelines/python/animate_object.py moves it.
PATH_CENTRE, PATH_RADIUS, BALL_RADIUS = (370.0, 230.0, 130.0), 100.0, 45.0


def parse_arguments():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("output", help="folder for the pictures and tables (created if missing)")
    parser.add_argument("--quality", choices=["draft", "default", "high"], default="draft",
                        help="the field's preset (default draft)")
    parser.add_argument("--frames", type=int, default=8, help="frames along the ball's path (default 8)")
    parser.add_argument("--size", type=int, default=320, help="square picture size in pixels (default 320)")
    arguments = parser.parse_args()
    if arguments.frames < 1:
        parser.error(f"--frames {arguments.frames}: expected at least 1")
    if arguments.size < 16:
        parser.error(f"--size {arguments.size}: expected at least 16")
    return arguments


def render_view(size):
    view = simple.CreateView("RenderView")
    view.ViewSize = [size, size]
    view.OrientationAxesVisibility = 0
    return view


def main():
    arguments = parse_arguments()
    os.makedirs(arguments.output, exist_ok=True)
    output = lambda name: os.path.join(arguments.output, name)
    size = [arguments.size, arguments.size]

    scene = simple.VLFSceneReader(FileName=SCENE)
    builder = simple.VLFFieldBuilder(Input=scene, Quality=arguments.quality.capitalize())
    field = simple.OutputPort(builder, 1)

    view = render_view(arguments.size)
    vlfparaview.show_lit(builder, view)
    vlfparaview.set_camera(view, *CAMERA)
    simple.SaveScreenshot(output("field.png"), view, ImageResolution=size)

    probe = simple.VLFProbe(Input=field, Point=CENTRE, Radius=50.0, ImageHeight=64)
    probe_view = render_view(arguments.size)
    vlfparaview.show_lit(probe, probe_view, array="incoming_radiance")
    simple.ResetCamera(probe_view)
    simple.SaveScreenshot(output("probe.png"), probe_view, ImageResolution=size)
    simple.SaveData(output("probe.vti"), proxy=simple.OutputPort(probe, 1))

    down = simple.VLFSlice(Input=field, DirectionNear=[0.0, -1.0, 0.0], CrossingIndex=0)
    simple.SaveData(output("slice.vti"), proxy=down)

    energy = simple.VLFEnergy(Input=field)
    simple.SaveData(output("energy.csv"), proxy=energy)
    chart = simple.CreateView("XYChartView")
    chart.ViewSize = size
    chart.LeftAxisLogScale = 1
    line = simple.Show(energy, chart)
    line.UseIndexForXAxis = 0
    line.XArrayName = "iteration"
    line.SeriesVisibility = ["absorbed", "escaped", "unshot"]
    simple.SaveScreenshot(output("energy.png"), chart, ImageResolution=size)

    ball = simple.Sphere(Radius=BALL_RADIUS, ThetaResolution=24, PhiResolution=16)
    placed = simple.VLFDynamicObject(Input=field, Object=ball)
    frames = render_view(arguments.size)
    vlfparaview.show_lit(placed, frames, port=1)
    vlfparaview.show_lit(placed, frames, port=0)
    vlfparaview.set_camera(frames, *CAMERA)
    for frame in range(arguments.frames):
        angle = 2.0 * math.pi * frame / arguments.frames
        placed.Transform.Translate = [PATH_CENTRE[0] + PATH_RADIUS * math.cos(angle),
                                      PATH_CENTRE[1] + PATH_RADIUS * math.sin(angle), PATH_CENTRE[2]]
        simple.SaveScreenshot(output("frame_%04d.png" % frame), frames, ImageResolution=size)


main()
