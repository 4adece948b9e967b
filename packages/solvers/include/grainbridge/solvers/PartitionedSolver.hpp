#pragma once
/// \file PartitionedSolver.hpp
/// \brief Static equilibrium in load steps, each solved block-iteratively (block Gauss-Seidel or
/// block Jacobi with constant or Aitken relaxation of the interface block).

#include <memory>
#include <vector>

#include <Thyra_LinearOpWithSolveFactoryBase.hpp>

#include "grainbridge/core/Types.hpp"
#include "grainbridge/solvers/PiroStyleSolver.hpp"

namespace grainbridge::solvers {

class FixedTimeModel;

/// \brief Partitioned (block-iterative) static solver: at each load step t_k = k T / N (as
/// LoadSteppingSolver, "Load Stepping" -> Number of Steps, Final Time) it solves f(x, t_k) = 0 by
/// outer iterations over the caller's blocks of unknowns.
///
/// One outer iteration solves, for every block b in order, f_b(x_b; other blocks fixed) = 0 by
/// Newton (at most "Block Newton Iterations"; W_bb = the block's rows and columns of the model's
/// W = df/dx, solved with the linear solver of the "Piro -> Stratimikos" list, see
/// createLinearSolveFactory). "Gauss-Seidel" uses the newest values of the other blocks, "Jacobi"
/// those of the previous outer iterate. The update r of the LAST block (the interface block) is
/// relaxed, x_I <- x_I,old + omega r, with constant omega ("Relaxation Factor") or Aitken's dynamic
/// omega_{k+1} = -omega_k r_k.(r_{k+1} - r_k) / |r_{k+1} - r_k|^2 (first omega = Relaxation
/// Factor, each later one clipped to [minAitkenFactor(), maxAitkenFactor()], restarted at every
/// load step), or by interface quasi-Newton "IQN-ILS" (Degroote et al. 2009): with r = H(x) - x
/// the unrelaxed update of the fixed-point map H, V = [r_k - r_{k-1}, ...] and W = [H(x_k) -
/// H(x_{k-1}), ...] (newest first, of this load step and of "Reuse Steps" earlier ones, at most
/// "Maximum Columns"), alpha = argmin |D (V alpha + r_k)| by QR and x_{k+1} = H(x_k) + W alpha
/// (D = sqrt |diag W_model| at the start of the step with "Scaling" = Stiffness Diagonal, else
/// I); a column whose part orthogonal to the newer ones is below "Filter Limit" times its norm
/// is deleted (QR2 filter). Without columns (first iteration) x_{k+1} = x_k + omega_0 r_k.
/// IQN-ILS accelerates the unknowns of ALL blocks together (x is the whole state and H one full
/// sweep), under Gauss-Seidel as under Jacobi: a least-squares Jacobian of the last block alone
/// cannot see the stiff coupling modes, and on the transverse coupled seed scene it stagnated
/// (docs/solvers.md).
///
/// Each outer iteration first tests the unrelaxed sweep state H(x) (every block just solved) and
/// returns it when it passes; otherwise it relaxes and tests the relaxed state. Near the
/// round-off floor the sweep state is the cleaner one. A block's Newton solve stops at its
/// Relative Tolerance or when its residual is below 0.1 Tolerance F_ref (below that it only
/// stirs round-off).
///
/// Converged when ||f(x)|| <= Tolerance * F_ref AND ||r|| <= Tolerance * ||x_I||, where F_ref is
/// the largest start-of-step residual ||f(x_{j-1}, t_j)|| of the steps j <= k of this solve (the
/// start of the current step, unless a step starts already in equilibrium, e.g. after the loads
/// stopped ramping, where the earlier steps give the force scale). A step that starts with
/// f = 0 exactly takes no outer iteration. After "Maximum Iterations" the run stops with a
/// RunError naming the load step, t and the residual history of the outer iterations.
///
/// Static solves only: x'' = x' = 0 and W = df/dx (beta = 1, alpha = W_x_dot_dot_coeff = 0).
/// Aitken's factor is a secant of the last block's map x_I -> x_I,new, which exists for two
/// blocks under Gauss-Seidel; with Jacobi or three or more blocks it is a heuristic. Splits
/// whose parts are compliant in bending compared with their coupling converge too slowly for
/// any scalar relaxation and end in the RunError; IQN-ILS solves the chain ones and the
/// transverse coupled seed scene (measurements in docs/solvers.md).
///
/// The model's x space must be a Tpetra vector space and its W_op a Tpetra CrsMatrix (all
/// grainbridge modules). Statistics: statistics().partitionedIterations (sum over steps),
/// .maxPartitionedIterations (of any step), .newtonIterations (block Newton iterations, i.e.
/// linear solves, of all blocks and steps), .lastResidualHistory (||f|| at the start of the last
/// step and after each of its outer iterations); outerIterationsPerStep() per step.
class PartitionedSolver : public PiroStyleSolver {
 public:
  /// \param piroParams the scene's "Piro" list: "Load Stepping", "Stratimikos" (linear solver of
  ///   the block Newton solves) and "Newton" (Relative Tolerance and Step Tolerance of a block
  ///   Newton solve; its Maximum Iterations is replaced by "Block Newton Iterations"; Print
  ///   Iterations prints one line per outer iteration). Its Solver Type must be NOX (static).
  /// \param partitionedParams e.g. the scene's "Coupling -> Partitioned" list, validated here
  ///   against getValidParameters() (InputError naming the parameter).
  /// \param blocks for each block the LOCAL indices (in the Tpetra map of x on this rank) of its
  ///   unknowns; disjoint, together all local indices, each block non-empty on some rank and the
  ///   same number of blocks on every rank (InputError otherwise). The last block is relaxed.
  PartitionedSolver(const Teuchos::RCP<Teuchos::ParameterList>& piroParams,
                    const Teuchos::RCP<Teuchos::ParameterList>& partitionedParams,
                    const Teuchos::RCP<Thyra::ModelEvaluator<double>>& model,
                    std::vector<std::vector<LO>> blocks,
                    const Teuchos::RCP<Piro::ObserverBase<double>>& observer);
  ~PartitionedSolver() override;

