// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   pqDualVisibilityRangeSelector
 * @brief   Shift + drag on a transfer-function editor's chart picks a value range
 *
 * An event filter on the chart widget inside a pqTransferFunctionWidget: a left-button drag
 * with Shift held selects the values between where it started and where the mouse is, in the
 * chart's data units (mapped as the editor maps a click: through its control points item),
 * and emits rangeSelected() as the mouse moves. Those events do not reach the editor, so no
 * control point is added or moved; without Shift the editor behaves as always.
 */
#ifndef pqDualVisibilityRangeSelector_h
#define pqDualVisibilityRangeSelector_h

#include <QObject>
#include <QPointer>

class QVTKOpenGLNativeWidget;
class pqTransferFunctionWidget;

class pqDualVisibilityRangeSelector : public QObject
{
  Q_OBJECT

public:
  /// Watches the chart widget of @a editor (found as its QVTKOpenGLNativeWidget child).
  explicit pqDualVisibilityRangeSelector(pqTransferFunctionWidget* editor);

  /// The value under a point of the chart widget (Qt's logical pixels); false where the
  /// chart has no axis yet.
  bool valueAt(int x, double& value) const;

Q_SIGNALS:
  /// The range dragged so far, low <= high.
  void rangeSelected(double low, double high);

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  QPointer<QVTKOpenGLNativeWidget> Chart;
  bool Dragging = false;
  double Start = 0.0;
};

#endif
