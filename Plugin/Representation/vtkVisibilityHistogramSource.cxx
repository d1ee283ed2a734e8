#include "vtkVisibilityHistogramSource.h"

#include "dualvisHistogramRegistry.h"

#include <vtkDataObject.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkMultiProcessController.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkStringArray.h>
#include <vtkTable.h>

#include <algorithm>

vtkStandardNewMacro(vtkVisibilityHistogramSource);

int vtkVisibilityHistogramSource::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObject");
  return 1;
}

vtkMTimeType vtkVisibilityHistogramSource::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->GetNumberOfInputConnections(0) > 0)
  {
    if (vtkTable* table = dualvis::HistogramRegistry::Lookup(this->GetInputConnection(0, 0)))
    {
      t = std::max(t, table->GetMTime());
    }
  }
  return t;
}

bool vtkVisibilityHistogramSource::GetNeedsUpdate()
{
  if (this->GetNumberOfInputConnections(0) == 0)
  {
    return false;
  }
  vtkTable* table = dualvis::HistogramRegistry::Lookup(this->GetInputConnection(0, 0));
  if (table && table->GetMTime() != this->ConsumedTableTime)
  {
    this->Modified();
    return true;
  }
  return false;
}

int vtkVisibilityHistogramSource::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkTable* output = vtkTable::GetData(outputVector, 0);
  output->Initialize();
  auto* controller = vtkMultiProcessController::GetGlobalController();
  if (controller && controller->GetLocalProcessId() > 0)
  {
    return 1; // chart views append the rows of every rank: only the first one speaks
  }
  vtkTable* table = dualvis::HistogramRegistry::Lookup(this->GetInputConnection(0, 0));
  if (!table)
  {
    vtkNew<vtkStringArray> why;
    why->SetName("InvalidReason");
    why->InsertNextValue("nothing rendered yet: show the input with the Dual Visibility Volume "
                         "representation in a render view");
    output->GetFieldData()->AddArray(why);
    return 1;
  }
  this->ConsumedTableTime = table->GetMTime();
  output->ShallowCopy(table);
  return 1;
}

void vtkVisibilityHistogramSource::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ConsumedTableTime: " << this->ConsumedTableTime << "\n";
}