  /// Scheme, Relaxation, Relaxation Factor, Reuse Steps, Maximum Columns, Scaling, Filter
  /// Limit, Tolerance, Maximum Iterations, Block Newton Iterations, with defaults and validators.
  static Teuchos::RCP<const Teuchos::ParameterList> getValidParameters();

  /// The range Aitken's factors after the first (Relaxation Factor) are clipped to. Below: for a
  /// contractive iteration with real eigenvalues in (-1, 1) the best constant factor is
  /// 2 / (2 - lambda_min - lambda_max) > 1/2, so a smaller one only slows it down (and Aitken's
  /// estimate drops there, even below 0, when successive updates are not from one linear mode).
  /// Above: a factor omega amplifies every mode with contraction lambda < 1 - 2 / omega; 20
  /// keeps all modes with lambda >= 0.9 contracting and was one of the two best caps measured
  /// (docs/solvers.md, "Partitioned solution").
  static constexpr double minAitkenFactor() { return 0.5; }
  static constexpr double maxAitkenFactor() { return 20.0; }

  /// Outer iterations of every load step of the last evalModel.
  const std::vector<int>& outerIterationsPerStep() const { return iterationsPerStep_; }
  /// Relaxation factors used in the outer iterations of the last load step (IQN-ILS: the
  /// Relaxation Factor in an iteration without difference columns, NaN in a quasi-Newton one).
  const std::vector<double>& lastRelaxationFactors() const { return lastOmegas_; }
  /// IQN-ILS: difference columns used (after the filter) in each outer iteration of the last
  /// load step (0: the constant Relaxation Factor was used); 0 for the other relaxations.
  const std::vector<int>& lastQuasiNewtonColumns() const { return lastColumns_; }

 private:
  void evalModelImpl(const Thyra::ModelEvaluatorBase::InArgs<double>& in,
                     const Thyra::ModelEvaluatorBase::OutArgs<double>& out) const override;

  struct Block;
  /// Newton on block \p b of \p x (in place) with the other blocks fixed, until the block
  /// residual is below \p floor or Relative Tolerance of its start; returns its iterations.
  int solveBlock(Block& b, const Teuchos::RCP<Thyra::VectorBase<double>>& x, double t,
                 const Teuchos::RCP<const Thyra::VectorBase<double>>& p, double floor) const;
  /// f (and W when \p W is not null) of the static problem at (x, t, p).
  void evaluate(const Teuchos::RCP<const Thyra::VectorBase<double>>& x, double t,
                const Teuchos::RCP<const Thyra::VectorBase<double>>& p,
                const Teuchos::RCP<Thyra::VectorBase<double>>& f,
                const Teuchos::RCP<Thyra::LinearOpBase<double>>& W) const;

  Teuchos::RCP<Teuchos::ParameterList> piroParams_;
  Teuchos::ParameterList params_;
  Teuchos::RCP<Thyra::LinearOpWithSolveFactoryBase<double>> lows_;
  std::vector<std::vector<LO>> blockIndices_;
  /// The model at the step's pseudo-time with x' = x'' = 0 and W = df/dx.
  Teuchos::RCP<FixedTimeModel> fixed_;
  /// The blocks with their matrices and linear solvers, built from the structure of W_.
  std::vector<std::unique_ptr<Block>> blocks_;
  /// The model's W, evaluated in place; the block matrices copy their values from it.
  Teuchos::RCP<Thyra::LinearOpBase<double>> W_;
  mutable std::vector<int> iterationsPerStep_;
  mutable std::vector<double> lastOmegas_;
  mutable std::vector<int> lastColumns_;
};

}  // namespace grainbridge::solvers
