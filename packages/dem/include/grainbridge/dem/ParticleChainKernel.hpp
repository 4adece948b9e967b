#pragma once
/// \file ParticleChainKernel.hpp
/// \brief The DE chain's physics for the assembler: bond energies through the bond kinematics.

#include <memory>
#include <vector>

#include "grainbridge/core/CellKernel.hpp"
#include "grainbridge/dem/ParticleChain.hpp"
#include "grainbridge/dem/Striker.hpp"

namespace grainbridge::dem {

/// \brief Cells are bonds, points are particles; lumped particle mass diag(m, m, m_omega).
///
/// The bond kinematics are linear in the particle dofs, [dn, dt, dw]^T = B q (BondKinematics),
/// so the bond force is B^T dU/d(dn,dt,dw) and the stiffness B^T H B (seed eqs. 1-4).
///
/// *Breakable bonds* (ParticleChain::failure() non-null) carry four history variables per bond:
/// the bond state (BondState: intact, or broken and how), the slip s of the post-break contact's
/// tangential spring, the friction work and the energy released by the break (the bond's stored
/// energy minus the contact's at the breaking state). An intact bond responds with its law and
/// breaks when the trial forces exceed its strength (BondFailureModel); from then on, in the
/// same evaluation, its particles respond as a FrictionalContact whose tangential spring starts
/// unloaded. Without breakable bonds the kernel has no history and the assembler its stateless
/// path. docs/theory/dem-bonds.md, section 6.
///
/// *Striker* (Striker, non-null): one more point after the N particles, the striking body, and
/// one more cell, N - 1, its Hertz contact with the last particle (energy V(delta), force and
/// tangent on the two axial dofs only; a contact cell's history stays at its initial value).
/// docs/theory/dem-contact.md.
class ParticleChainKernel final : public CellKernel {
 public:
  explicit ParticleChainKernel(std::shared_ptr<const ParticleChain> chain,
                               std::shared_ptr<const Striker> striker = nullptr);

  std::string pointWord() const override { return "particle"; }
  std::string cellWord() const override { return "bond"; }
  double pointPosition(long long point) const override {
    return point < chain_->numParticles() ? chain_->position(point) : striker_->referencePosition();
  }
  void evaluateCell(long long cell, const double* q, double* energy, double* gradient,
                    double* hessian) const override;
  /// The residual of explicit dynamics: the bonds run by run of one law type, each run by the
  /// loop its law compiles for its type (BondLaw::sweep, BondSweep: no virtual call per bond),
  /// then the striker's contact; the same numbers as evaluateCell() / evaluateCellWithHistory().
  void internalForces(CellForceSweep& sweep) const override;
  void pointMass(long long point, double* m) const override;
  /// Consecutive bonds [first, end) whose laws have one dynamic type (found once per chain);
  /// \p shared: they are one law object.
  struct LawRun {
    long long first, end;
    bool shared;
  };
  const ParticleChain& chain() const { return *chain_; }
  /// The striker, null if the scene has none.
  const Striker* striker() const { return striker_.get(); }
  /// Is \p cell the striker's contact (the last cell, when there is a striker)?
  bool isContact(long long cell) const { return striker_ && cell == striker_->target(); }
  /// The striker's Striker::squaredFrequencyBound() (0 without a striker).
  double stiffeningSquaredFrequency() const override {
    return striker_ ? striker_->squaredFrequencyBound() : 0.0;
  }

  /// \name History of breakable bonds (none otherwise)
  //@{
  /// History variable indices.
  enum : int { kState = 0, kSlip = 1, kFrictionWork = 2, kBreakEnergy = 3, kHistorySize = 4 };
  int historySize() const override { return chain_->failure() ? kHistorySize : 0; }
  std::vector<std::string> historyNames() const override;
  void initialHistory(long long cell, double* h) const override;
  void evaluateCellWithHistory(long long cell, const double* q, const double* committed, double* trial,
                               double* energy, double* gradient, double* hessian) const override;
  int failureVariable() const override { return chain_->failure() ? kState : -1; }
  std::string failureModeName(int code) const override { return BondFailureModel::modeName(code); }
  int failureModeCount() const override { return kUnbonded; }
  /// A bond intact in \p committed responds with its glued law, whatever its strength (the
  /// force just before it breaks at \p q); a broken bond and the striker's contact as they do in
  /// evaluateCellWithHistory().
  void committedBranchGradient(long long cell, const double* q, const double* committed,
                               double* gradient) const override;
  std::vector<int> dissipationVariables() const override;
  //@}

 private:
  /// The striker's contact cell: Hertz V(delta) on the axial dofs q[0] (particle) and q[3]
  /// (striker).
  void evaluateContact(const double* q, double* energy, double* gradient, double* hessian) const;

  std::shared_ptr<const ParticleChain> chain_;
  std::shared_ptr<const Striker> striker_;
  std::vector<LawRun> runs_;
};

}  // namespace grainbridge::dem
