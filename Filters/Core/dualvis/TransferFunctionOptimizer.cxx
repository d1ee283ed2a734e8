// SPDX-FileCopyrightText: Copyright (c) DualVisibility developers
// SPDX-License-Identifier: BSD-3-Clause
#include "dualvis/TransferFunctionOptimizer.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace dualvis
{

double BinnedVisibility::Total() const
{
  double sum = 0.0;
  for (double v : this->Visibility)
  {
    sum += v;
  }
  return sum;
}

double BinnedVisibility::InRange(double low, double high) const
{
  double sum = 0.0;
  for (std::size_t i = 0; i < this->Values.size() && i < this->Visibility.size(); ++i)
  {
    if (this->Values[i] >= low && this->Values[i] <= high)
    {
      sum += this->Visibility[i];
    }
  }
  return sum;
}

namespace
{
/// The structure's histograms a goal counts in, or null where the evaluation lacks them.
const std::array<BinnedVisibility, 2>* StructureOf(
  const VisibilityEvaluation& e, const VisibilityGoal& goal)
{
  const auto& structures = goal.InROI ? e.InStructureInROI : e.InStructure;
  const auto found = structures.find(goal.Structure);
  return found == structures.end() ? nullptr : &found->second;
}

const BinnedVisibility& Region(const VisibilityEvaluation& e, const VisibilityGoal& goal)
{
  static const BinnedVisibility nothing;
  if (!goal.Structure.empty())
  {
    const auto* structure = StructureOf(e, goal);
    return structure ? (*structure)[goal.Modality] : nothing;
  }
  return goal.InROI ? e.InROI[goal.Modality] : e.Whole[goal.Modality];
}

double Square(double x)
{
  return x * x;
}

/// Distance of @a histogram, normalised, to @a target, normalised; -1 on a length mismatch.
double DistributionDistanceOf(const BinnedVisibility& histogram, const std::vector<double>& target,
  DistributionDistance distance)
{
  if (target.size() != histogram.Visibility.size())
  {
    return -1.0;
  }
  const double total = histogram.Total();
  double targetTotal = 0.0;
  for (double t : target)
  {
    targetTotal += t;
  }
  double sum = 0.0;
  for (std::size_t i = 0; i < target.size(); ++i)
  {
    const double p = total > 0.0 ? histogram.Visibility[i] / total : 0.0;
    const double t = targetTotal > 0.0 ? target[i] / targetTotal : 0.0;
    if (distance == DistributionDistance::SquaredL2)
    {
      sum += Square(p - t);
    }
    else if (p > 0.0)
    {
      sum += p * std::log(p / std::max(t, 1e-6)); // Ruiz et al.: D_KL(p || t)
    }
  }
  return sum;
}
} // namespace

double GoalEnergy(const VisibilityGoal& goal, const VisibilityEvaluation& evaluation,
  const VisibilityEvaluation& start, const OptimizerSettings& settings, double* measure)
{
  const BinnedVisibility& region = Region(evaluation, goal);
  double value = 0.0;
  double energy = 0.0;
  switch (goal.Kind)
  {
    case GoalKind::AtLeastShare:
    case GoalKind::AtMostShare:
    {
      // Share of everything of this modality that is visible in the whole view.
      const double total = evaluation.Whole[goal.Modality].Total();
      value = total > 0.0 ? region.InRange(goal.Low, goal.High) / total : 0.0;
      energy = goal.Kind == GoalKind::AtLeastShare
        ? Square(std::max(0.0, goal.Target + settings.Margin - value))
        : Square(std::max(0.0, value - (goal.Target - settings.Margin)));
      break;
    }
    case GoalKind::KeepAtLeast:
    {
      // Nothing visible at the start cannot be lost: the goal holds.
      const double before = Region(start, goal).InRange(goal.Low, goal.High);
      value = before > 0.0 ? region.InRange(goal.Low, goal.High) / before : 1.0;
      energy = Square(std::max(0.0, goal.Target + settings.Margin - value));
      break;
    }
    case GoalKind::Distribution:
      value = DistributionDistanceOf(region, goal.Distribution, settings.Distance);
      energy = value;
      break;
  }
  if (measure)
  {
    *measure = value;
  }
  return goal.Weight * energy;
}

bool GoalHolds(const VisibilityGoal& goal, double measure)
{
  switch (goal.Kind)
  {
    case GoalKind::AtLeastShare:
    case GoalKind::KeepAtLeast:
      return measure >= goal.Target;
    case GoalKind::AtMostShare:
      return measure <= goal.Target;
    case GoalKind::Distribution:
      return false;
  }
  return false;
}

std::string GoalLabel(const VisibilityGoal& goal, const std::string modalityNames[2])
{
  if (!goal.Label.empty())
  {
    return goal.Label;
  }
  std::ostringstream label;
  label << modalityNames[goal.Modality == 0 ? 0 : 1];
  if (goal.Kind != GoalKind::Distribution)
  {
    label << " " << goal.Low << " to " << goal.High;
  }
  label << (goal.Structure.empty() ? "" : " in " + goal.Structure);
  label << (goal.InROI ? " in ROI" : "");
  switch (goal.Kind)
  {
    case GoalKind::AtLeastShare:
      label << " share >= " << goal.Target;
      break;
    case GoalKind::AtMostShare:
      label << " share <= " << goal.Target;
      break;
    case GoalKind::KeepAtLeast:
      label << " kept >= " << goal.Target;
      break;
    case GoalKind::Distribution:
      label << " distribution distance";
      break;
  }
  return label.str();
}

bool TransferFunctionOptimizer::Initialize(const std::vector<double>& startOpacities,
  const std::vector<VisibilityGoal>& goals, const OptimizerSettings& settings)
{
  *this = TransferFunctionOptimizer();
  std::ostringstream problem;
  if (startOpacities.empty())
  {
    problem << "no opacity to optimise (no control point chosen)";
  }
  for (std::size_t i = 0; i < startOpacities.size() && problem.str().empty(); ++i)
  {
    if (!(startOpacities[i] >= 0.0 && startOpacities[i] <= 1.0))
    {
      problem << "start opacity " << i << " is " << startOpacities[i] << ", not in [0, 1]";
    }
  }
  if (goals.empty() && problem.str().empty())
  {
    problem << "no goal";
  }
  for (std::size_t g = 0; g < goals.size() && problem.str().empty(); ++g)
  {
    const VisibilityGoal& goal = goals[g];
    if (goal.Modality != 0 && goal.Modality != 1)
    {
      problem << "goal " << g << ": modality " << goal.Modality << " is not 0 or 1";
    }
    else if (goal.Kind != GoalKind::Distribution && !(goal.Low <= goal.High))
    {
      problem << "goal " << g << ": value range " << goal.Low << " to " << goal.High
              << " is empty or not a number";
    }
    else if (goal.Kind != GoalKind::Distribution && !(goal.Target >= 0.0 && goal.Target <= 1.0))
    {
      problem << "goal " << g << ": target " << goal.Target << " is not in [0, 1]";
    }
    else if (!(goal.Weight > 0.0) || !std::isfinite(goal.Weight))
    {
      problem << "goal " << g << ": weight " << goal.Weight << " is not positive";
    }
    else if (goal.Kind == GoalKind::Distribution && goal.Distribution.empty())
    {
      problem << "goal " << g << ": the target distribution is empty";
    }
    else if (goal.Kind == GoalKind::Distribution)
    {
      double sum = 0.0;
      for (double t : goal.Distribution)
      {
        sum += t;
        if (!(t >= 0.0) || !std::isfinite(t))
        {
          problem << "goal " << g << ": the target distribution has a negative or NaN entry";
          break;
        }
      }
      if (problem.str().empty() && !(sum > 0.0))
      {
        problem << "goal " << g << ": the target distribution sums to 0";
      }
    }
  }
  const OptimizerSettings& s = settings;
  if (problem.str().empty() &&
    (!(s.Lambda >= 0.0) || !std::isfinite(s.Lambda) || s.MaximumIterations < 0 ||
      !(s.FiniteDifferenceStep > 0.0 && s.FiniteDifferenceStep <= 0.5) ||
      !(s.InitialStep > 0.0 && s.InitialStep <= 1.0) ||
      !(s.MinimumStep > 0.0 && s.MinimumStep <= s.InitialStep) || !(s.Tolerance >= 0.0) ||
      !(s.Margin >= 0.0 && s.Margin < 1.0)))
  {
    problem << "settings out of range (Lambda >= 0, MaximumIterations >= 0, "
               "FiniteDifferenceStep in (0, 0.5], 0 < MinimumStep <= InitialStep <= 1, "
               "Tolerance >= 0, Margin in [0, 1))";
  }
  if (!problem.str().empty())
  {
    this->Stop(StopReason::InvalidInput, problem.str());
    return false;
  }
  this->Start = startOpacities;
  this->Best = startOpacities;
  this->Next = startOpacities;
  this->Goals = goals;
  this->Settings = settings;
  this->Step = settings.InitialStep;
  this->State = Phase::Start;
  this->NextCoarse = false;
  this->Reason = StopReason::NotDone;
  this->Message.clear();
  this->Began = std::chrono::steady_clock::now();
  return true;
}

bool TransferFunctionOptimizer::NeedsROI() const
{
  return std::any_of(
    this->Goals.begin(), this->Goals.end(), [](const VisibilityGoal& g) { return g.InROI; });
}

bool TransferFunctionOptimizer::NeedsStructures() const
{
  return std::any_of(this->Goals.begin(), this->Goals.end(),
    [](const VisibilityGoal& g) { return !g.Structure.empty(); });
}

int TransferFunctionOptimizer::GetNumberOfIterations() const
{
  return this->History.empty() ? 0 : this->History.back().Iteration;
}

int TransferFunctionOptimizer::GetEvaluationsPerGradient() const
{
  return static_cast<int>(this->Start.size()) + (this->Settings.CoarseGradients ? 1 : 0);
}

double TransferFunctionOptimizer::Energy(
  const VisibilityEvaluation& evaluation, std::vector<double>* measures) const
{
  double energy = 0.0;
  measures->assign(this->Goals.size(), 0.0);
  for (std::size_t g = 0; g < this->Goals.size(); ++g)
  {
    energy += GoalEnergy(
      this->Goals[g], evaluation, this->StartEvaluation, this->Settings, &(*measures)[g]);
  }
  // The penalty for leaving the user's start: lambda x mean squared change.
  double change = 0.0;
  for (std::size_t i = 0; i < this->Next.size(); ++i)
  {
    change += Square(this->Next[i] - this->Start[i]);
  }
  return energy + this->Settings.Lambda * change / static_cast<double>(this->Next.size());
}

bool TransferFunctionOptimizer::AllGoalsHold(const std::vector<double>& measures) const
{
  for (std::size_t g = 0; g < this->Goals.size(); ++g)
  {
    if (!GoalHolds(this->Goals[g], measures[g]))
    {
      return false;
    }
  }
  return true;
}

void TransferFunctionOptimizer::SetEvaluation(const VisibilityEvaluation& evaluation)
{
  if (this->IsDone())
  {
    return;
  }
  ++this->Evaluations;
  if (this->State == Phase::Start)
  {
    this->StartEvaluation = evaluation;
  }
  for (const VisibilityGoal& goal : this->Goals)
  {
    if (!goal.Structure.empty() && !StructureOf(evaluation, goal))
    {
      // Never read a missing structure as zero visibility: that would be a wrong share.
      this->Stop(StopReason::InvalidEvaluation,
        "the evaluation has no histogram of structure \"" + goal.Structure + "\"" +
          (goal.InROI ? " inside the ROI" : ""));
      return;
    }
    const BinnedVisibility& region = Region(evaluation, goal);
    if (goal.Kind == GoalKind::Distribution && region.Visibility.size() != goal.Distribution.size())
    {
      std::ostringstream why;
      why << "a distribution goal has " << goal.Distribution.size() << " entries, the histogram "
          << region.Visibility.size() << " bins";
      this->Stop(StopReason::InvalidEvaluation, why.str());
      return;
    }
  }
  std::vector<double> measures;
  const double energy = this->Energy(evaluation, &measures);
  switch (this->State)
  {
    case Phase::Start:
      this->Accept(this->Next, energy, measures);
      if (this->AllGoalsHold(measures))
      {
        this->Stop(StopReason::GoalsMet, "every goal holds at the start");
      }
      else if (this->Settings.MaximumIterations == 0)
      {
        this->Stop(StopReason::IterationLimit, "MaximumIterations is 0");
      }
      else
      {
        this->BeginGradient();
      }
      return;
    case Phase::GradientBase:
      this->BaseEnergy = energy;
      this->Variable = 0;
      this->AskPerturbed();
      return;
    case Phase::Gradient:
      this->Gradient[this->Variable] =
        (energy - this->BaseEnergy) / (this->PerturbedSign * this->Settings.FiniteDifferenceStep);
      ++this->Variable;
      if (this->Variable < this->Best.size())
      {
        this->AskPerturbed();
      }
      else
      {
        this->AskLineSearch();
      }
      return;
    case Phase::LineSearch:
      if (energy < this->BestEnergy)
      {
        const double previous = this->BestEnergy;
        this->Accept(this->Next, energy, measures);
        this->Step = std::min(1.0, 2.0 * this->Step);
        if (this->AllGoalsHold(measures) &&
          std::none_of(this->Goals.begin(), this->Goals.end(),
            [](const VisibilityGoal& g) { return g.Kind == GoalKind::Distribution; }))
        {
          this->Stop(StopReason::GoalsMet, "every goal holds");
        }
        else if (previous - energy <= this->Settings.Tolerance * previous)
        {
          this->Stop(StopReason::Converged, "the energy fell by less than the tolerance");
        }
        else if (this->GetNumberOfIterations() >= this->Settings.MaximumIterations)
        {
          this->Stop(StopReason::IterationLimit, "MaximumIterations reached");
        }
        else
        {
          this->BeginGradient();
        }
      }
      else
      {
        // The energy would rise (or stay): halve the step, never accept.
        this->Step *= 0.5;
        if (this->Step < this->Settings.MinimumStep)
        {
          this->Stop(StopReason::Converged, "no step along the gradient lowers the energy");
        }
        else
        {
          this->AskLineSearch();
        }
      }
      return;
  }
}

void TransferFunctionOptimizer::Accept(
  const std::vector<double>& point, double energy, std::vector<double> measures)
{
  const bool start = this->History.empty();
  this->Best = point;
  this->BestEnergy = energy;
  OptimizerHistoryRow row;
  row.Iteration = start ? 0 : this->History.back().Iteration + 1;
  row.Energy = energy;
  row.Measures = std::move(measures);
  row.Renders = this->Evaluations;
  row.Seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - this->Began).count();
  this->History.push_back(std::move(row));
}

