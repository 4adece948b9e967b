#pragma once
/// \file ParticleChainKernel.hpp
/// \brief The DE chain's physics for the assembler: bond energies through the bond kinematics.

#include <memory>

#include "grainbridge/core/CellKernel.hpp"
#include "grainbridge/dem/ParticleChain.hpp"

namespace grainbridge::dem {

/// \brief Cells are bonds, points are particles; lumped particle mass diag(m, m, m_omega).
///
/// The bond kinematics are linear in the particle dofs, [dn, dt, dw]^T = B q with
///   B = [ -1   0    0     1  0    0
///          0  -1  -l_a    0  1  -l_b
///          0   0   -1     0  0    1 ],
/// so the bond force is B^T dU/d(dn,dt,dw) and the stiffness B^T H B (seed eqs. 1-4).
class ParticleChainKernel final : public CellKernel {
 public:
  explicit ParticleChainKernel(std::shared_ptr<const ParticleChain> chain)
      : chain_(std::move(chain)) {}

  std::string pointWord() const override { return "particle"; }
  std::string cellWord() const override { return "bond"; }
  double pointPosition(long long point) const override { return chain_->position(point); }
  void evaluateCell(long long cell, const double* q, double* energy, double* gradient,
                    double* hessian) const override;
  void pointMass(long long point, double* m) const override;
  const ParticleChain& chain() const { return *chain_; }

 private:
  std::shared_ptr<const ParticleChain> chain_;
};

}  // namespace grainbridge::dem
