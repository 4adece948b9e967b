#pragma once
/// \file WeightedCellKernel.hpp
/// \brief A module's cell kernel with the energy partition of the overlap applied: the weighted
/// energies of seed eqs. (28)-(29).

#include <memory>
#include <vector>

#include "grainbridge/core/CellKernel.hpp"

namespace grainbridge::coupling {

/// \brief Decorator of a CellKernel that multiplies the energy, force and stiffness of cell c by
/// a weight w_c, the consistent cell mass by w_c and the lumped mass of point p by v_p.
///
/// With w the partition of unity w_DE + w_FE = 1 of the overlap (EnergyPartition), the coupled
/// potential is U = sum_c w_DE,c U_c^Q + sum_e w_FE,e U_e^D (eq. 29) and the kinetic energy
/// T = 1/2 sum_p v_p m_p qdot_p^2 + sum_e w_FE,e T_e (eq. 28). Energy, gradient and Hessian scale
/// together, so forces stay the exact derivative of the weighted energy and the Jacobian stays
/// symmetric. Weight 1 everywhere is the unweighted kernel.
///
/// *Cells that fail and dissipate* (breakable DE bonds, docs/theory/dem-bonds.md). Whether a cell
/// fails is decided by the unweighted law, on the cell's own deformation: a bond of the overlap
/// breaks at the deformation at which the same bond of the full chain breaks (its strength is a
/// property of the grains' contact, not of its share of the energy). What the cell dissipates is
/// its share: the energy a weighted cell stores and releases is w_c times the law's, so the
/// increment of each dissipation variable is weighted,
///   D_c^trial = D_c^committed + w_c (D_c^law - D_c^committed),
/// which keeps T + U + D - W_ext of the coupled system constant as it is for the full chain. This
/// needs the law's response not to depend on its dissipation variables (they are accumulators:
/// CellKernel::dissipationVariables()); the failure variable and every other history variable pass
/// through unweighted.
class WeightedCellKernel final : public CellKernel {
 public:
  /// \param cellWeights one weight per cell (>= 0); \param pointWeights one per point (>= 0).
  WeightedCellKernel(std::shared_ptr<const CellKernel> kernel, std::vector<double> cellWeights,
                     std::vector<double> pointWeights);

  std::string pointWord() const override { return kernel_->pointWord(); }
  std::string cellWord() const override { return kernel_->cellWord(); }
  double pointPosition(long long point) const override { return kernel_->pointPosition(point); }
  void evaluateCell(long long cell, const double* q, double* energy, double* gradient,
                    double* hessian) const override;
  /// History passes through unweighted (a cell's history does not depend on its share of the
  /// energy); energy, force and stiffness are weighted as above.
  int historySize() const override { return kernel_->historySize(); }
  std::vector<std::string> historyNames() const override { return kernel_->historyNames(); }
  void initialHistory(long long cell, double* h) const override { kernel_->initialHistory(cell, h); }
  void evaluateCellWithHistory(long long cell, const double* q, const double* committed, double* trial,
                               double* energy, double* gradient, double* hessian) const override;
  int failureVariable() const override { return kernel_->failureVariable(); }
  std::string failureModeName(int code) const override { return kernel_->failureModeName(code); }
  int failureModeCount() const override { return kernel_->failureModeCount(); }
  /// The law's committed-branch gradient times w_c.
  void committedBranchGradient(long long cell, const double* q, const double* committed,
                               double* gradient) const override;
  std::vector<int> dissipationVariables() const override { return kernel_->dissipationVariables(); }
  /// The law's bound: the weights are at most 1, so a weighted stiffening cell stiffens no more.
  double stiffeningSquaredFrequency() const override { return kernel_->stiffeningSquaredFrequency(); }
  void pointMass(long long point, double* m) const override;
  bool hasCellMass() const override { return kernel_->hasCellMass(); }
  void cellMass(long long cell, double* M) const override;

  double cellWeight(long long cell) const { return cellWeights_[static_cast<size_t>(cell)]; }
  double pointWeight(long long point) const { return pointWeights_[static_cast<size_t>(point)]; }
  const CellKernel& unweighted() const { return *kernel_; }

 private:
  /// Multiplies the outputs that were asked for by w_c.
  void weigh(long long cell, double* energy, double* gradient, double* hessian) const;

  std::shared_ptr<const CellKernel> kernel_;
  std::vector<double> cellWeights_, pointWeights_;
  std::vector<int> dissipation_;  ///< the law's dissipation variables
};

}  // namespace grainbridge::coupling
