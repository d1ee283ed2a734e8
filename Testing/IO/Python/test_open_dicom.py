# SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
# SPDX-License-Identifier: BSD-3-Clause
"""pvpython: pv.open_dicom names the readers of the real STS_001 study by what they read
(paraview.simple called them PETCTDICOMFolderReader1 and 2). Exits 125 (skipped) where the
data is absent."""
import os
import sys

from paraview import simple

from dualvisibility import pv

study = os.path.join(os.environ.get("DUALVISIBILITY_DATA_DIR", ""), "STS_001")
if not os.path.isdir(os.path.join(study, "PET_wholebody")):
    print("skipped: the STS_001 study is not at %s" % study)
    sys.exit(125)
pv.load_plugin()
pet = pv.open_dicom(os.path.join(study, "PET_wholebody"))
ct = pv.open_dicom(os.path.join(study, "CT_thigh"))
names = {source: name for (name, _), source in simple.GetSources().items()}
print("reader names: %r, %r" % (names[pet], names[ct]))
failures = []
if not names[pet].startswith("PET"):
    failures.append("the PET reader is called %r" % names[pet])
if not names[ct].startswith("CT"):
    failures.append("the CT reader is called %r" % names[ct])
if names[pet] == "PET" or names[ct] == "CT":
    failures.append("no series description in the names: %r, %r" % (names[pet], names[ct]))
renamed = pv.open_dicom(os.path.join(study, "CT_thigh"), name="thigh CT")
if {source: name for (name, _), source in simple.GetSources().items()}[renamed] != "thigh CT":
    failures.append("open_dicom(name=...) did not name the reader")
for failure in failures:
    print("FAILED: " + failure)
sys.exit(1 if failures else 0)
