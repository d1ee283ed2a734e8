# SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
# SPDX-License-Identifier: BSD-3-Clause
"""Visibility-guided transfer-function sweep on the PET-CT phantom, in pvpython with the
ParaView plugin: for a list of PET opacity ramps and CT windows, render, read both visibility
histograms, and report how much of the visible PET inside a ROI box around the thigh sarcoma
is lesion-range uptake (SUV 4 to 15), with the total CT visibility. Prints a table and writes
tf_sweep.csv and tf_sweep.png.

    PYTHONPATH=build/lib/python3/site-packages xvfb-run -a pvpython examples/Python/tf_sweep.py [out]
"""
import os
import sys

from paraview import simple

from dualvisibility import pv

folder = sys.argv[1] if len(sys.argv) > 1 else "out"
os.makedirs(folder, exist_ok=True)
pv.load_plugin()
phantom = simple.PETCTPhantom()
view = simple.CreateRenderView()
view.ViewSize = [400, 600]
view.OrientationAxesVisibility = 0
display = pv.show_pair(simple.OutputPort(phantom, 0), simple.OutputPort(phantom, 1), view)
view.CameraPosition = [0, -2000, 458]
view.CameraFocalPoint = [0, 0, 458]
view.CameraViewUp = [0, 0, 1]
view.CameraViewAngle = 30
pv.set_roi_box(display, centre=(-100, -25, 160), size=(140, 140, 160))

settings = []
for threshold, peak in ((1.0, 6.0), (2.0, 10.0), (3.0, 10.0), (4.0, 12.0), (6.0, 15.0)):
    for level, width in ((40.0, 400.0), (300.0, 1500.0)):
        settings.append({"pet_threshold": threshold, "pet_peak": peak,
                         "ct_level": level, "ct_width": width})
rows = pv.sweep(display, settings, pet_range=(4.0, 15.0),
                csv_path=os.path.join(folder, "tf_sweep.csv"),
                plot_path=os.path.join(folder, "tf_sweep.png"))

print("%-10s %-8s %-9s %-9s %-22s %-12s %-12s" % ("PET thr", "PET peak", "CT level", "CT width",
      "PET SUV 4-15 share", "CT total", "PET total"))
for row in rows:
    print("%-10g %-8g %-9g %-9g %-22.4f %-12.2f %-12.2f" % (
        row["pet_threshold"], row["pet_peak"], row["ct_level"], row["ct_width"],
        row["pet_visible_fraction_in_range"], row["ct_total_visibility"],
        row["pet_total_visibility"]))
simple.SaveScreenshot(os.path.join(folder, "tf_sweep_view.png"), view)
print("wrote %s/tf_sweep.csv, tf_sweep.png, tf_sweep_view.png" % folder)
