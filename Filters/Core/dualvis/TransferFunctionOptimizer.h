// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
// Visibility-driven transfer-function optimisation (Correa and Ma 2011; Ruiz et al. 2011 for
// the Kullback-Leibler distance), for two modalities and an ROI: the goals a user states over
// value ranges, their energy, and a projected gradient descent with finite differences and
// monotone step control, driven "ask/tell": the solver asks for the opacities to render next,
// the caller renders (GPU mapper, CPU reference, a ParaView view) and tells it the
// histograms. Plain C++ (no VTK), so that the same solver runs behind every evaluator and is
// unit-tested without one.
#ifndef dualvis_TransferFunctionOptimizer_h
#define dualvis_TransferFunctionOptimizer_h

#include <array>
#include <chrono>
#include <map>
#include <string>
#include <vector>

namespace dualvis
{

/// One modality's visibility histogram of a render: bin centres (data units) and visibility.
struct BinnedVisibility
{
  std::vector<double> Values;
  std::vector<double> Visibility;
  double Total() const;
  /// Visibility of the bins whose centre lies in [low, high].
  double InRange(double low, double high) const;
};

/// The histograms of one evaluation (one set of opacities): per modality (0 first, e.g. CT;
/// 1 second, e.g. PET) over the whole view and, where a goal needs it, inside the ROI and
/// inside structures of a label map (by the goal's Structure), in the whole view or in the ROI.
struct VisibilityEvaluation
{
  BinnedVisibility Whole[2];
  BinnedVisibility InROI[2];
  std::map<std::string, std::array<BinnedVisibility, 2>> InStructure;
  std::map<std::string, std::array<BinnedVisibility, 2>> InStructureInROI;
};

/// What a goal asks of a modality's visibility.
enum class GoalKind
{
  AtLeastShare, ///< visibility in the range (and region) >= Target x the modality's total
  AtMostShare,  ///< ... <= Target x the modality's total (e.g. "the bladder at most 20 %")
  KeepAtLeast,  ///< visibility in the range (and region) >= Target x its value at the start
  Distribution  ///< the region's normalised histogram close to Distribution (one per bin)
};

/// Distance between a normalised histogram and a target distribution.
enum class DistributionDistance
{
  SquaredL2,      ///< sum over bins of (p - t)^2
  KullbackLeibler ///< sum over bins of p log(p / t) (Ruiz et al.), t floored at 1e-6
};

struct VisibilityGoal
{
  GoalKind Kind = GoalKind::AtLeastShare;
  int Modality = 1;
  double Low = 0.0, High = 0.0; ///< value range (data units, bin centres inside count)
  bool InROI = false;           ///< the visibility counted inside the ROI only
  /// Non-empty: counted inside this structure of the label map only (with InROI: the part of
  /// it inside the ROI); the key of the evaluation's InStructure / InStructureInROI.
  std::string Structure;
  double Target = 0.0; ///< share or kept fraction, 0 to 1 (unused by Distribution)
  double Weight = 1.0;
  std::vector<double> Distribution; ///< Distribution: target per bin (normalised here)
  std::string Label;                ///< for the history; made from the fields when empty
};

/// Why the solver stopped.
enum class StopReason
{
  NotDone,
  GoalsMet,          ///< every share and keep goal holds (at the start: zero iterations)
  Converged,         ///< the energy fell by less than the tolerance, or no step lowers it
  IterationLimit,    ///< MaximumIterations accepted steps
  Cancelled,         ///< Cancel()
  InvalidEvaluation, ///< an evaluation could not be used (SetEvaluationFailed)
  InvalidInput       ///< Initialize refused its input (see GetMessage())
};

struct OptimizerSettings
{
  double Lambda = 0.01;               ///< weight of the mean squared change of the opacities
  int MaximumIterations = 20;         ///< accepted steps at most
  double FiniteDifferenceStep = 0.02; ///< opacity step of a perturbed point
  double InitialStep = 0.25;          ///< first step: the largest opacity change
  double MinimumStep = 1.0 / 512.0;   ///< line search gives up below this largest change
  double Tolerance = 1e-6;            ///< relative energy decrease under which it converged
  double Margin = 0.02;               ///< share and keep goals aim this far beyond their target
  DistributionDistance Distance = DistributionDistance::SquaredL2;
  bool CoarseGradients = false; ///< perturbed renders may be coarse (level of detail)
};

/// One accepted point: iteration 0 is the start.
struct OptimizerHistoryRow
{
  int Iteration = 0;
  double Energy = 0.0;
  std::vector<double> Measures; ///< per goal: its share or kept fraction (Distribution: distance)
  int Renders = 0;              ///< evaluations so far, this one included
  double Seconds = 0.0;         ///< since Initialize
};

/// Energy of @a goal: a hinge squared for share and keep goals (0 where the goal holds with
/// the margin), the distance for a distribution goal; @a measure receives the goal's share,
/// kept fraction or distance.
double GoalEnergy(const VisibilityGoal& goal, const VisibilityEvaluation& evaluation,
  const VisibilityEvaluation& start, const OptimizerSettings& settings, double* measure);

/// Whether @a goal holds at @a measure (without the margin; distribution goals never "hold").
bool GoalHolds(const VisibilityGoal& goal, double measure);

/// A goal's label for tables and plots, e.g. "PET 3-10 in ROI share >= 0.6".
std::string GoalLabel(const VisibilityGoal& goal, const std::string modalityNames[2]);

/// The solver. Variables are opacities in [0, 1]; positions of the control points are the
/// caller's business (it maps variables to points and keeps their positions).
///
///     solver.Initialize(start, goals, settings);
///     while (!solver.IsDone()) { render(solver.GetNextOpacities()); solver.SetEvaluation(h); }
///     apply(solver.GetBestOpacities());
///
/// Per iteration: one render per variable (x + h e_i, or x - h e_i at the top), one more of x
/// itself when gradients are coarse, then a line search along the projected negative gradient
/// whose step halves until the energy falls (it never rises) and doubles after a success.
/// Everything is deterministic: the same evaluations give the same sequence of requests.
class TransferFunctionOptimizer
{
public:
  /// False, with GetMessage() naming the problem and IsDone() true, on bad input (no
  /// variables, an opacity outside [0, 1] or NaN, a goal with a bad modality, range, target
  /// or weight, bad settings).
  bool Initialize(const std::vector<double>& startOpacities,
    const std::vector<VisibilityGoal>& goals, const OptimizerSettings& settings);

