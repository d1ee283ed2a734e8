// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
// The "Dual Visibility Volume" display's data histograms (its DataHistograms property): each
// modality's voxel count per bin of its visibility histogram, added to the published table as
// "<N> voxels". Counted once per change of the data or the bins, not per render. With several
// MPI ranks the CT's pieces are counted where they lie and added up on the first rank (the
// PET, whole on every rank, is counted there alone).
#ifndef dualvisDataHistograms_h
#define dualvisDataHistograms_h

#include "dualvisDataHistogram.h"

#include <vtkSmartPointer.h>

class vtkDataArray;
class vtkImageData;
class vtkMultiProcessController;
class vtkTable;

namespace dualvis
{

class DataHistograms
{
public:
  /// One modality's image as this process holds it: a piece of @a WholeExtent, or all of it.
  struct Modality
  {
    vtkImageData* Image = nullptr;
    vtkDataArray* Scalars = nullptr;
    const int* WholeExtent = nullptr;
    bool CountHere = true; ///< false where another rank counts this image (a replica)
  };

  /// @a table with a "<N> voxels" column per modality of its "<N> value" columns, in order
  /// (@a modalities[0] the first), or with the field "DataHistogramsNote" saying why a column
  /// is missing. With @a ranks of several processes it is collective: every rank calls it
  /// (with or without data), and the columns are on the first rank's table.
  vtkSmartPointer<vtkTable> Add(
    vtkTable* table, const Modality modalities[2], vtkMultiProcessController* ranks);

private:
  DataHistogramCache Caches[2];
};

} // namespace dualvis

#endif
