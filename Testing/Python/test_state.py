"""pvpython: a state file with the Dual Visibility Volume representation, both transfer
functions, the ROI box and a clip plane reloads to the same image and the same histograms."""
import os

from paraview import simple

from dualvisibility import pv
import dualvis_pvtest as t

pv.load_plugin()
phantom = t.phantom_pipeline()
view = t.render_view()
display = pv.show_pair(simple.OutputPort(phantom, 0), simple.OutputPort(phantom, 1), view)
t.front_camera(view)
pv.set_pet_ramp(display, threshold=3.0, peak=12.0)
pv.set_roi_box(display, centre=(-100, -25, 160), size=(140, 140, 160), rotation=(0, 0, 20))
pv.set_clip_plane(display, 2, origin=(0, 0, 700), normal=(0, 0, -1))
saved = pv.histograms(display, view)
image_saved = t.screenshot(view, "state_saved")
state = os.path.join(t.OUTPUT, "dualvisibility_state.pvsm")
simple.SaveState(state)

simple.ResetSession()
pv.load_plugin()
simple.LoadState(state)
view = simple.GetActiveViewOrCreate("RenderView")
view.ViewSize = [240, 320]
loaded_ct = simple.FindSource("PETCTPhantom1")
t.check(loaded_ct is not None, "the phantom is in the state")
display = simple.GetDisplayProperties(loaded_ct, view)
t.check(display.Representation == "Dual Visibility Volume", "representation after load: %s"
        % display.Representation)
t.check(display.UseROI == 1 and list(display.ROIRotation) == [0, 0, 20], "ROI box after load")
t.check(display.UseClipPlane2 == 1, "clip plane after load")
loaded = pv.histograms(display, view)
image_loaded = t.screenshot(view, "state_loaded")
error = t.image_difference(image_saved, image_loaded)
print("image difference after reload: %g" % error)
t.check(error == 0.0, "the reloaded image differs (%g)" % error)
for name in ("CT visibility", "PET visibility"):
    t.check(loaded[name] == saved[name], "%s differs after reload (%g vs %g)"
            % (name, sum(loaded[name]), sum(saved[name])))
t.check(sum(saved["PET visibility"]) > 0, "nothing was counted in the ROI")
t.finish("test_state")
