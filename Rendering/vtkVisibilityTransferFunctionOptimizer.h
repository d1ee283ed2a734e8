// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkVisibilityTransferFunctionOptimizer
 * @brief   adjusts CT and PET opacities until the visibility of what matters reaches a goal
 *
 * Visibility-driven transfer-function design (Correa and Ma 2011; Ruiz et al. 2011) for two
 * modalities and an ROI. The user states goals over value ranges, for example
 *
 *     optimizer->AddMinimumShareGoal(1, 3, 10, true, 0.6); // PET SUV 3-10 in the ROI: >= 60 %
 *                                                           // of all visible PET
 *     optimizer->AddKeepGoal(0, -1000, 300, false, 0.3);   // CT below 300 HU keeps >= 30 %
 *                                                           // of its visibility (bone: free)
 *     int g = optimizer->AddMinimumShareGoal(1, 3, 10, false, 0.1);
 *     optimizer->SetGoalStructure(g, "GTV");               // PET inside the label map's GTV
 *
 * or a full target distribution (AddDistributionGoal). The variables are the opacities at the
 * existing control points of the chosen modalities' scalar opacity functions (positions,
 * midpoints and sharpness fixed, values in [0, 1]; SetOptimizedPoints picks some). The energy
 *
 *     E = sum_goals weight x d^2  +  Lambda x mean_i (opacity_i - start_i)^2
 *
 * with d how far a share or keep goal is from its target plus Margin (0 where it holds), or
 * the squared L2 / Kullback-Leibler distance of a distribution goal, is minimised by projected
 * gradient descent (dualvis::TransferFunctionOptimizer): finite differences on renders from
 * the same camera, one per optimised point, and a line search whose accepted steps always
 * lower the energy. It stops when every share and keep goal holds (before any step if they
 * hold at the start), on convergence, at MaximumIterations, on Cancel() or on an invalid
 * histogram (GetStopReason() says which). The same inputs give the same result.
 *
 * Evaluators, one of:
 * - a render window with a vtkDualVisibilityVolumeMapper (SetRenderWindow, SetMapper): each
 *   evaluation renders the window and reads the mapper's table. CoarseImageSampleDistance k
 *   > 1 renders the perturbed points of the gradients with ImageSampleDistance k (the level of
 *   detail of dualvisLevelOfDetail), the points the line search accepts are always exact;
 * - the CPU reference, vtkDualVisibilityHistogramFilter with its camera (SetReference);
 * - the caller (pvpython, a Qt panel): ApplyNextOpacities(), render, SetEvaluation(tables).
 * Goals counted inside the ROI use the evaluator's own ROI box; goals inside a structure
 * (SetGoalStructure) its label map. An evaluation is one render with the ROI on where a goal
 * counts inside the ROI (its table also holds the whole view's and the structures' columns),
 * plus one with the ROI off where a structure is counted whole (or where no goal needs the
 * ROI); the ROI switch is left as it was found.
 *
 * Step by step (progress bars, cancel): Initialize(), then Step() until IsDone(); each Step is
 * one evaluation and fires vtkCommand::ProgressEvent (call data: a double, the fraction of the
 * iteration cap used); an accepted step fires StepAcceptedEvent. Optimize() does it
 * all. When done, the best opacities found are written into the transfer functions; the
 * history table (GetHistoryTable) has one row per accepted point: "iteration", "energy", one
 * column per goal (its share, kept fraction or distance, named by its label), "renders",
 * "seconds".
 *
 * Refused with an error naming the problem: a modality to optimise without volume property, a
 * mapper without window (or the reverse), ROI goals with the evaluator's ROI off, structure
 * goals without a label map, no goal, a bad goal (modality, range, target, weight), no control
 * point to optimise, a point index out of range, an opacity outside [0, 1] or NaN at the
 * start. An invalid histogram during the run (empty table, InvalidReason, a column a goal
 * needs missing, a structure the label map does not have) stops it with a warning, the best
 * opacities so far kept.
 *
 * @sa vtkDualVisibilityVolumeMapper vtkDualVisibilityHistogramFilter
 */
#ifndef vtkVisibilityTransferFunctionOptimizer_h
#define vtkVisibilityTransferFunctionOptimizer_h

#include "DualVisibilityRenderingModule.h"
#include "vtkCommand.h" // for the event enum
#include "vtkObject.h"

#include <memory>
#include <string>

class vtkDoubleArray;
class vtkDualVisibilityHistogramFilter;
class vtkDualVisibilityVolumeMapper;
class vtkIdList;
class vtkRenderWindow;
class vtkTable;
class vtkVolumeProperty;

