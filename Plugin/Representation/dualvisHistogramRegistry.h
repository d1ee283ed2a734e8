// Hands the histogram table from the representation that renders a CT to the "Visibility
// Histograms" source placed on the same CT, within one process (builtin mode or a single
// pvserver). Keyed by the CT's output port, which ParaView gives to both.
#ifndef dualvisHistogramRegistry_h
#define dualvisHistogramRegistry_h

#include <vtkSmartPointer.h>

class vtkAlgorithmOutput;
class vtkTable;

namespace dualvis
{

class HistogramRegistry
{
public:
  /// Stores a copy of @a table as the latest histograms of the CT at @a key.
  static void Publish(vtkAlgorithmOutput* key, vtkTable* table);
  /// The latest histograms of the CT at @a key, or null if none was rendered.
  static vtkSmartPointer<vtkTable> Lookup(vtkAlgorithmOutput* key);
  /// Forgets the CT at @a key (its representation is gone).
  static void Withdraw(vtkAlgorithmOutput* key);
};

} // namespace dualvis

#endif
