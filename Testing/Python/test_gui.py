"""The real ParaView GUI under Xvfb. pvpython builds the scene (the phantom CT shown with the
Dual Visibility Volume representation and its PET, a ROI box, and a line chart of the
Visibility Histograms beside it) and saves it as a state file; `paraview --state` opens it
with the plugin on PV_PLUGIN_PATH; a screenshot of the whole X screen (ImageMagick's import)
is taken once the window is up, then the GUI is closed. The charts come from
dualvisibility.pv.show_histogram_charts: CT in HU and PET in SUV. The screenshot must show a rendering
and a chart, not an empty window."""
import os
import shutil
import subprocess
import sys
import time

from paraview import simple

from dualvisibility import pv
import dualvis_pvtest as t

pv.load_plugin()
phantom = simple.PETCTPhantom()
layout = simple.CreateLayout("Dual Visibility")
view = simple.CreateRenderView()
simple.AssignViewToLayout(view=view, layout=layout, hint=0)
view.OrientationAxesVisibility = 0
display = pv.show_pair(simple.OutputPort(phantom, 0), simple.OutputPort(phantom, 1), view)
view.CameraPosition = [0, -2000, 458]
view.CameraFocalPoint = [0, 0, 458]
view.CameraViewUp = [0, 0, 1]
pv.set_roi_box(display, centre=(-100, -25, 160), size=(140, 140, 160))
columns = pv.histograms(display, view)
t.check(sum(columns["PET visibility"]) > 0, "no PET visibility in the ROI box")

layout.SplitHorizontal(0, 0.5)
charts = pv.show_histogram_charts(display, layout)
t.check(len(charts) == 2, "two charts")
t.check(charts[1].BottomAxisTitle == "PET (SUV)", "PET chart axis: %s" % charts[1].BottomAxisTitle)
t.check(pv.histogram_source(display).GetDataInformation().GetNumberOfRows() == 256,
        "the chart source has no rows")
state = os.path.join(t.OUTPUT, "gui_check.pvsm")
simple.SaveState(state)

shot = os.path.join(t.OUTPUT, "gui_check.png")
if os.path.exists(shot):
    os.remove(shot)
env = dict(os.environ)
env["PV_PLUGIN_PATH"] = os.path.dirname(pv.plugin_path())
# A fresh settings folder without the modal welcome dialog, which would block the state load.
config = os.path.join(t.OUTPUT, "gui_config")
os.makedirs(os.path.join(config, "ParaView"), exist_ok=True)
with open(os.path.join(config, "ParaView", "ParaView-UserSettings.json"), "w") as f:
    f.write('{ "settings" : { "GeneralSettings" : { "ShowWelcomeDialog" : 0 } } }')
with open(os.path.join(config, "ParaView", "ParaView5.11.0.ini"), "w") as f:
    f.write("[General]\nGeneralSettings.ShowWelcomeDialog=0\n")
env["XDG_CONFIG_HOME"] = config
gui = subprocess.Popen([shutil.which("paraview") or "paraview", "--state=" + state], env=env,
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
try:
    # Wait for ParaView's main window, then for the state's views to draw.
    deadline = time.time() + 90
    up = False
    while time.time() < deadline and gui.poll() is None:
        tree = subprocess.run(["xwininfo", "-root", "-tree"], capture_output=True, text=True).stdout
        if "ParaView" in tree:
            up = True
            break
        time.sleep(1)
    t.check(up, "the ParaView window did not appear")
    time.sleep(25)
    subprocess.run(["import", "-window", "root", shot], check=False, timeout=60)
finally:
    gui.terminate()
    try:
        out, _ = gui.communicate(timeout=20)
    except subprocess.TimeoutExpired:
        gui.kill()
        out, _ = gui.communicate()
print((out or "")[-1500:])

if t.check(os.path.exists(shot), "no screenshot"):
    from vtkmodules.vtkIOImage import vtkPNGReader
    reader = vtkPNGReader()
    reader.SetFileName(shot)
    reader.Update()
    image = reader.GetOutput()
    dims = image.GetDimensions()
    scalars = image.GetPointData().GetScalars()
    colours = set()
    for y in range(0, dims[1], 5):
        for x in range(0, dims[0], 5):
            colours.add(tuple(int(scalars.GetComponent(y * dims[0] + x, c)) for c in range(3)))
    print("screenshot %s: %d x %d, %d distinct colours" % (shot, dims[0], dims[1], len(colours)))
    t.check(len(colours) > 200, "the screenshot looks empty (%d colours)" % len(colours))
t.finish("test_gui")
