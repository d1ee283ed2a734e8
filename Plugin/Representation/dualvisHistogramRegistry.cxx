#include "dualvisHistogramRegistry.h"

#include <vtkAlgorithmOutput.h>
#include <vtkTable.h>

#include <map>
#include <mutex>

namespace dualvis
{
namespace
{
std::mutex& Lock()
{
  static std::mutex lock;
  return lock;
}

std::map<vtkAlgorithmOutput*, vtkSmartPointer<vtkTable>>& Tables()
{
  static std::map<vtkAlgorithmOutput*, vtkSmartPointer<vtkTable>> tables;
  return tables;
}
} // namespace

void HistogramRegistry::Publish(vtkAlgorithmOutput* key, vtkTable* table)
{
  if (!key || !table)
  {
    return;
  }
  auto copy = vtkSmartPointer<vtkTable>::New();
  copy->DeepCopy(table); // a new MTime: consumers see that something changed
  std::lock_guard<std::mutex> guard(Lock());
  Tables()[key] = copy;
}

vtkSmartPointer<vtkTable> HistogramRegistry::Lookup(vtkAlgorithmOutput* key)
{
  std::lock_guard<std::mutex> guard(Lock());
  const auto it = Tables().find(key);
  return it == Tables().end() ? nullptr : it->second;
}

void HistogramRegistry::Withdraw(vtkAlgorithmOutput* key)
{
  std::lock_guard<std::mutex> guard(Lock());
  Tables().erase(key);
}

} // namespace dualvis
