#pragma once
/// \file MicropolarBeamElement.hpp
/// \brief The two-node micropolar Timoshenko beam element with axial stretch (seed eqs. 13-20).

#include <memory>

#include "grainbridge/core/CellKernel.hpp"
#include "grainbridge/micropolar/BeamCrossSection.hpp"
#include "grainbridge/micropolar/BeamMesh.hpp"
#include "grainbridge/micropolar/MicropolarMaterial.hpp"

namespace grainbridge::micropolar {

/// \brief Element kernel: points are FE nodes, cells are two-node elements with local dofs
/// q = [u_a, v_a, theta_a, u_b, v_b, theta_b].
///
/// Kinematics (eqs. 13-14): u1 = u(x) - x2 theta(x), u2 = v(x), phi3 = theta(x);
/// eps_11 = u' - x2 theta', gamma^sh = v' - theta. Stresses (eq. 15): sigma_11 = (lambda+2mu+kappa)
/// eps_11, sigma_12 = (mu+kappa) gamma^sh, sigma_21 = mu gamma^sh, m_13 = gamma theta'.
/// Inserting them into the weak form (9)-(10) and integrating over the section gives the stored
/// energy per unit length (docs/theory/micropolar-beam.md)
///
///   W = 1/2 [ EA u'^2 + EI theta'^2 + GA gamma^sh^2 ],
///   EA = (lambda+2mu+kappa) A,  EI = (lambda+2mu+kappa) I + gamma A,  GA = (mu+kappa) A,
///
/// where the antisymmetric term of eq. (10) turns the sigma_21 of eq. (9) into sigma_12.
/// The element energy is U_e = 1/2 q^T K q with K = L B^T diag(EA, GA_e, EI) B, the generalized
/// strains [u', gamma^sh, theta'] = B q taken at the element midpoint (linear u, v, theta;
/// exact for u' and theta', one-point reduced integration for the shear strain):
///  - ShearFormulation::ReducedIntegration: GA_e = GA (locking-free, tip deflection error
///    P L^3 / (12 EI N^2) for a cantilever);
///  - ShearFormulation::Interdependent: GA_e = GA phi/(1+phi), phi = 12 EI/(GA L^2): the residual
///    bending flexibility correction, which makes K identical to the stiffness of the
///    interdependent (cubic v, quadratic theta) interpolation and to the exact Timoshenko element,
///    so nodal values are exact for nodal loads.
/// K is symmetric (the energy is a quadratic form); energy, gradient and Hessian are consistent.
///
/// Mass (eq. 20): consistent linear interpolation of rho A (u, v), rho (I + j A) (theta) and the
/// u-theta coupling -rho S (S = first moment = 0 for the centroidal axis), or the row-sum lumped
/// mass (MassType::Lumped) as point masses.
class MicropolarBeamElement final : public CellKernel {
 public:
  enum class ShearFormulation { ReducedIntegration, Interdependent };
  enum class MassType { Consistent, Lumped };

  MicropolarBeamElement(const MicropolarMaterial& material, const BeamCrossSection& section,
                        std::shared_ptr<const BeamMesh> mesh, ShearFormulation shear,
                        MassType mass);

  /// \name CellKernel
  //@{
  std::string pointWord() const override { return "node"; }
  std::string cellWord() const override { return "element"; }
  double pointPosition(long long node) const override { return mesh_->node(node); }
  void evaluateCell(long long cell, const double* q, double* energy, double* gradient,
                    double* hessian) const override;
  void pointMass(long long node, double* m) const override;
  bool hasCellMass() const override { return massType_ == MassType::Consistent; }
  void cellMass(long long cell, double* M) const override;
  //@}

  /// Row-major 6x6 stiffness of element \p cell.
  void stiffness(long long cell, double* K) const;
  /// Section resultants of element \p cell at state \p q (constant over the element):
  /// axial force N = EA u', shear force V = GA_e gamma^sh (= int sigma_12 dA),
  /// bending moment M = -int x2 sigma_11 dA + int m_13 dA = EI theta' (the second part,
  /// gamma A theta', is the couple-stress moment \p Mc).
  void sectionResultants(long long cell, const double* q, double& N, double& V, double& M,
                         double& Mc) const;

  /// Effective section stiffnesses (eq. 15 integrated over the section).
  double axialStiffness() const { return EA_; }
  double shearStiffness() const { return GA_; }
  double bendingStiffness() const { return EI_; }
  /// GA_e of element \p cell (GA, or GA phi/(1+phi) for the interdependent formulation).
  double elementShearStiffness(long long cell) const;
  /// Mass per unit length rho A and rotary + micro inertia per unit length rho (I + j A).
  double massPerLength() const { return rhoA_; }
  double rotaryInertiaPerLength() const { return rhoIr_; }

  const MicropolarMaterial& material() const { return material_; }
  const BeamCrossSection& section() const { return section_; }
  const BeamMesh& mesh() const { return *mesh_; }
  ShearFormulation shearFormulation() const { return shear_; }
  MassType massType() const { return massType_; }

 private:
  MicropolarMaterial material_;
  BeamCrossSection section_;
  std::shared_ptr<const BeamMesh> mesh_;
  ShearFormulation shear_;
  MassType massType_;
  double EA_, GA_, EI_, rhoA_, rhoIr_, rhoS_;
};

}  // namespace grainbridge::micropolar
