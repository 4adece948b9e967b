#pragma once
/// \file CellForceSweep.hpp
/// \brief One pass over the cells of a rank that writes the internal force of every owned point
/// once: the residual-only path of explicit dynamics (CellKernel::internalForces).

#include <vector>

#include "grainbridge/core/Types.hpp"

namespace grainbridge {

/// \brief f_p = dU_{p-1}/dq_p + dU_p/dq_p for the owned points p of a chain, cell by cell.
///
/// Cell c joins points c and c + 1 (ChainTopology), so the internal force of point p (seed
/// eqs. 3-4 and 21-22, f_int = dU/dQ) is the second half of the gradient of cell p - 1 plus the
/// first half of the gradient of cell p. Visiting the cells in order, a point's force is complete
/// as soon as cell p is done: it is written once (no zeroing pass, no read-modify-write of f), the
/// second half of cell p's gradient carried to point p + 1.
///
/// The kernel calls cells() over consecutive ranges that cover [firstCell, endCell) in order
/// (one range per run of cells of one law: the law is chosen once per range, not per cell), then
/// finish(). \p gradient(c, q_c, committed_c, trial_c, g) writes the 2 kDofsPerPoint entries of
/// dU_c/dq at the cell's local state q_c (committed_c / trial_c: the cell's history, null without).
class CellForceSweep {
 public:
  static constexpr int kCellDofs = 2 * kDofsPerPoint;

  /// \param q displacements of the points from \p qFirstPoint on (kDofsPerPoint each, the overlap
  /// points); \param f forces of the owned points [fFirstPoint, fEndPoint), written;
  /// [firstCell, endCell) the cells touching them; \p committed / \p trial the history of the
  /// cells from firstCell (\p historySize each), null without history.
  /// With \p branched, a cell whose trial failure variable (index \p failureVariable of its
  /// history) differs from the committed one after its evaluation is appended to it: the cells
  /// that changed branch (BranchingResidual). One comparison per cell, of values in cache.
  CellForceSweep(const double* q, long long qFirstPoint, double* f, long long fFirstPoint, long long fEndPoint,
                 long long firstCell, long long endCell, const double* committed = nullptr,
                 double* trial = nullptr, int historySize = 0, int failureVariable = -1,
                 std::vector<long long>* branched = nullptr)
      : q_(q), f_(f), committed_(committed), trial_(trial), qFirst_(qFirstPoint), fFirst_(fFirstPoint),
        fEnd_(fEndPoint), firstCell_(firstCell), endCell_(endCell), nh_(historySize),
        failure_(committed && trial && branched ? failureVariable : -1), branched_(branched) {}

  long long firstCell() const { return firstCell_; }
  long long endCell() const { return endCell_; }
  bool hasHistory() const { return committed_ != nullptr; }

  /// Evaluates cells [c0, c1) with \p gradient and writes the forces they complete.
  template <class Gradient>
  void cells(long long c0, long long c1, Gradient&& gradient) {
    double g[kCellDofs];
    for (long long c = c0; c < c1; ++c) {
      const double* qc = q_ + (c - qFirst_) * kDofsPerPoint;
      const long long h = (c - firstCell_) * nh_;
      gradient(c, qc, committed_ ? committed_ + h : nullptr, trial_ ? trial_ + h : nullptr, g);
      if (failure_ >= 0 && trial_[h + failure_] != committed_[h + failure_]) branched_->push_back(c);
      if (c >= fFirst_) {  // false only for the cell straddling the boundary with the previous rank
        double* fc = f_ + (c - fFirst_) * kDofsPerPoint;
        for (int i = 0; i < kDofsPerPoint; ++i) fc[i] = carry_[i] + g[i];
      }
      for (int i = 0; i < kDofsPerPoint; ++i) carry_[i] = g[kDofsPerPoint + i];
    }
  }

  /// Writes the owned points after the last cell (the chain's last point: only the cell before
  /// it; a one-point chain: zero).
  void finish() {
    for (long long p = endCell_ > fFirst_ ? endCell_ : fFirst_; p < fEnd_; ++p) {
      double* fp = f_ + (p - fFirst_) * kDofsPerPoint;
      for (int i = 0; i < kDofsPerPoint; ++i) {
        fp[i] = p == endCell_ ? carry_[i] : 0.0;
      }
    }
  }

 private:
  const double* q_;
  double* f_;
  const double* committed_;
  double* trial_;
  long long qFirst_, fFirst_, fEnd_, firstCell_, endCell_;
  long long nh_;
  int failure_;                          ///< failure variable, -1: no record of branch changes
  std::vector<long long>* branched_;
  double carry_[kDofsPerPoint] = {};  ///< the second half of the last cell's gradient
};

}  // namespace grainbridge
