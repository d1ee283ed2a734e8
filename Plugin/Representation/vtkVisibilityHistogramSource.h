/**
 * @class   vtkVisibilityHistogramSource
 * @brief   the visibility histograms of the "Dual Visibility Volume" that shows its input
 *
 * Placed on the CT source that a render view shows with the "Dual Visibility Volume"
 * representation, it outputs that representation's latest histogram table (the contract of
 * dualvisHistogramTable.h), for chart views and pvpython. Its MTime follows the published
 * table, so an update after a render brings the new histograms; GetNeedsUpdate() serves
 * ParaView's LiveSource polling, which redraws the charts after every render without Apply.
 *
 * Before anything was rendered, or where the table is invalid, the output is empty and field
 * data "InvalidReason" says why. Rows come from the first process only.
 *
 * @sa vtkDualVisibilityVolumeRepresentation
 */
#ifndef vtkVisibilityHistogramSource_h
#define vtkVisibilityHistogramSource_h

#include "DualVisibilityRepresentationModule.h"
#include "vtkTableAlgorithm.h"

class DUALVISIBILITYREPRESENTATION_EXPORT vtkVisibilityHistogramSource : public vtkTableAlgorithm
{
public:
  static vtkVisibilityHistogramSource* New();
  vtkTypeMacro(vtkVisibilityHistogramSource, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// For ParaView's LiveSource: true (and Modified()) when newer histograms were rendered.
  bool GetNeedsUpdate();

  vtkMTimeType GetMTime() override;

protected:
  vtkVisibilityHistogramSource() = default;
  ~vtkVisibilityHistogramSource() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  vtkMTimeType ConsumedTableTime = 0;

private:
  vtkVisibilityHistogramSource(const vtkVisibilityHistogramSource&) = delete;
  void operator=(const vtkVisibilityHistogramSource&) = delete;
};

#endif
