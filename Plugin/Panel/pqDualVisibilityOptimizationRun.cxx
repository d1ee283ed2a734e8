// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pqDualVisibilityOptimizationRun.h"

#include "vtkVisibilityTransferFunctionOptimizer.h"

#include <pqUndoStack.h>
#include <pqView.h>

#include <vtkNew.h>
#include <vtkPiecewiseFunction.h>
#include <vtkSMPropertyHelper.h>
#include <vtkSMProxy.h>
#include <vtkTable.h>
#include <vtkVolumeProperty.h>

#include <QStringList>
#include <QTimer>

#include <algorithm>

namespace
{
void SetPoints(vtkSMProxy* proxy, const std::vector<double>& points)
{
  vtkSMPropertyHelper(proxy, "Points").Set(points.data(), static_cast<unsigned int>(points.size()));
  proxy->UpdateVTKObjects();
}
} // namespace

//-----------------------------------------------------------------------------
pqDualVisibilityOptimizationRun::pqDualVisibilityOptimizationRun(
  vtkSMProxy* display, pqView* view, RenderAndFetch fetch, QObject* parent)
  : QObject(parent)
  , Display(display)
  , View(view)
  , Fetch(std::move(fetch))
{
  this->Opacity =
    display ? vtkSMPropertyHelper(display, "ScalarOpacityFunction").GetAsProxy() : nullptr;
}

pqDualVisibilityOptimizationRun::~pqDualVisibilityOptimizationRun() = default;

//-----------------------------------------------------------------------------
bool pqDualVisibilityOptimizationRun::start(const Goal& goal)
{
  this->Optimizer = nullptr;
  this->Refusal.clear();
  if (!this->Display || !this->Opacity || !this->View || !this->Fetch)
  {
    this->Refusal = tr("no Dual Visibility Volume display with a CT opacity function");
    return false;
  }
  this->StartPoints = vtkSMPropertyHelper(this->Opacity, "Points").GetArray<double>();
  if (this->StartPoints.size() < 4)
  {
    this->Refusal = tr("the CT opacity function has no control point");
    return false;
  }
  // The optimiser works on a copy of the CT's Points; each step writes it back.
  vtkNew<vtkPiecewiseFunction> function;
  double lowest = this->StartPoints[0], highest = this->StartPoints[0];
  for (std::size_t i = 0; i + 3 < this->StartPoints.size(); i += 4)
  {
    const double* p = &this->StartPoints[i];
    function->AddPoint(p[0], p[1], p[2], p[3]);
    lowest = std::min(lowest, p[0]);
    highest = std::max(highest, p[0]);
  }
  this->Property = vtkSmartPointer<vtkVolumeProperty>::New();
  this->Property->SetScalarOpacity(function);

  this->UseROI = this->Display->GetProperty("UseROI")
    ? vtkSMPropertyHelper(this->Display, "UseROI").GetAsInt()
    : 0;
  auto* optimizer = vtkVisibilityTransferFunctionOptimizer::New();
  this->Optimizer.TakeReference(optimizer);
  optimizer->SetModalityName(0, goal.CTName.toUtf8().data());
  optimizer->SetModalityName(1, goal.PETName.toUtf8().data());
  optimizer->SetVolumeProperty(0, this->Property);
  optimizer->SetOptimizeModality(0, true);
  optimizer->SetOptimizeModality(1, false);
  optimizer->AddMinimumShareGoal(1, goal.PETLow, goal.PETHigh, this->UseROI != 0, goal.Share);
  // The context: all of the CT on its opacity function's axis (the presets' data range).
  optimizer->AddKeepGoal(0, lowest, highest, false, goal.KeepCT);
  optimizer->SetMaximumIterations(goal.MaximumIterations);
  if (!optimizer->Initialize())
  {
    this->Refusal = tr("cannot optimise: %1").arg(optimizer->GetStopReason());
    return false;
  }
  this->Running = true;
  this->CancelRequested = false;
  QTimer::singleShot(0, this, &pqDualVisibilityOptimizationRun::step);
  return true;
}

void pqDualVisibilityOptimizationRun::cancel()
{
  this->CancelRequested = true;
}

