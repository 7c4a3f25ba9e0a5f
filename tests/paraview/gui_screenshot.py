# Run by `vlf paraview FIELD --dr gui_screenshot.py` in ParaView's window once
# the field is open (regression_compare paraview): the render view in vlf's
# canonical Cornell box view, 200x200 on black without the orientation axes,
# saved as VLF_SCREENSHOT; then ParaView is ended (it has no Python call to
# quit its window).
import os

from paraview import simple

import vlfparaview

view = simple.GetActiveView()
view.OrientationAxesVisibility = 0
view.UseColorPaletteForBackground = 0
view.Background = [0.0, 0.0, 0.0]
vlfparaview.set_camera(view, (278, 273, -800), (278, 273, 0), (0, 1, 0), 39.3077)
simple.SaveScreenshot(os.environ["VLF_SCREENSHOT"], view, ImageResolution=[200, 200])
os._exit(0)
