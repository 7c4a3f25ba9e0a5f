"""The plugin in ParaView itself, through `vlf pvbatch` (label paraview):

    vlf pvbatch test_pvbatch.py DATA_DIR FIELD OUT_DIR

FIELD is the Cornell box's draft field saved by `vlf build`; each reader and
filter runs in ParaView's own pipeline and its output's type, arrays and
values are checked; OUT_DIR/paraview-pvbatch.png is the lit field in vlf's
canonical view, for regression_compare to compare with its baseline.
Exit status 1 when any check fails, each failure printed.
"""
import math
import os
import shutil
import sys

from paraview import servermanager, simple

import vlfparaview

data_dir, field_file, out_dir = sys.argv[1:4]
scenes = os.path.join(data_dir, "scenes")
os.makedirs(out_dir, exist_ok=True)
failures = []


def check(condition, what):
    print(("ok:   " if condition else "FAIL: ") + what)
    if not condition:
        failures.append(what)
    return condition


def fetch(source, port=0):
    return servermanager.Fetch(source, idx=port)


def array_range(data, name, component, cells=False):
    attributes = data.GetCellData() if cells else data.GetPointData()
    array = attributes.GetArray(name)
    return array.GetRange(component) if array else None


# The plugin is loaded from PV_PLUGIN_PATH, as `vlf pvbatch` sets it.
for proxy in ("VLFSceneReader", "VLFFieldReader", "VLFFieldBuilder", "VLFProbe", "VLFSlice", "VLFEnergy",
              "VLFDynamicObject", "VLFToneMap"):
    check(hasattr(simple, proxy), "the plugin gives paraview.simple." + proxy)

# Scene reader: the OBJ, and the same scene through ParaView's XML writer as
# .vtp, read back by vlf's reader (its helper process, found beside the plugin).
cornell_obj = os.path.join(scenes, "cornell-box.obj")
scene = simple.VLFSceneReader(FileName=cornell_obj)
scene_data = fetch(scene)
check(scene_data.IsA("vtkPolyData") and scene_data.GetNumberOfCells() > 0, "the scene reader gives triangles")
for name in ("reflectance", "emission"):
    check(scene_data.GetCellData().GetArray(name) is not None, "the scene has the cell array " + name)
vtp = os.path.join(out_dir, "cornell-box.vtp")
simple.SaveData(vtp, proxy=scene)
vtp_data = fetch(simple.VLFSceneReader(FileName=vtp))
check(vtp_data.GetNumberOfCells() == scene_data.GetNumberOfCells(),
      "the .vtp scene reads back with its %d triangles (got %d)" % (scene_data.GetNumberOfCells(),
                                                                    vtp_data.GetNumberOfCells()))

# Field reader, as File > Open does it: the scene is the .obj of the field's
# name beside it; and with SceneFileName given instead.
field_dir = os.path.join(out_dir, "field")
os.makedirs(field_dir, exist_ok=True)
opened = os.path.join(field_dir, "cornell-box.vdb")
shutil.copy(field_file, opened)
for extension in (".obj", ".mtl"):
    shutil.copy(os.path.join(scenes, "cornell-box" + extension), field_dir)
reader = simple.OpenDataFile(opened)
check(reader is not None and reader.GetXMLName() == "VLFFieldReader", "File > Open of a .vdb uses VLFFieldReader")
mesh = fetch(reader, 0)
check(mesh.IsA("vtkPolyData") and mesh.GetNumberOfCells() > 0, "the field reader's port 0 is the element mesh")
for name in ("radiance_front", "radiance_back", "irradiance_front", "element_id", "triangle_id"):
    check(mesh.GetCellData().GetArray(name) is not None, "the element mesh has the cell array " + name)
check(mesh.GetPointData().GetArray("radiance") is not None, "the element mesh has the point array radiance")
check(reader.GetDataInformation(1).GetDataClassName() == "vtkDataObject",
      "ParaView sees the field port as a plain data object (got %s)" % reader.GetDataInformation(1).GetDataClassName())
named = simple.VLFFieldReader(FileName=field_file, SceneFileName=cornell_obj)
check(fetch(named, 0).GetNumberOfPoints() == mesh.GetNumberOfPoints(), "SceneFileName gives the same element mesh")

# Builder: the same preset as the saved field (draft) gives the same light.
builder = simple.VLFFieldBuilder(Input=scene, Quality="Draft")
client = builder.GetClientSideObject()
progress = []
client.AddObserver("ProgressEvent", lambda algorithm, event: progress.append(algorithm.GetProgress()))
built = fetch(builder, 0)
check(len(progress) > 2 and progress[-1] == 1.0 and progress == sorted(progress),
      "the builder reports rising progress up to 1 (%d events)" % len(progress))
saved, rebuilt = mesh.GetCellData().GetArray("radiance_front"), built.GetCellData().GetArray("radiance_front")
worst = max(abs(saved.GetComponent(i, c) - rebuilt.GetComponent(i, c))
            for i in range(saved.GetNumberOfTuples()) for c in range(3)) if saved.GetNumberOfTuples() == \
    rebuilt.GetNumberOfTuples() else math.inf
check(worst == 0.0, "the builder's draft field is the saved one, element for element (largest difference %g)" % worst)

# Abort: a progress observer that sets AbortExecute stops the build, which
# leaves its outputs empty.
aborting = simple.VLFFieldBuilder(Input=scene, Quality="Draft", Resolution=48)
aborting_client = aborting.GetClientSideObject()
aborting_client.AddObserver("ProgressEvent", lambda algorithm, event: algorithm.SetAbortExecute(1))
check(fetch(aborting, 0).GetNumberOfCells() == 0, "an aborted build leaves an empty element mesh")

