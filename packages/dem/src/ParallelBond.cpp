/// \file ParallelBond.cpp
/// \brief The elastic part of Potyondy & Cundall's (2004) parallel bond, "Parallel Bond".

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "grainbridge/core/ParameterChecks.hpp"
#include "grainbridge/core/Types.hpp"
#include "grainbridge/dem/BondLawRegistry.hpp"
#include "grainbridge/dem/LinearBond.hpp"

namespace grainbridge::dem {

namespace {


/// A cylinder of cement of radius R_bar = lambda min(R_a, R_b) between the particle centres,
/// with normal and shear stiffness per unit area k_n_bar = E / L and k_s_bar = k_n_bar / kappa,
/// L = R_a + R_b (Potyondy & Cundall 2004, eqs. 5-6 and 10; PFC's bond modulus E is taken as the
/// particles' Young's modulus). Its increments
///   dF_n = k_n_bar A du_n,  dF_s = k_s_bar A du_s,  dM_b = k_n_bar I dtheta_b,
/// A = pi R_bar^2, I = pi R_bar^4 / 4, are linear springs on our bond kinematics (dn, dt, dw):
///   k_n = E A / L,  k_t = k_n / kappa,  k_b = E I / L.
/// For particles of moduli E_a != E_b (a heterogeneous chain) the cylinder is two halves of
/// lengths R_a and R_b in series, of the particles' moduli: the compliances add,
/// L / (E A) = R_a / (E_a A) + R_b / (E_b A), so E is the length-weighted harmonic mean
/// E = (R_a + R_b) / (R_a / E_a + R_b / E_b) (docs/theory/dem-bonds.md, section 7); E_a = E_b
/// gives E_a exactly.
/// Its strength (Bond -> Breakable) acts on the same cylinder: BondFailureModel.
std::shared_ptr<const BondLaw> parallelBond(const Teuchos::ParameterList& bond, const BondGeometry& g) {
  requireInRange(bond, "Initial Overlap", g.initialOverlap, 0.0, 0.5 * g.minimumRadius, true);
  const double lambda = bond.get<double>("Bond Radius Multiplier");
  requireInRange(bond, "Bond Radius Multiplier", lambda, 0.0, 1.0);
  const double kappa = getPositive(bond, "Normal To Shear Stiffness Ratio");
  const double R = lambda * std::min(g.radiusA, g.radiusB), L = g.radiusA + g.radiusB;
  const double A = kPi * R * R, I = 0.25 * kPi * R * R * R * R;
  const double Ea = g.youngsModulus, Eb = g.youngsModulusB;
  const double E = Ea == Eb ? Ea : L / (g.radiusA / Ea + g.radiusB / Eb);
  const double kn = E * A / L;
  return std::make_shared<LinearBond>(kn, kn / kappa, E * I / L, R);
}

}  // namespace

void registerParallelBond(BondLawRegistry& registry) {
  registry.add(
      "Parallel Bond", "elastic parallel bond (Potyondy & Cundall 2004): a cemented cylinder of radius "
                       "Bond Radius Multiplier x min(R_a, R_b) and modulus E",
      [] {
        auto valid = Teuchos::rcp(new Teuchos::ParameterList("Bond"));
        valid->set("Bond Radius Multiplier", 1.0, "Parallel Bond: lambda = R_bar / min(R_a, R_b), in (0, 1]");
        valid->set("Normal To Shear Stiffness Ratio", 2.5,
                   "Parallel Bond: kappa = k_n_bar / k_s_bar (> 0); 2.5 as for Potyondy & Cundall's granite");
        return Teuchos::RCP<const Teuchos::ParameterList>(valid);
      },
      parallelBond);
}

}  // namespace grainbridge::dem
