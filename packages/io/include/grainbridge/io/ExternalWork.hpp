#pragma once
/// \file ExternalWork.hpp
/// \brief The work of a module's surroundings (loads and reactions of held dofs), accumulated
/// step by step at O(loaded + prescribed dofs) per step, without evaluating the model.

#include <string>
#include <vector>

#include "grainbridge/core/PhysicsModule.hpp"
#include "grainbridge/core/Types.hpp"

namespace grainbridge {
class Checkpoint;
}

namespace grainbridge::io {

/// \brief W_ext of one module by the trapezoidal rule over every step,
///
///   W_ext += 1/2 (F_n + F_{n+1}) . (q_{n+1} - q_n),
///
/// with F the force the surroundings apply: f_ext(t) (the Force conditions, lambda = 1) on the
/// free dofs, the reaction M a + f_int on the dofs held by Displacement conditions. F is zero on
/// every free dof without a load, so the dot product has terms only on the loaded and the held
/// dofs: this class keeps their q and F and adds the terms in the order of the owned all-dof map
/// (the order of the full dot product EnergyBalance takes, so on one rank the sum is the same
/// number bit for bit). The loads and the held values come from the conditions alone; only the
/// reaction needs the point fields, and only over an interval in which a held dof moves
/// (prescribedMotion()): over any other interval q_{n+1} - q_n is exactly 0 there.
///
/// At a state where a cell broke (ChainFields::internalJump) a held dof's reaction jumps: the
/// interval that ends there takes its left limit, the next one starts from its right limit, as
/// the explicit step does with the force (BranchingResidual).
///
/// Each rank sums its own dofs' terms (no communication per step); total() sums the ranks.
class ExternalWork {
 public:
  explicit ExternalWork(const PhysicsModule& module);
  /// The same with \p conditions in place of the module's own (they must outlive this object): a
  /// coupled run's modules have every dof free and carry only the Force conditions, so the
  /// Displacement conditions that hold their dofs come from the coupled model
  /// (CoupledModelEvaluator::particleConditions()); a held dof's q is then read from x like a
  /// free one's, which equals lambda g(t) there.
  ExternalWork(const PhysicsModule& module, const BoundaryConditionSet& conditions);

  /// Does any Displacement condition of the module (on any rank: every rank decides the same
  /// without communicating) have another value at \p t1 than at \p t0?
  bool prescribedMotion(double t0, double t1) const;
  /// This rank's sum if the state (\p x the free dofs, time \p t) is the next one: the last
  /// observed state's plus the interval to this one. \p fields, the point fields of this state,
  /// give the reactions of the held dofs; without them the reactions are unknown, which is fine
  /// unless a held dof moves into or out of this state (prescribedMotion()); if it does without
  /// the reactions of both ends, the known end's reaction stands for both. Nothing changes until
  /// accept().
  double trial(const Vector& x, double t, const ChainFields* fields) const;
  /// The state of the last trial() becomes the last observed state.
  void accept();
  /// This rank's sum up to the last accepted state.
  double localSum() const { return local_; }
  /// Collective: \p local (this rank's localSum() or trial()) summed over the ranks: W_ext.
  double total(double local) const;

  /// Collective: every rank's sum into record \p name (rank 0 sets it).
  void save(Checkpoint& checkpoint, const std::string& name) const;
  /// Continues from \p checkpoint at the state (\p x, \p t, \p fields). With as many ranks as the
  /// run that wrote it, each rank takes its own sum back (the same numbers as an uninterrupted
  /// run); with another rank count rank 0 takes their sum. A checkpoint without the record (an
  /// older version) gives rank 0 \p olderTotal, the W_ext that version saved.
  void resume(const Checkpoint& checkpoint, const std::string& name, const Vector& x, double t,
              const ChainFields& fields, double olderTotal);
  /// Starts accumulating at the state (\p x, \p t, \p fields) with this rank's sum \p local
  /// so far: a module that replaced another mid-run (a DE window that grew, docs/adaptivity.md)
  /// carries on the W_ext of the module it replaced (its total on one rank, 0 on the others).
  void continueFrom(double local, const Vector& x, double t, const ChainFields& fields);

 private:
  /// One owned dof whose F can be non-zero: loaded (free) or held.
  struct Dof {
    LO allLid;
    LO freeLid;                                    ///< -1 for a held dof
    const DofCondition* held;                      ///< its Displacement condition, or null
    std::vector<const DofCondition*> loads;        ///< its Force conditions (free dofs)
  };
  /// q and F of every entry of dofs_ at a state (F NaN where a reaction is unknown), and the F
  /// that closes the interval ending there (\p closing: F, or its left limit at a held dof when
  /// a cell broke at this state).
  void sample(const Vector& x, double t, const ChainFields* fields, std::vector<double>& q,
              std::vector<double>& F, std::vector<double>& closing) const;
  /// The interval's terms from the last state to (q, \p closing), summed in dof order.
  double interval(const std::vector<double>& q, const std::vector<double>& closing) const;

  const PhysicsModule& module_;
  std::vector<Dof> dofs_;
  std::vector<const DofCondition*> allHeld_;  ///< every Displacement condition, all ranks
  std::vector<double> lastQ_, lastF_;
  mutable std::vector<double> q_, F_;  ///< scratch of the state being added
  /// F at the end of the interval being added: F_, but the left limit of a held dof's reaction
  /// at a state where a cell broke (ChainFields::internalJump); F_ opens the next interval.
  mutable std::vector<double> closing_;
  bool first_ = true;
  double local_ = 0.0;
};

}  // namespace grainbridge::io