//-----------------------------------------------------------------------------
void pqDualVisibilityOptimizationRun::step()
{
  vtkVisibilityTransferFunctionOptimizer* optimizer = this->Optimizer;
  if (!this->Running || !optimizer)
  {
    return;
  }
  if (this->CancelRequested || !this->Display || !this->View)
  {
    optimizer->Cancel(); // the best opacities so far
    this->finish();
    return;
  }
  optimizer->ApplyNextOpacities();
  vtkSmartPointer<vtkTable> tables[2];
  {
    // The run's own changes are not the user's steps: one undo set at the end.
    pqScopedUndoExclude notUndoable;
    this->writeOpacities();
    const bool needed[2] = { optimizer->NeedsWholeView(), optimizer->NeedsROI() };
    for (int pass = 0; pass < 2; ++pass)
    {
      if (needed[pass])
      {
        if (this->Display->GetProperty("UseROI"))
        {
          vtkSMPropertyHelper(this->Display, "UseROI").Set(pass);
          this->Display->UpdateVTKObjects();
        }
        tables[pass] = this->Fetch();
      }
    }
  }
  optimizer->SetEvaluation(tables[0], tables[1]);
  const int cap = std::max(1, optimizer->GetMaximumIterations());
  Q_EMIT this->progressed(optimizer->GetNumberOfIterations(),
    optimizer->IsDone() ? 1.0 : std::min(1.0, double(optimizer->GetNumberOfIterations()) / cap));
  if (optimizer->IsDone())
  {
    this->finish();
  }
  else
  {
    QTimer::singleShot(0, this, &pqDualVisibilityOptimizationRun::step);
  }
}

//-----------------------------------------------------------------------------
void pqDualVisibilityOptimizationRun::writeOpacities()
{
  // The local function's opacities into the proxy's Points (positions, midpoints, sharpness
  // as they were).
  std::vector<double> points = vtkSMPropertyHelper(this->Opacity, "Points").GetArray<double>();
  vtkPiecewiseFunction* function = this->Property->GetScalarOpacity();
  double node[4];
  bool changed = false;
  for (int i = 0; i < function->GetSize() && 4 * i + 1 < static_cast<int>(points.size()); ++i)
  {
    function->GetNodeValue(i, node);
    changed = changed || points[4 * i + 1] != node[1];
    points[4 * i + 1] = node[1];
  }
  if (changed)
  {
    SetPoints(this->Opacity, points);
  }
}

//-----------------------------------------------------------------------------
void pqDualVisibilityOptimizationRun::finish()
{
  this->Running = false;
  if (this->Display)
  {
    std::vector<double> best;
    {
      pqScopedUndoExclude notUndoable;
      if (this->Display->GetProperty("UseROI"))
      {
        vtkSMPropertyHelper(this->Display, "UseROI").Set(this->UseROI);
        this->Display->UpdateVTKObjects();
      }
      this->writeOpacities(); // the best opacities
      best = vtkSMPropertyHelper(this->Opacity, "Points").GetArray<double>();
      SetPoints(this->Opacity, this->StartPoints);
    }
    // One undo set: the start opacities to the best ones.
    BEGIN_UNDO_SET(tr("Make PET range visible"));
    SetPoints(this->Opacity, best);
    END_UNDO_SET();
  }
  if (this->View)
  {
    this->View->render();
  }
  Q_EMIT this->finished();
}

//-----------------------------------------------------------------------------
bool pqDualVisibilityOptimizationRun::goalsMet() const
{
  return this->Optimizer && !this->Running && this->Optimizer->GetGoalsMet();
}

QString pqDualVisibilityOptimizationRun::stopReason() const
{
  if (!this->Refusal.isEmpty() || !this->Optimizer)
  {
    return this->Refusal;
  }
  return this->Running ? tr("running") : QString(this->Optimizer->GetStopReason());
}

vtkTable* pqDualVisibilityOptimizationRun::history() const
{
  return this->Optimizer ? this->Optimizer->GetHistoryTable() : nullptr;
}

QStringList pqDualVisibilityOptimizationRun::goalLabels() const
{
  QStringList labels;
  for (int g = 0; this->Optimizer && g < this->Optimizer->GetNumberOfGoals(); ++g)
  {
    labels << QString::fromStdString(this->Optimizer->GetGoalLabel(g));
  }
  return labels;
}