void TransferFunctionOptimizer::BeginGradient()
{
  this->Gradient.assign(this->Best.size(), 0.0);
  this->Variable = 0;
  if (this->Settings.CoarseGradients)
  {
    // Differences need their base at the same level of detail as the perturbed renders.
    this->State = Phase::GradientBase;
    this->Next = this->Best;
    this->NextCoarse = true;
    return;
  }
  this->BaseEnergy = this->BestEnergy;
  this->AskPerturbed();
}

void TransferFunctionOptimizer::AskPerturbed()
{
  this->State = Phase::Gradient;
  this->Next = this->Best;
  const double h = this->Settings.FiniteDifferenceStep;
  // Forward differences, backward at the top of [0, 1].
  this->PerturbedSign = this->Best[this->Variable] + h <= 1.0 ? 1.0 : -1.0;
  this->Next[this->Variable] += this->PerturbedSign * h;
  this->NextCoarse = this->Settings.CoarseGradients;
}

void TransferFunctionOptimizer::AskLineSearch()
{
  this->State = Phase::LineSearch;
  this->NextCoarse = false;
  double largest = 0.0;
  for (double g : this->Gradient)
  {
    largest = std::max(largest, std::abs(g));
  }
  if (!(largest > 0.0) || !std::isfinite(largest))
  {
    this->Stop(StopReason::Converged, "the energy does not change with any opacity");
    return;
  }
  // Projected step: the largest change is Step, then clamped into [0, 1].
  bool moved = false;
  for (std::size_t i = 0; i < this->Best.size(); ++i)
  {
    const double x = this->Best[i] - this->Step * this->Gradient[i] / largest;
    this->Next[i] = std::min(1.0, std::max(0.0, x));
    moved = moved || this->Next[i] != this->Best[i];
  }
  if (!moved)
  {
    this->Stop(StopReason::Converged, "the gradient points out of [0, 1] at every opacity");
  }
}

void TransferFunctionOptimizer::SetEvaluationFailed(const std::string& why)
{
  if (!this->IsDone())
  {
    this->Stop(StopReason::InvalidEvaluation, why);
  }
}

void TransferFunctionOptimizer::Cancel()
{
  if (!this->IsDone())
  {
    this->Stop(StopReason::Cancelled, "asked to stop; the best opacities so far are kept");
  }
}

void TransferFunctionOptimizer::Stop(StopReason reason, const std::string& message)
{
  this->Reason = reason;
  this->Message = message;
  this->Next = this->Best;
  this->NextCoarse = false;
}

} // namespace dualvis
