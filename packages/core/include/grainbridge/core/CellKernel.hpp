#pragma once
/// \file CellKernel.hpp
/// \brief The physics of one module as seen by the assembler: energy, force and stiffness of one
/// two-point cell, and the mass of points and cells.

#include <string>
#include <vector>

#include "grainbridge/core/CellForceSweep.hpp"
#include "grainbridge/core/Types.hpp"

namespace grainbridge {

/// \brief Local physics of a chain module (a DE bond law or a micropolar beam element).
///
/// A cell joins points c and c+1; its local dof vector is
/// q = [q_x^a, q_y^a, omega^a, q_x^b, q_y^b, omega^b] (displacements from the reference state).
/// The kernel returns the cell's stored energy U_c(q), its gradient dU_c/dq (the internal force,
/// seed eqs. 3-4 and 21-22) and its Hessian (the tangent stiffness). Because forces are derived
/// from one energy, f_int = dU/dQ holds by construction and the Jacobian is symmetric.
///
/// *History (optional).* A cell may carry historySize() doubles of history (a plastic opening,
/// a slip, a damage variable). The default is none, and a kernel without history implements only
/// evaluateCell(); the assembler then never calls evaluateCellWithHistory() and stores nothing.
/// A kernel with history overrides historySize(), historyNames(), initialHistory() and
/// evaluateCellWithHistory(), which maps the cell's *committed* history and q to its *trial*
/// history and to the energy, force and (consistent) tangent of the trial state. The assembler
/// (MechanicsModelEvaluator, which holds the CellState) decides when trial becomes committed:
/// docs/architecture-state.md.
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
  /// A kernel with history implements it as the response of the cell from its initial history
  /// (initialHistory()), the trial history discarded; the assembler does not call it then.
  virtual void evaluateCell(long long cell, const double* q, double* energy, double* gradient,
                            double* hessian) const = 0;

  /// \brief The internal forces of the owned points of \p sweep, cells [sweep.firstCell(),
  /// sweep.endCell()) in one pass (the residual-only path of explicit dynamics: no energy, no
  /// Hessian), with the trial history of those cells written as evaluateCellWithHistory() would.
  /// A RunError of a cell (named as evaluateCell() names it) stops the sweep there.
  /// The default calls evaluateCell() / evaluateCellWithHistory() per cell (one virtual call per
  /// cell); a kernel whose cells follow a law known once per range of cells (the DE chain's bond
  /// law) overrides it with a loop in which the law is inlined.
  virtual void internalForces(CellForceSweep& sweep) const;

  /// \name History variables (default: none)
  //@{
  /// Number of history doubles per cell; 0 (the default) means a stateless law.
  virtual int historySize() const { return 0; }
  /// Names of the historySize() variables, for messages and output (e.g. "plastic opening").
  virtual std::vector<std::string> historyNames() const { return {}; }
  /// The history of cell \p cell before any step (historySize() values). Default: zeros.
  virtual void initialHistory(long long /*cell*/, double* h) const {
    for (int i = 0; i < historySize(); ++i) h[i] = 0.0;
  }
  /// Like evaluateCell(), in the trial state reached from the \p committed history of cell
  /// \p cell (historySize() values, read-only) at local state \p q. Writes all historySize()
  /// values of \p trial. The trial history must be a function of (cell, q, committed) only: not
  /// of which outputs are requested (energy, gradient and hessian may each be null) nor of what
  /// \p trial held before. That makes evaluations repeatable (a Newton iteration may evaluate
  /// as often as it likes) and lets two ranks that both evaluate a cell straddling their boundary
  /// compute the same trial history without communication. \p gradient is the derivative of the
  /// incremental potential of the step (for a rate-independent law it is the force of the trial
  /// state) and \p hessian its consistent tangent; \p energy is the stored energy of the trial
  /// state. The default (stateless kernels, trial of size 0) calls evaluateCell().
  virtual void evaluateCellWithHistory(long long cell, const double* q, const double* /*committed*/,
                                       double* /*trial*/, double* energy, double* gradient,
                                       double* hessian) const {
    evaluateCell(cell, q, energy, gradient, hessian);
  }
  /// Index of the history variable that records the failure of a cell (0: intact, > 0: failed,
  /// the value a mode code named by failureModeName()), or -1 (the default: cells cannot fail).
  /// The outputs count and list the failed cells from it (a broken DE bond).
  virtual int failureVariable() const { return -1; }
  /// The word for failure mode \p code (> 0) of failureVariable(), e.g. "tension".
  virtual std::string failureModeName(int /*code*/) const { return "failed"; }
  /// The largest failure mode code: codes 1 to failureModeCount() name the ways a cell fails.
  virtual int failureModeCount() const { return 1; }
  /// The gradient (kCellDofs values) of cell \p cell at local state \p q on the branch of its
  /// \p committed history: the response it has if its failure variable keeps the committed
  /// value, i.e. a cell that fails at \p q still intact. It is the left limit f^- of the force
  /// at the state where the cell fails (BranchingResidual); evaluateCellWithHistory() gives the
  /// right limit. A kernel whose failureVariable() is >= 0 must implement it; the default throws
  /// std::logic_error.
  virtual void committedBranchGradient(long long cell, const double* q, const double* committed,
                                       double* gradient) const;
  /// Indices of the history variables that accumulate energy dissipated by a cell (friction work,
  /// break energy; named by historyNames()); they only grow, the balance adds their sum to T + U.
  /// Accumulators: no response may depend on them (WeightedCellKernel weighs them). Default: none.
  virtual std::vector<int> dissipationVariables() const { return {}; }
  //@}

  /// An upper bound of how much the cells that stiffen as they are loaded (a Hertz contact that
  /// closes: the DE striker) can raise omega_max^2 of M^-1 K on the free dofs above its value at
  /// the state where the explicit critical step is computed. By Weyl's inequality a cell whose
  /// stiffness stays below k between dofs of masses m_a and m_b adds at most k (1/m_a + 1/m_b).
  /// The explicit critical step adds it (solvers::estimateCriticalTimeStep). Default: 0.
  virtual double stiffeningSquaredFrequency() const { return 0.0; }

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
