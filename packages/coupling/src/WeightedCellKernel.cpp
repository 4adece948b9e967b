#include "grainbridge/coupling/WeightedCellKernel.hpp"

#include <stdexcept>

namespace grainbridge::coupling {

WeightedCellKernel::WeightedCellKernel(std::shared_ptr<const CellKernel> kernel,
                                       std::vector<double> cellWeights,
                                       std::vector<double> pointWeights)
    : kernel_(std::move(kernel)),
      cellWeights_(std::move(cellWeights)),
      pointWeights_(std::move(pointWeights)),
      dissipation_(kernel_->dissipationVariables()) {
  for (double w : cellWeights_)
    if (!(w >= 0.0)) throw std::invalid_argument("WeightedCellKernel: negative cell weight");
  for (double w : pointWeights_)
    if (!(w >= 0.0)) throw std::invalid_argument("WeightedCellKernel: negative point weight");
}

void WeightedCellKernel::evaluateCell(long long cell, const double* q, double* energy,
                                      double* gradient, double* hessian) const {
  kernel_->evaluateCell(cell, q, energy, gradient, hessian);
  weigh(cell, energy, gradient, hessian);
}

void WeightedCellKernel::evaluateCellWithHistory(long long cell, const double* q, const double* committed,
                                                 double* trial, double* energy, double* gradient,
                                                 double* hessian) const {
  kernel_->evaluateCellWithHistory(cell, q, committed, trial, energy, gradient, hessian);
  weigh(cell, energy, gradient, hessian);
  // The cell's share of what it dissipated in this step (see the class comment).
  const double w = cellWeight(cell);
  for (int i : dissipation_) trial[i] = committed[i] + w * (trial[i] - committed[i]);
}

void WeightedCellKernel::committedBranchGradient(long long cell, const double* q, const double* committed,
                                                 double* gradient) const {
  kernel_->committedBranchGradient(cell, q, committed, gradient);
  weigh(cell, nullptr, gradient, nullptr);
}

void WeightedCellKernel::weigh(long long cell, double* energy, double* gradient, double* hessian) const {
  const double w = cellWeight(cell);
  if (energy) *energy *= w;
  if (gradient)
    for (int i = 0; i < kCellDofs; ++i) gradient[i] *= w;
  if (hessian)
    for (int i = 0; i < kCellDofs * kCellDofs; ++i) hessian[i] *= w;
}

void WeightedCellKernel::pointMass(long long point, double* m) const {
  kernel_->pointMass(point, m);
  const double w = pointWeight(point);
  for (int i = 0; i < kDofsPerPoint; ++i) m[i] *= w;
}

void WeightedCellKernel::cellMass(long long cell, double* M) const {
  kernel_->cellMass(cell, M);
  const double w = cellWeight(cell);
  for (int i = 0; i < kCellDofs * kCellDofs; ++i) M[i] *= w;
}

}  // namespace grainbridge::coupling
