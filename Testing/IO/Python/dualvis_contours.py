# SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
# SPDX-License-Identifier: BSD-3-Clause
"""What the structure-set tests work out themselves, to hold the reader to: the contours' own
volume from their points (shoelace area per plane x the median gap between planes), and the
volume a label map gives a label."""
import collections

import numpy
from vtkmodules.util.numpy_support import vtk_to_numpy

ContourVolume = collections.namedtuple("ContourVolume", "ml gap planes contours")


def contour_volume(contours):
    """The volume of closed polylines (one per contour, the first point repeated last) in
    planes of constant z: the sum of their shoelace areas x the median gap between planes."""
    points = vtk_to_numpy(contours.GetPoints().GetData())
    lines = contours.GetLines()
    ids = vtk_to_numpy(lines.GetConnectivityArray())
    offsets = vtk_to_numpy(lines.GetOffsetsArray())
    area_by_z = {}
    for c in range(lines.GetNumberOfCells()):
        xyz = points[ids[offsets[c]:offsets[c + 1] - 1]]  # the repeated first point left out
        x, y = xyz[:, 0], xyz[:, 1]
        area = 0.5 * abs(numpy.dot(x, numpy.roll(y, -1)) - numpy.dot(numpy.roll(x, -1), y))
        z = round(float(xyz[0, 2]), 2)
        area_by_z[z] = area_by_z.get(z, 0.0) + area
    gap = float(numpy.median(numpy.diff(sorted(area_by_z))))
    return ContourVolume(sum(area_by_z.values()) * gap / 1000.0, gap, len(area_by_z),
                         lines.GetNumberOfCells())


def label_volume_ml(labels, value=1):
    """The volume of the points of `labels` (image data, a "Label" array) holding `value`."""
    spacing = labels.GetSpacing()
    count = int((vtk_to_numpy(labels.GetPointData().GetArray("Label")) == value).sum())
    return count * spacing[0] * spacing[1] * spacing[2] / 1000.0
