#include "vtkSMDualVisibilityRepresentationProxy.h"

#include <vtkCommand.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkSMParaViewPipelineController.h>
#include <vtkSMPropertyHelper.h>
#include <vtkSMProxyManager.h>
#include <vtkSMSessionProxyManager.h>

#include <algorithm>
#include <cstring>

vtkStandardNewMacro(vtkSMDualVisibilityRepresentationProxy);

namespace
{
constexpr const char* PETProperty = "PETInput";
constexpr const char* TimeSourcesProperty = "TimeSources";
} // namespace

vtkSMDualVisibilityRepresentationProxy::~vtkSMDualVisibilityRepresentationProxy()
{
  if (this->TimeKeeper)
  {
    this->TimeKeeper->RemoveObserver(this->TimeKeeperObserver);
  }
  if (this->ProxyManager)
  {
    this->ProxyManager->RemoveObserver(this->ProxyManagerObserver);
  }
}

void vtkSMDualVisibilityRepresentationProxy::CreateVTKObjects()
{
  if (this->ObjectsCreated)
  {
    return;
  }
  this->Superclass::CreateVTKObjects();
  if (!this->ObjectsCreated || !this->GetSession())
  {
    return;
  }
  vtkNew<vtkSMParaViewPipelineController> controller;
  this->TimeKeeper = controller->FindTimeKeeper(this->GetSession());
  if (this->TimeKeeper)
  {
    this->TimeSources.clear();
    for (vtkSMProxy* source : this->CurrentTimeSources())
    {
      this->TimeSources.emplace_back(source);
    }
    this->TimeKeeperObserver = this->TimeKeeper->AddObserver(vtkCommand::PropertyModifiedEvent,
      this, &vtkSMDualVisibilityRepresentationProxy::TimeKeeperModified);
  }
  if (vtkSMSessionProxyManager* pxm = this->GetSessionProxyManager())
  {
    this->ProxyManager = pxm;
    this->ProxyManagerObserver = pxm->AddObserver(vtkCommand::UnRegisterEvent, this,
      &vtkSMDualVisibilityRepresentationProxy::ProxyUnRegistered);
  }
}

std::vector<vtkSMProxy*> vtkSMDualVisibilityRepresentationProxy::CurrentTimeSources()
{
  std::vector<vtkSMProxy*> sources;
  if (this->TimeKeeper && this->TimeKeeper->GetProperty(TimeSourcesProperty))
  {
    vtkSMPropertyHelper helper(this->TimeKeeper, TimeSourcesProperty);
    for (unsigned int i = 0; i < helper.GetNumberOfElements(); ++i)
    {
      sources.push_back(helper.GetAsProxy(i));
    }
  }
  return sources;
}

void vtkSMDualVisibilityRepresentationProxy::TimeKeeperModified(
  vtkObject*, unsigned long, void* data)
{
  const char* name = static_cast<const char*>(data);
  if (!name || std::strcmp(name, TimeSourcesProperty) != 0)
  {
    return;
  }
  const std::vector<vtkSMProxy*> now = this->CurrentTimeSources();
  vtkSMProxy* pet = vtkSMPropertyHelper(this, PETProperty).GetAsProxy(0);
  if (pet && std::find(now.begin(), now.end(), pet) == now.end())
  {
    const bool wasThere = std::any_of(this->TimeSources.begin(), this->TimeSources.end(),
      [pet](const vtkWeakPointer<vtkSMProxy>& p) { return p.GetPointer() == pet; });
    if (wasThere)
    {
      // Only the controller's UnRegisterPipelineProxy removes a time source (suppressing one
      // keeps it in the list): the PET is being deleted, and its dependents come next.
      this->DetachPET(pet);
    }
  }
  this->TimeSources.clear();
  for (vtkSMProxy* source : now)
  {
    this->TimeSources.emplace_back(source);
  }
}

void vtkSMDualVisibilityRepresentationProxy::ProxyUnRegistered(
  vtkObject*, unsigned long, void* data)
{
  auto* info = static_cast<vtkSMProxyManager::RegisteredProxyInformation*>(data);
  if (!info || !info->Proxy || info->Type != vtkSMProxyManager::RegisteredProxyInformation::PROXY ||
    !info->GroupName || std::strcmp(info->GroupName, "sources") != 0)
  {
    return;
  }
  if (vtkSMPropertyHelper(this, PETProperty).GetAsProxy(0) == info->Proxy)
  {
    this->DetachPET(info->Proxy);
  }
}

void vtkSMDualVisibilityRepresentationProxy::DetachPET(vtkSMProxy* pet)
{
  vtkSMPropertyHelper(this, PETProperty).Remove(pet);
  this->UpdateVTKObjects();
}

void vtkSMDualVisibilityRepresentationProxy::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TimeKeeper: " << this->TimeKeeper.GetPointer() << "\n";
  os << indent << "TimeSources seen: " << this->TimeSources.size() << "\n";
}