# Probe: in the furnace (Le 1, rho 0.5) the radiance is 2 in every direction.
furnace = simple.VLFFieldBuilder(Input=simple.VLFSceneReader(FileName=os.path.join(scenes, "furnace.obj")),
                                 Quality="Draft", Tolerance=1e-6)
probe = simple.VLFProbe(Input=simple.OutputPort(furnace, 1), Point=[0.5, 0.5, 0.5], Radius=0.25, ImageHeight=16)
sphere, latlong = fetch(probe, 0), fetch(probe, 1)
check(sphere.IsA("vtkPolyData") and sphere.GetNumberOfPoints() == 300,
      "the probe's sphere has a point per direction (300, got %d)" % sphere.GetNumberOfPoints())
for c in range(3):
    low, high = array_range(sphere, "incoming_radiance", c)
    check(abs(low - 2.0) < 0.01 and abs(high - 2.0) < 0.01,
          "the furnace probe reads 2 in every direction, channel %d: %.5f..%.5f" % (c, low, high))
check(latlong.IsA("vtkImageData") and latlong.GetDimensions()[:2] == (32, 16), "the lat-long image is 32 x 16")
low, high = array_range(latlong, "incoming_radiance", 0)
check(abs(low - 2.0) < 0.01 and abs(high - 2.0) < 0.01, "the lat-long image reads 2: %.5f..%.5f" % (low, high))

# Slice: the subfield nearest +z, at the first crossing.
slice_ = simple.VLFSlice(Input=simple.OutputPort(reader, 1), DirectionNear=[0, 0, 1], CrossingIndex=0)
image = fetch(slice_)
check(image.IsA("vtkImageData") and image.GetDimensions()[:2] == (64, 64),
      "the slice is the draft subfield's 64 x 64 rays (got %s)" % (image.GetDimensions(),))
for name in ("radiance", "radiance_reverse", "depth", "element", "crossings"):
    check(image.GetPointData().GetArray(name) is not None, "the slice has the point array " + name)
check(array_range(image, "crossings", 0)[1] >= 2, "rays along +z cross the box at least twice")
check(array_range(image, "radiance", 0)[1] > 0.0, "the first crossings leave light along +z")

# Energy: the ledger balances, and ParaView's line chart shows it.
energy = simple.VLFEnergy(Input=simple.OutputPort(reader, 1))
table = fetch(energy)
columns = [table.GetColumnName(i) for i in range(table.GetNumberOfColumns())]
check(columns == ["iteration", "emitted", "absorbed", "escaped", "unshot", "quadrature", "residual"],
      "the energy table's columns: %s" % columns)
last = table.GetNumberOfRows() - 1
value = {name: table.GetValueByName(last, name).ToDouble() for name in columns}
balance = value["emitted"] - value["absorbed"] - value["escaped"] - value["unshot"] - value["quadrature"]
check(table.GetNumberOfRows() > 1 and abs(balance) < 1e-6 * value["emitted"],
      "emitted = absorbed + escaped + unshot + quadrature at the last of %d iterations (off by %g)"
      % (table.GetNumberOfRows(), balance))
chart = simple.CreateView("XYChartView")
line = simple.Show(energy, chart)
check(line.GetXMLName() == "XYChartRepresentation", "the energy table shows in the line chart")

# Dynamic object: a ball moved across the box; its light, its shadow, the ledger.
ball = simple.Sphere(Radius=60, ThetaResolution=16, PhiResolution=12)
placed = simple.VLFDynamicObject(Input=simple.OutputPort(reader, 1), Object=ball, ShadingMode="Field",
                                 ShadowMode="Field")
floor_radiance = []
for x in (180.0, 380.0):
    placed.Transform.Translate = [x, 90.0, 250.0]
    obj, elements, ledger = fetch(placed, 0), fetch(placed, 1), fetch(placed, 2)
    bounds = obj.GetBounds()
    check(abs((bounds[0] + bounds[1]) / 2 - x) < 1.0, "the ball is where the transform puts it (x %g)" % x)
    check(obj.GetPointData().GetArray("radiance") is not None and array_range(obj, "radiance", 1)[1] > 0.0,
          "the ball is lit")
    check(elements.GetCellData().GetArray("radiance_change_front") is not None,
          "the element mesh carries the ball's change")
    imbalance = ledger.GetValueByName(0, "imbalance").ToDouble()
    check(imbalance < 1e-6, "the coupled ledger balances (%g)" % imbalance)
    floor_radiance.append(array_range(elements, "radiance_change_front", 1, cells=True)[0])
check(all(low < 0.0 for low in floor_radiance), "the ball darkens some element wherever it is")

# The lit field in vlf's canonical view, for the screenshot's baseline.
view = simple.CreateView("RenderView")
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [0.0, 0.0, 0.0]
vlfparaview.show_lit(reader, view)
vlfparaview.set_camera(view, (278, 273, -800), (278, 273, 0), (0, 1, 0), 39.3077)
screenshot = os.path.join(out_dir, "paraview-pvbatch.png")
simple.SaveScreenshot(screenshot, view, ImageResolution=[200, 200])
check(os.path.getsize(screenshot) > 0, "wrote " + screenshot)

# pvbatch crashes on sys.exit while it tears down; an exception ends it with status 1.
if failures:
    raise AssertionError("%d checks failed" % len(failures))