class DUALVISIBILITYRENDERING_EXPORT vtkVisibilityTransferFunctionOptimizer : public vtkObject
{
public:
  static vtkVisibilityTransferFunctionOptimizer* New();
  vtkTypeMacro(vtkVisibilityTransferFunctionOptimizer, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Fired after each accepted step (the history has a new row).
  enum
  {
    StepAcceptedEvent = vtkCommand::UserEvent + 4212
  };

  ///@{
  /**
   * The GPU evaluator: the window to render and the mapper whose tables are read. None by
   * default.
   */
  void SetRenderWindow(vtkRenderWindow* window);
  vtkRenderWindow* GetRenderWindow();
  void SetMapper(vtkDualVisibilityVolumeMapper* mapper);
  vtkDualVisibilityVolumeMapper* GetMapper();
  ///@}

  ///@{
  /**
   * The CPU evaluator: the reference with its camera, inputs and properties. None by default.
   */
  void SetReference(vtkDualVisibilityHistogramFilter* reference);
  vtkDualVisibilityHistogramFilter* GetReference();
  ///@}

  ///@{
  /**
   * Volume property of modality @a index (0 first, CT; 1 second, PET): its scalar opacity
   * function is optimised. Taken from the reference where not set.
   */
  void SetVolumeProperty(int index, vtkVolumeProperty* property);
  vtkVolumeProperty* GetVolumeProperty(int index);
  ///@}

  ///@{
  /**
   * Which modalities' opacities are variables. Default: the CT (0) only.
   */
  void SetOptimizeModality(int index, bool optimize);
  bool GetOptimizeModality(int index);
  ///@}

  /**
   * Only these control points (indices into the opacity function) of modality @a index are
   * variables; null or empty: all of them (the default).
   */
  void SetOptimizedPoints(int index, vtkIdList* points);

  ///@{
  /**
   * Goals. @a modality 0 or 1, @a low / @a high the value range (bins whose centre lies in
   * it), @a inROI: counted inside the evaluator's ROI box only.
   * - MinimumShare / MaximumShare: the range's visibility is at least / at most @a share of
   *   all of that modality's visibility in the view;
   * - Keep: the range keeps at least @a fraction of its visibility at the start (context);
   * - Distribution: the normalised histogram close to @a target (one value per bin, any
   *   scale), by the squared L2 or the Kullback-Leibler distance (SetDistance...).
   * @a weight (default 1) scales the goal's energy. Returns the goal's index.
   */
  int AddMinimumShareGoal(
    int modality, double low, double high, bool inROI, double share, double weight = 1.0);
  int AddMaximumShareGoal(
    int modality, double low, double high, bool inROI, double share, double weight = 1.0);
  int AddKeepGoal(
    int modality, double low, double high, bool inROI, double fraction, double weight = 1.0);
  int AddDistributionGoal(int modality, bool inROI, vtkDoubleArray* target, double weight = 1.0);
  /**
   * Counts goal @a goal inside a structure of the label map only (issue 12, labels): by its
   * name, e.g. "GTV_Mass_PET", or by its label value (SetGoalStructureLabel(goal, 1), named
   * "label 1" in the goal's label). With the goal's inROI: the part of the structure inside
   * the ROI box. Shares stay shares of all of the modality's visibility in the view. The
   * evaluator needs a label map (else Initialize refuses); a structure the label map does not
   * have stops the run at its first evaluation, naming the structures it has. False, with an
   * error, for a goal index that does not exist.
   */
  bool SetGoalStructure(int goal, const char* structure);
  bool SetGoalStructureLabel(int goal, int label);
  void RemoveAllGoals();
  int GetNumberOfGoals();
  /// The goal's label, e.g. "PET 3 to 10 in ROI share >= 0.6" (the history's column name).
  std::string GetGoalLabel(int goal);
  ///@}

  ///@{
  /**
   * Names of the modalities in the tables read. Default: the mapper's or the reference's,
   * else "CT" and "PET".
   */
  void SetModalityName(int index, const char* name);
  const char* GetModalityName(int index);
  ///@}

  ///@{
  /**
   * Solver settings (defaults): Lambda 0.01 (the penalty for leaving the start opacities; very
   * large keeps them), MaximumIterations 20, FiniteDifferenceStep 0.02, InitialStep 0.25 (the
   * first step's largest opacity change), MinimumStep 1/512, Tolerance 1e-6 (relative energy
   * decrease), Margin 0.02 (how far beyond its target a goal aims).
   */
  vtkSetClampMacro(Lambda, double, 0.0, 1e30);
  vtkGetMacro(Lambda, double);
  vtkSetClampMacro(MaximumIterations, int, 0, 100000);
  vtkGetMacro(MaximumIterations, int);
  vtkSetClampMacro(FiniteDifferenceStep, double, 1e-4, 0.5);
  vtkGetMacro(FiniteDifferenceStep, double);
  vtkSetClampMacro(InitialStep, double, 1e-4, 1.0);
  vtkGetMacro(InitialStep, double);
  vtkSetClampMacro(MinimumStep, double, 1e-6, 1.0);
  vtkGetMacro(MinimumStep, double);
  vtkSetClampMacro(Tolerance, double, 0.0, 1.0);
  vtkGetMacro(Tolerance, double);
  vtkSetClampMacro(Margin, double, 0.0, 0.5);
  vtkGetMacro(Margin, double);
  ///@}

  ///@{
  /**
   * Distance of distribution goals: squared L2 (default) or Kullback-Leibler.
   */
  vtkSetMacro(UseKullbackLeibler, bool);
  vtkGetMacro(UseKullbackLeibler, bool);
  vtkBooleanMacro(UseKullbackLeibler, bool);
  ///@}

  ///@{
  /**
   * GPU evaluator only: image sample distance of the gradients' perturbed renders. Default 1
   * (every render exact).
   */
  vtkSetClampMacro(CoarseImageSampleDistance, double, 1.0, 10.0);
  vtkGetMacro(CoarseImageSampleDistance, double);
  ///@}

  /**
   * Reads the start opacities and checks the input; false, with an error naming the problem,
   * if it cannot run. Nothing is changed yet.
   */
  bool Initialize();
  /**
   * One evaluation with the evaluator (GPU or CPU): writes the next opacities, renders, tells
   * the solver. Returns false once done (the best opacities are then in the functions).
   */
  bool Step();
  /// Initialize(), then Step() until done. True when every share and keep goal holds.
  bool Optimize();
  /// Stop at once, keeping the best opacities found so far (written into the functions).
  void Cancel();
  bool IsDone();

  ///@{
  /**
   * Driven by the caller (no evaluator set): write the next opacities into the functions,
   * render, then hand over the tables of that render: @a whole rendered without the ROI,
   * @a inROI with it (either may be null where NeedsWholeView() / NeedsROI() say that render
   * is not needed; without a @a whole render, the whole view is read from @a inROI's
   * "(whole view)" columns). Structure goals read the per-label columns of the same tables.
   * An empty or invalid table (field data InvalidReason) stops the run, keeping the best.
   */
  void ApplyNextOpacities();
  bool GetNextMayBeCoarse();
  void SetEvaluation(vtkTable* whole, vtkTable* inROI);
  bool NeedsWholeView();
  bool NeedsROI();
  ///@}

  ///@{
  /**
   * Results: the reason it stopped ("goals met: every goal holds", ...), whether every share
   * and keep goal holds at the best point, iterations (accepted steps), evaluations and
   * renders, the number of variables, and the history.
   */
  const char* GetStopReason();
  bool GetGoalsMet();
  int GetNumberOfIterations();
  int GetNumberOfEvaluations();
  int GetNumberOfRenders();
  int GetNumberOfVariables();
  vtkTable* GetHistoryTable();
  /// The opacity of variable @a i at the start and at the best point.
  double GetStartOpacity(int i);
  double GetBestOpacity(int i);
  ///@}

protected:
  vtkVisibilityTransferFunctionOptimizer();
  ~vtkVisibilityTransferFunctionOptimizer() override;

  double Lambda = 0.01;
  int MaximumIterations = 20;
  double FiniteDifferenceStep = 0.02;
  double InitialStep = 0.25;
  double MinimumStep = 1.0 / 512.0;
  double Tolerance = 1e-6;
  double Margin = 0.02;
  bool UseKullbackLeibler = false;
  double CoarseImageSampleDistance = 1.0;

private:
  struct vtkInternals;
  std::unique_ptr<vtkInternals> Internals;

  /// Reads @a table into the pending evaluation: inside the ROI (@a inROI), the whole view
  /// (@a wholeView: the "(whole view)" columns where the table has them), and the structures
  /// of the goals counted in the same region.
  bool ReadTable(vtkTable* table, bool inROI, bool wholeView, const char* what);
  bool EvaluateWithRenderer();
  bool EvaluateWithReference();
  void Finish();

  vtkVisibilityTransferFunctionOptimizer(const vtkVisibilityTransferFunctionOptimizer&) = delete;
  void operator=(const vtkVisibilityTransferFunctionOptimizer&) = delete;
};

#endif
