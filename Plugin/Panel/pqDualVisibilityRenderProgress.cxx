// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pqDualVisibilityRenderProgress.h"

#include <pqApplicationCore.h>
#include <pqProgressManager.h>
#include <pqRenderView.h>
#include <pqServerManagerModel.h>

#include <vtkCommand.h>
#include <vtkEventQtSlotConnect.h>
#include <vtkSMPropertyHelper.h>
#include <vtkSMProxy.h>
#include <vtkSMViewProxy.h>

//-----------------------------------------------------------------------------
pqDualVisibilityRenderProgress::pqDualVisibilityRenderProgress(QObject* parent)
  : Superclass(parent)
  , Connections(vtkSmartPointer<vtkEventQtSlotConnect>::New())
{
}

//-----------------------------------------------------------------------------
pqDualVisibilityRenderProgress::~pqDualVisibilityRenderProgress() = default;

//-----------------------------------------------------------------------------
QString pqDualVisibilityRenderProgress::message()
{
  return tr("Dual Visibility: rendering CT and PET");
}

//-----------------------------------------------------------------------------
void pqDualVisibilityRenderProgress::startup()
{
  pqServerManagerModel* model = pqApplicationCore::instance()->getServerManagerModel();
  QObject::connect(
    model, &pqServerManagerModel::viewAdded, this, &pqDualVisibilityRenderProgress::watch);
  for (pqView* view : model->findItems<pqView*>())
  {
    this->watch(view);
  }
}

//-----------------------------------------------------------------------------
void pqDualVisibilityRenderProgress::shutdown()
{
  this->Connections->Disconnect();
}

//-----------------------------------------------------------------------------
void pqDualVisibilityRenderProgress::watch(pqView* view)
{
  if (!qobject_cast<pqRenderView*>(view))
  {
    return;
  }
  // The view proxy's events carry whether the render is interactive (pqView's signals do not).
  vtkSMViewProxy* proxy = view->getViewProxy();
  this->Connections->Connect(proxy, vtkCommand::StartEvent, this,
    SLOT(renderBegins(vtkObject*, unsigned long, void*, void*)));
  this->Connections->Connect(
    proxy, vtkCommand::EndEvent, this, SLOT(renderEnds(vtkObject*, unsigned long, void*, void*)));
}

//-----------------------------------------------------------------------------
bool pqDualVisibilityRenderProgress::ShowsDualVisibility(vtkObject* object)
{
  auto* view = vtkSMProxy::SafeDownCast(object);
  if (!view || !view->GetProperty("Representations"))
  {
    return false;
  }
  vtkSMPropertyHelper representations(view, "Representations");
  for (unsigned int i = 0; i < representations.GetNumberOfElements(); ++i)
  {
    vtkSMProxy* display = representations.GetAsProxy(i);
    if (display && display->GetProperty("Visibility") && display->GetProperty("Representation") &&
      vtkSMPropertyHelper(display, "Visibility").GetAsInt() != 0)
    {
      const char* type = vtkSMPropertyHelper(display, "Representation").GetAsString();
      if (type && QString(type) == "Dual Visibility Volume")
      {
        return true;
      }
    }
  }
  return false;
}

//-----------------------------------------------------------------------------
void pqDualVisibilityRenderProgress::renderBegins(
  vtkObject* view, unsigned long, void*, void* callData)
{
  const bool interactive = callData && *static_cast<int*>(callData) == 1;
  if (interactive || this->Showing || !ShowsDualVisibility(view))
  {
    return;
  }
  pqProgressManager* progress = pqApplicationCore::instance()->getProgressManager();
  this->Showing = true;
  ++this->Shown;
  progress->setEnableProgress(true);
  // At least 1 %: ParaView's progress widget repaints at once only when the percentage changes,
  // and the render that follows keeps the event loop from painting it later.
  progress->setProgress(message(), 1);
}

//-----------------------------------------------------------------------------
void pqDualVisibilityRenderProgress::renderEnds(vtkObject*, unsigned long, void*, void*)
{
  if (!this->Showing)
  {
    return;
  }
  this->Showing = false;
  pqProgressManager* progress = pqApplicationCore::instance()->getProgressManager();
  progress->setProgress(message(), 100);
  progress->setEnableProgress(false);
}
