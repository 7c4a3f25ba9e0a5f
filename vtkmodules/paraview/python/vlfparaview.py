"""vlf in ParaView's Python (paraview.simple), with the VLFLightField plugin
loaded (`vlf pvpython`, `vlf pvbatch` and `vlf paraview` load it and put this
module on the path).

A field's element mesh is shown as vlf's PNG files show it: its radiance
through the vlf tone map (VLFToneMap, 8-bit sRGB), the colours used as they
are (MapScalars off) and no lighting of ParaView's own, since the radiance is
already the light leaving each surface.
"""
import os

from paraview import simple


def show_lit(source, view, port=0, exposure=0.0, array="radiance"):
    """Shows output `port` of `source` (an element mesh, or anything with a
    radiance point `array`) tone-mapped in `view`; returns the tone map and
    its display."""
    tone = simple.VLFToneMap(Input=simple.OutputPort(source, port), Radiance=["POINTS", array], Exposure=exposure)
    display = simple.Show(tone, view)
    simple.ColorBy(display, ("POINTS", "srgb"))
    display.MapScalars = 0
    display.Ambient = 1.0
    display.Diffuse = 0.0
    display.Specular = 0.0
    return tone, display


def open_file(path, view):
    """Opens `path` in `view`: a .vdb field (its scene beside it) lit, a .obj
    or .vtp scene, anything else with ParaView's own reader."""
    extension = os.path.splitext(path)[1].lower()
    name = os.path.basename(path)
    if extension == ".vdb":
        reader = simple.VLFFieldReader(registrationName=name, FileName=path)
        reader.UpdatePipeline()
        show_lit(reader, view)
    elif extension in (".obj", ".vtp"):
        reader = simple.VLFSceneReader(registrationName=name, FileName=path)
        simple.Show(reader, view)
    else:
        reader = simple.OpenDataFile(path)
        simple.Show(reader, view)
    return reader


def set_camera(view, eye, at, up, fov):
    """vlf's pinhole camera (render/camera.h): eye, look-at point, up, vertical
    field of view in degrees."""
    view.CameraPosition = list(eye)
    view.CameraFocalPoint = list(at)
    view.CameraViewUp = list(up)
    view.CameraViewAngle = fov
    view.CameraParallelProjection = 0
