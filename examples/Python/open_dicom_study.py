# SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
# SPDX-License-Identifier: BSD-3-Clause
"""pvpython: open a DICOM PET-CT study with the DualVisibility plugin, CT in HU and PET in SUV
on one world frame (DICOM's patient frame, LPS, mm), and print the SUV factor and geometry.

    pvpython examples/Python/open_dicom_study.py [STUDY] [--plugin PATH]

STUDY is a folder holding PET_wholebody/ and CT_thigh/ (default: ../shared/data/STS_001 beside
the project, the Soft-tissue-Sarcoma study of The Cancer Imaging Archive, CC BY 3.0). The
plugin is DUALVISIBILITY_PLUGIN, else build/lib/paraview-plugins/DualVisibility/DualVisibility.so.
Exits with 125 (a skip for ctest) when the study is absent.
"""
import argparse
import os
import sys

from paraview import servermanager
from paraview.simple import LoadPlugin

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def field(data, name):
    """The first value of field-data array `name` (a number or a string), or None."""
    array = data.GetFieldData().GetAbstractArray(name)
    if array is None or array.GetNumberOfValues() == 0:
        return None
    return array.GetVariantValue(0).ToString() if array.IsA("vtkStringArray") else array.GetVariantValue(0).ToDouble()


def describe(label, data):
    dims = data.GetDimensions()
    spacing = data.GetSpacing()
    bounds = data.GetBounds()
    scalars = data.GetPointData().GetScalars()
    low, high = scalars.GetRange()
    print("%s: %s, %d x %d x %d voxels at %.4f x %.4f x %.4f mm" % (
        label, field(data, "Modality"), dims[0], dims[1], dims[2], spacing[0], spacing[1], spacing[2]))
    print("  world (LPS, mm): x %.2f to %.2f, y %.2f to %.2f, z %.2f to %.2f" % bounds)
    print("  '%s' from %.4g to %.4g %s" % (scalars.GetName(), low, high, field(data, "Units")))
    print("  slice gaps %.4f to %.4f mm (mean %.4f); FrameOfReferenceUID %s" % (
        field(data, "SliceGapMin"), field(data, "SliceGapMax"), field(data, "SliceGapMean"),
        field(data, "FrameOfReferenceUID")))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("study", nargs="?",
                        default=os.path.join(ROOT, "..", "shared", "data", "STS_001"))
    parser.add_argument("--plugin", default=os.environ.get(
        "DUALVISIBILITY_PLUGIN",
        os.path.join(ROOT, "build", "lib", "paraview-plugins", "DualVisibility", "DualVisibility.so")))
    args = parser.parse_args()
    pet_folder = os.path.join(args.study, "PET_wholebody")
    ct_folder = os.path.join(args.study, "CT_thigh")
    if not (os.path.isdir(pet_folder) and os.path.isdir(ct_folder)):
        print("skipped: %s has no PET_wholebody/ and CT_thigh/" % os.path.abspath(args.study))
        return 125

    LoadPlugin(args.plugin, remote=False, ns=globals())
    # File > Open on a folder gives the same reader: "PET-CT DICOM Folder Reader".
    pet = PETCTDICOMFolderReader(FileName=pet_folder)  # noqa: F821 (defined by LoadPlugin)
    pet.SUVNormalization = "Body weight"
    ct = PETCTDICOMFolderReader(FileName=ct_folder)  # noqa: F821
    pet.UpdatePipeline()
    ct.UpdatePipeline()

    # The SUV factor as the Information panel shows it (field data "SUVFactor").
    factor = pet.FieldData["SUVFactor"].GetRange(0)[0]
    print("SUV factor (body weight): %.6e g/ml per Bq/ml" % factor)

    pet_data = servermanager.Fetch(pet)
    ct_data = servermanager.Fetch(ct)
    print("  decay time %.0f s, dose at scan %.4g Bq, scan time from %s" % (
        field(pet_data, "SUVDecayTime"), field(pet_data, "SUVDecayedDose"),
        field(pet_data, "SUVScanTimeSource")))
    describe("PET", pet_data)
    describe("CT", ct_data)
    same = field(pet_data, "FrameOfReferenceUID") == field(ct_data, "FrameOfReferenceUID")
    print("same FrameOfReferenceUID: %s" % same)

    # The PET on the CT's grid, voxel by voxel (the renderer does not need this step).
    on_ct = ResamplePETToCTGrid(Input=pet, CTGrid=ct)  # noqa: F821
    on_ct.UpdatePipeline()
    low, high = on_ct.PointData["SUV"].GetRange()
    print("PET resampled onto the CT grid: SUV %.3f to %.3f (the thigh tumour)" % (low, high))

    # The CT without table and air.
    cleaned = CTBedRemoval(Input=ct)  # noqa: F821
    cleaned.UpdatePipeline()
    body = cleaned.FieldData["BodyVoxelCount"].GetRange(0)[0]
    threshold = cleaned.FieldData["BodyThresholdHU"].GetRange(0)[0]
    print("CT bed removal: threshold %.1f HU, body %d voxels" % (threshold, body))
    return 0 if same and factor > 0 else 1


if __name__ == "__main__":
    sys.exit(main())
