// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   pqDualVisibilityOptimizationRun
 * @brief   "Make this range visible": one run of the transfer-function optimiser on a
 *          display's own CT opacity function, one step per turn of the Qt event loop
 *
 * Drives vtkVisibilityTransferFunctionOptimizer in its caller mode (ApplyNextOpacities, a
 * render of the display's view, SetEvaluation) with two goals: the PET range's visibility is
 * at least a share of all visible PET (counted inside the ROI box where the display's UseROI
 * is on, else in the whole view), and the CT over its opacity function's range keeps at least
 * a fraction of its visibility at the start (the context). The variables are the opacities at
 * the CT opacity function's control points. Each step is posted with a zero timer, so the
 * panel stays responsive (Cancel, the progress bar) between renders.
 *
 * The renders of the run are kept off the undo stack; when it ends the best opacities are
 * written into the display's ScalarOpacityFunction as one undo set, "Make PET range visible",
 * as dualvisibility.pv.optimize_transfer_functions does. Where the optimiser refuses the
 * goals (Initialize fails), the run ends at once with its reason and changes nothing.
 *
 * @sa vtkVisibilityTransferFunctionOptimizer pqDualVisibilityPanel
 */
#ifndef pqDualVisibilityOptimizationRun_h
#define pqDualVisibilityOptimizationRun_h

#include <QObject>
#include <QPointer>
#include <QString>

#include <vtkSmartPointer.h>

#include <functional>
#include <vector>

class pqView;
class vtkSMProxy;
class vtkTable;
class vtkVisibilityTransferFunctionOptimizer;
class vtkVolumeProperty;

class pqDualVisibilityOptimizationRun : public QObject
{
  Q_OBJECT

public:
  /// Renders the display's view and returns the histogram table of that render.
  using RenderAndFetch = std::function<vtkSmartPointer<vtkTable>()>;

  struct Goal
  {
    double PETLow = 0.0;  // the PET range, SUV (bin centres in it count)
    double PETHigh = 0.0; //
    double Share = 0.6;   // of all visible PET, at least
    double KeepCT = 0.3;  // of the CT's visibility at the start, at least
    int MaximumIterations = 10;
    QString CTName = "CT"; // the modalities' names in the table
    QString PETName = "PET";
  };

  pqDualVisibilityOptimizationRun(
    vtkSMProxy* display, pqView* view, RenderAndFetch fetch, QObject* parent = nullptr);
  ~pqDualVisibilityOptimizationRun() override;

  /// Starts the run (false, with stopReason(), where the optimiser refuses the goals).
  bool start(const Goal& goal);
  /// Stops after the current step, keeping the best opacities so far.
  void cancel();

  bool isRunning() const { return this->Running; }
  bool goalsMet() const;
  QString stopReason() const;
  /// One row per accepted point: "iteration", "energy", one column per goal, ...
  vtkTable* history() const;
  /// Labels of the goals (the history's columns), PET first.
  QStringList goalLabels() const;
  /// The CT opacity function's Points at the start and as written at the end.
  const std::vector<double>& startPoints() const { return this->StartPoints; }

Q_SIGNALS:
  /// After each evaluation: accepted steps so far and the share of the iteration cap used.
  void progressed(int iterations, double fraction);
  void finished();

private Q_SLOTS:
  void step();

private:
  Q_DISABLE_COPY(pqDualVisibilityOptimizationRun)
  void writeOpacities();
  void finish();

  vtkSmartPointer<vtkSMProxy> Display;
  vtkSmartPointer<vtkSMProxy> Opacity; // the display's ScalarOpacityFunction
  QPointer<pqView> View;
  RenderAndFetch Fetch;
  vtkSmartPointer<vtkVisibilityTransferFunctionOptimizer> Optimizer;
  vtkSmartPointer<vtkVolumeProperty> Property; // a copy of the CT's Points, optimised
  std::vector<double> StartPoints;
  QString Refusal;
  bool Running = false;
  bool CancelRequested = false;
  int UseROI = 0;
};

#endif
