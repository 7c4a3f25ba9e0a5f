# ParaView's startup script for `vlf paraview FILES`: opens each file named in
# VLF_PARAVIEW_FILES (one absolute path a line) in the render view, then runs
# the Python scripts among them in that order, as ParaView's Python shell
# would.
import os

from paraview import simple

import vlfparaview

paths = [path for path in os.environ.get("VLF_PARAVIEW_FILES", "").split("\n") if path]
view = simple.GetActiveViewOrCreate("RenderView")
for path in paths:
    if not path.endswith(".py"):
        vlfparaview.open_file(path, view)
simple.ResetCamera(view)
simple.Render(view)
for path in paths:
    if path.endswith(".py"):
        with open(path) as script:
            exec(compile(script.read(), path, "exec"), {"__name__": "__main__", "__file__": path})