  bool IsDone() const { return this->Reason != StopReason::NotDone; }
  /// The opacities the next evaluation must be rendered with.
  const std::vector<double>& GetNextOpacities() const { return this->Next; }
  /// Whether the next evaluation may be a coarse render (a perturbed point's gradient).
  bool GetNextMayBeCoarse() const { return this->NextCoarse; }
  /// Whether goals count inside the ROI (the caller must then fill InROI as well).
  bool NeedsROI() const;
  /// Whether goals count inside structures (the caller fills InStructure / InStructureInROI).
  bool NeedsStructures() const;
  void SetEvaluation(const VisibilityEvaluation& evaluation);
  /// The evaluation could not be made (invalid histograms): stops, keeping the best point.
  void SetEvaluationFailed(const std::string& why);
  void Cancel();

  const std::vector<double>& GetStartOpacities() const { return this->Start; }
  /// The accepted point with the lowest energy (the start until a step is accepted).
  const std::vector<double>& GetBestOpacities() const { return this->Best; }
  const std::vector<OptimizerHistoryRow>& GetHistory() const { return this->History; }
  const std::vector<VisibilityGoal>& GetGoals() const { return this->Goals; }
  StopReason GetStopReason() const { return this->Reason; }
  /// What stopped it, in words (or why Initialize refused).
  const std::string& GetMessage() const { return this->Message; }
  int GetNumberOfIterations() const;
  int GetNumberOfEvaluations() const { return this->Evaluations; }
  /// Evaluations an iteration needs before its line search (for progress bars).
  int GetEvaluationsPerGradient() const;

private:
  enum class Phase
  {
    Start,
    GradientBase,
    Gradient,
    LineSearch
  };
  double Energy(const VisibilityEvaluation& evaluation, std::vector<double>* measures) const;
  bool AllGoalsHold(const std::vector<double>& measures) const;
  void Accept(const std::vector<double>& point, double energy, std::vector<double> measures);
  void BeginGradient();
  void AskPerturbed();
  void AskLineSearch();
  void Stop(StopReason reason, const std::string& message);

  std::vector<double> Start, Best, Next, Gradient;
  std::vector<VisibilityGoal> Goals;
  OptimizerSettings Settings;
  VisibilityEvaluation StartEvaluation;
  std::vector<OptimizerHistoryRow> History;
  Phase State = Phase::Start;
  StopReason Reason = StopReason::InvalidInput;
  std::string Message = "not initialised";
  bool NextCoarse = false;
  double BestEnergy = 0.0, BaseEnergy = 0.0, PerturbedSign = 1.0;
  double Step = 0.0;
  std::size_t Variable = 0;
  int Evaluations = 0;
  std::chrono::steady_clock::time_point Began;
};

} // namespace dualvis

#endif
