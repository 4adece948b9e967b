#pragma once
/// \file PhysicsModule.hpp
/// \brief A physics module as the coupling, the driver and the outputs see it, whatever its
/// physics (the DE chain, the micropolar beam, a later 2D packing).

#include <memory>
#include <string>
#include <vector>

#include <Thyra_StateFuncModelEvaluatorBase.hpp>

#include "grainbridge/core/BoundaryConditions.hpp"
#include "grainbridge/core/CellState.hpp"
#include "grainbridge/core/CellKernel.hpp"
#include "grainbridge/core/ChainTopology.hpp"
#include "grainbridge/core/DofSplit.hpp"
#include "grainbridge/core/HistoryDependentModel.hpp"
#include "grainbridge/core/PointDescription.hpp"
#include "grainbridge/core/UnknownDescription.hpp"

namespace grainbridge {

class MechanicsModelEvaluator;

/// \brief Energies of a state, summed over all ranks.
struct ChainEnergies {
  double kinetic = 0.0;    ///< T = 1/2 v^T M v over all dofs (seed eqs. 4, 22)
  double potential = 0.0;  ///< U = sum of cell energies, 0 in the reference state
  /// Energy dissipated so far, one entry per CellKernel::dissipationVariables() (summed over the
  /// cells); empty for a kernel without dissipation.
  std::vector<double> dissipated;
  /// Cells failed so far (CellKernel::failureVariable() > 0); 0 if cells cannot fail.
  long long failedCells = 0;
  /// Sum of dissipated.
  double totalDissipated() const {
    double d = 0.0;
    for (double x : dissipated) d += x;
    return d;
  }
};

/// \brief A failed cell of a state: its global index and failure mode code (CellKernel::
/// failureVariable(), > 0).
struct CellFailure {
  long long cell = 0;
  int mode = 0;
};

/// \brief Point fields of a state on the owned all-dof map (free and prescribed dofs together).
struct ChainFields {
  RCP<Vector> q, v, a;  ///< displacement, velocity, acceleration
  RCP<Vector> internal; ///< f_int = dU/dq
  RCP<Vector> external; ///< f_ext(t) from the Force conditions
  RCP<Vector> inertia;  ///< M a
  /// f_int^- - f_int^+ (BranchingResidual) when a cell changed branch at this state: the left
  /// limit of the internal force is internal + internalJump, the force of the step that ends
  /// here. Null at every other state.
  RCP<const Vector> internalJump;
  ChainEnergies energies;
  /// The owned cells failed at this state (energies.failedCells of them over all ranks), in cell
  /// order; empty if cells cannot fail. The outputs draw them (broken bonds in VTK).
  std::vector<CellFailure> failures;
};

/// \brief The coupling-facing interface of a module: a Thyra::ModelEvaluator of its free dofs
/// (residual f(x'', x, t, lambda) and W, seed eqs. 2 and 20) together with what the coupling
/// and the outputs need to know of its points.
///
///  - points: numPoints(), spatialDimension() coordinates per point (referencePosition()),
///    dofsPerPoint() dofs per point, pointMass() (translational and rotational, per dof);
///  - dofs: topology() (the owned and overlap all-dof maps, gathers to rank 0), dofSplit()
///    (free / prescribed), conditions(), pointRoles();
///  - residual and W on all dofs: withKernel() with the conditions' Force part only gives the
///    module with every dof free (CoupledModelEvaluator weights its kernel, eqs. 28-29);
///  - energies and point fields of a state: evaluateFields();
///  - words: moduleName(), describeOwnedUnknown() (UnknownDescription), describeDof(), and
///    points(), the description the outputs write (names, radii, how cells are drawn).
///
/// MechanicsModelEvaluator implements it for every module assembled from a CellKernel (the DE
/// chain, dem::ParticleChainModel; the micropolar beam, micropolar::MicropolarBeamModel);
/// moduleRegistry() builds the modules by their scene sublist's name.
class PhysicsModule : public Thyra::StateFuncModelEvaluatorBase<double>,
                      public UnknownDescription,
                      public HistoryDependentModel {
 public:
  /// "DE chain", "Micropolar FE": for messages and summaries.
  virtual const std::string& moduleName() const = 0;
  /// Names of the points and their dofs, radii, how the outputs draw the cells.
  virtual const PointDescription& points() const = 0;
  /// Coordinates per point (points().spatialDimension).
  int spatialDimension() const { return points().spatialDimension; }
  /// Dofs per point, each with global id dofsPerPoint() * point + component.
  virtual int dofsPerPoint() const = 0;
  virtual long long numPoints() const = 0;
  /// Reference coordinates of \p point: spatialDimension() values into \p x. Any rank, any point.
  virtual void referencePosition(long long point, double* x) const = 0;
  /// Mass of \p point per dof (translational components, then rotational inertia):
  /// dofsPerPoint() values into \p m: what a uniform motion of each component moves (lumped
  /// masses as they are, consistent ones row-summed over the component). Any rank, any point.
  virtual void pointMass(long long point, double* m) const = 0;

  /// Owned and overlap all-dof maps, point ownership, gathers to rank 0.
  virtual const ChainTopology& topology() const = 0;
  /// Free / prescribed split of the owned dofs (x is the free part).
  virtual const DofSplit& dofSplit() const = 0;
  /// The module's Displacement and Force conditions.
  virtual const BoundaryConditionSet& conditions() const = 0;
  /// Per point (every point, on every rank): "prescribed" if a Displacement condition holds any
  /// of its dofs, else "free".
  virtual std::vector<std::string> pointRoles() const = 0;

  /// Fields and energies of the state (x, x', x'') at time t; null x' or x'' count as zero.
  ChainFields evaluateFields(const Thyra::VectorBase<double>& x, const Thyra::VectorBase<double>* xDot,
                             const Thyra::VectorBase<double>* xDotDot, double t, double loadFactor = 1.0) const {
    ChainFields fields;
    evaluateFieldsInto(fields, x, xDot, xDotDot, t, loadFactor);
    return fields;
  }
  /// The same into \p fields, whose vectors are overwritten where they are set on this module's
  /// owned all-dof map (and allocated where not): an observer that evaluates every Interval-th
  /// step keeps one set instead of allocating, faulting in and zeroing six vectors each time
  /// (docs/performance.md, "Output cost"). Nothing else may hold those vectors.
  virtual void evaluateFieldsInto(ChainFields& fields, const Thyra::VectorBase<double>& x,
                                  const Thyra::VectorBase<double>* xDot, const Thyra::VectorBase<double>* xDotDot,
                                  double t, double loadFactor = 1.0) const = 0;
  /// "<module>: dof <component> of <point word> <index>" for the owned all-dof \p allDofGid.
  virtual std::string describeDof(GO allDofGid) const = 0;

  /// The physics of one cell (energy, force, stiffness, mass) as the assembler sees it.
  virtual const std::shared_ptr<const CellKernel>& kernelPointer() const = 0;
  /// The committed history of the cells (bond states, failures); null for a stateless kernel.
  virtual const CellState* cellState() const = 0;
  /// Do the cells carry history variables?
  bool hasHistory() const { return cellState() != nullptr; }
  const CellKernel& kernel() const { return *kernelPointer(); }
  /// The same points, dof maps and description, assembled from \p kernel (e.g. this module's
  /// kernel weighted by an energy partition) with \p conditions (e.g. only the Force ones: every
  /// dof free, the residual and W on all dofs).
  virtual RCP<MechanicsModelEvaluator> withKernel(std::shared_ptr<const CellKernel> kernel,
                                                  const BoundaryConditionSet& conditions) const = 0;
};

}  // namespace grainbridge
