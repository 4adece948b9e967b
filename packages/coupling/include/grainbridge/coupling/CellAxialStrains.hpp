#pragma once
/// \file CellAxialStrains.hpp
/// \brief The axial strain of every owned cell of a module (a bond of the chain, an element of the
/// beam) at a state: what the strain-based refinement criteria read (issue 15).

#include <functional>
#include <vector>

#include "grainbridge/core/PhysicsModule.hpp"
#include "grainbridge/core/Types.hpp"
#include "grainbridge/coupling/CoupledModelEvaluator.hpp"

namespace grainbridge::coupling {

/// \brief Cell c joins points c and c + 1 at reference positions X_a < X_b (in x); its axial
/// strain is epsilon = (u(c + 1) - u(c)) / (X_b - X_a) from the axial displacements u of its two
/// points. The contact of a striking body is not a cell of the material: its strain is NaN.
struct CellAxialStrain {
  long long cell;
  double xa, xb, strain;
};

/// Collective (imports \p q, the module's owned all-dof state, onto its overlap map): the owned
/// cells of \p module in increasing order.
std::vector<CellAxialStrain> ownedCellAxialStrains(const PhysicsModule& module, const Vector& q);

/// Collective: the largest \p moduleFront(module, q) of \p model's particle and continuum modules
/// at their states \p particles and \p nodes, over all ranks (a criterion's front on both modules).
double frontOverModules(const CoupledModelEvaluator& model, const CoupledModelEvaluator::ModuleState& particles,
                        const CoupledModelEvaluator::ModuleState& nodes,
                        const std::function<double(const PhysicsModule&, const Vector&)>& moduleFront);

}  // namespace grainbridge::coupling
