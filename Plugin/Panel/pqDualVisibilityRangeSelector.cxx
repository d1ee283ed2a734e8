// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
#include "pqDualVisibilityRangeSelector.h"

#include <pqTransferFunctionWidget.h>

#include <QVTKOpenGLNativeWidget.h>
#include <vtkAxis.h>
#include <vtkChartXY.h>
#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkPropCollection.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>

#include <QMouseEvent>

#include <algorithm>

namespace
{
// The chart the editor draws: the first vtkChartXY of a context actor in the widget's window.
vtkChartXY* FindChart(QVTKOpenGLNativeWidget* widget)
{
  vtkRenderWindow* window = widget ? widget->renderWindow() : nullptr;
  vtkRendererCollection* renderers = window ? window->GetRenderers() : nullptr;
  if (!renderers)
  {
    return nullptr;
  }
  renderers->InitTraversal();
  while (vtkRenderer* renderer = renderers->GetNextItem())
  {
    vtkPropCollection* props = renderer->GetViewProps();
    props->InitTraversal();
    while (vtkProp* prop = props->GetNextProp())
    {
      auto* actor = vtkContextActor::SafeDownCast(prop);
      vtkContextScene* scene = actor ? actor->GetScene() : nullptr;
      for (unsigned int i = 0; scene && i < scene->GetNumberOfItems(); ++i)
      {
        if (auto* chart = vtkChartXY::SafeDownCast(scene->GetItem(i)))
        {
          return chart;
        }
      }
    }
  }
  return nullptr;
}
} // namespace

//-----------------------------------------------------------------------------
pqDualVisibilityRangeSelector::pqDualVisibilityRangeSelector(pqTransferFunctionWidget* editor)
  : QObject(editor)
  , Chart(editor->findChild<QVTKOpenGLNativeWidget*>())
{
  if (this->Chart)
  {
    this->Chart->installEventFilter(this);
  }
}

//-----------------------------------------------------------------------------
bool pqDualVisibilityRangeSelector::valueAt(int x, double& value) const
{
  vtkChartXY* chart = FindChart(this->Chart);
  vtkAxis* axis = chart ? chart->GetAxis(vtkAxis::BOTTOM) : nullptr;
  if (!axis)
  {
    return false;
  }
  // The axis' ends in the scene's pixels (device pixels, y up; x is all that matters here).
  const float* p1 = axis->GetPoint1();
  const float* p2 = axis->GetPoint2();
  if (!(p2[0] > p1[0]))
  {
    return false;
  }
  const double pixel = x * this->Chart->devicePixelRatioF();
  const double t = std::min(1.0, std::max(0.0, (pixel - p1[0]) / (p2[0] - p1[0])));
  value = axis->GetMinimum() + t * (axis->GetMaximum() - axis->GetMinimum());
  return true;
}

//-----------------------------------------------------------------------------
bool pqDualVisibilityRangeSelector::eventFilter(QObject* watched, QEvent* event)
{
  if (watched != this->Chart)
  {
    return false;
  }
  const QEvent::Type type = event->type();
  if (type != QEvent::MouseButtonPress && type != QEvent::MouseMove &&
    type != QEvent::MouseButtonRelease)
  {
    return false;
  }
  auto* mouse = static_cast<QMouseEvent*>(event);
  double value = 0.0;
  if (type == QEvent::MouseButtonPress && mouse->button() == Qt::LeftButton &&
    (mouse->modifiers() & Qt::ShiftModifier) && this->valueAt(mouse->pos().x(), value))
  {
    this->Dragging = true;
    this->Start = value;
    Q_EMIT this->rangeSelected(value, value);
    return true;
  }
  if (!this->Dragging)
  {
    return false; // the editor's own click, drag and release
  }
  if (this->valueAt(mouse->pos().x(), value))
  {
    Q_EMIT this->rangeSelected(std::min(this->Start, value), std::max(this->Start, value));
  }
  if (type == QEvent::MouseButtonRelease)
  {
    this->Dragging = false;
  }
  return true;
}
