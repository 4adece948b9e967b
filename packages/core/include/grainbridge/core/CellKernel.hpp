#pragma once
/// \file CellKernel.hpp
/// \brief The physics of one module as seen by the assembler: energy, force and stiffness of one
/// two-point cell, and the mass of points and cells.

#include <string>

#include "grainbridge/core/Types.hpp"

namespace grainbridge {

/// \brief Local physics of a chain module (a DE bond law or a micropolar beam element).
///
/// A cell joins points c and c+1; its local dof vector is
/// q = [q_x^a, q_y^a, omega^a, q_x^b, q_y^b, omega^b] (displacements from the reference state).
/// The kernel returns the cell's stored energy U_c(q), its gradient dU_c/dq (the internal force,
/// seed eqs. 3-4 and 21-22) and its Hessian (the tangent stiffness). Because forces are derived
/// from one energy, f_int = dU/dQ holds by construction and the Jacobian is symmetric.
class CellKernel {
 public:
  static constexpr int kCellDofs = 2 * kDofsPerPoint;

  virtual ~CellKernel() = default;

  /// "particle" or "node", for messages and output.
  virtual std::string pointWord() const = 0;
  /// "bond" or "element", for messages.
  virtual std::string cellWord() const = 0;
  /// Reference coordinate x0 of point \p point.
  virtual double pointPosition(long long point) const = 0;

  /// Energy, gradient (kCellDofs) and row-major Hessian (kCellDofs^2) of cell \p cell at
  /// local state \p q; any output may be null. Throws RunError for an inadmissible state
  /// (a separated Hertz bond), naming the cell.
  virtual void evaluateCell(long long cell, const double* q, double* energy, double* gradient,
                            double* hessian) const = 0;

  /// Lumped (diagonal) mass of point \p point: kDofsPerPoint values. Default: none.
  virtual void pointMass(long long /*point*/, double* m) const {
    for (int i = 0; i < kDofsPerPoint; ++i) m[i] = 0.0;
  }

  /// Does the module have a consistent cell mass matrix (FE)?
  virtual bool hasCellMass() const { return false; }
  /// Row-major consistent mass of cell \p cell (kCellDofs^2 values).
  virtual void cellMass(long long /*cell*/, double* M) const {
    for (int i = 0; i < kCellDofs * kCellDofs; ++i) M[i] = 0.0;
  }
};

}  // namespace grainbridge
