#pragma once
/// \file MicropolarBeamModel.hpp
/// \brief The micropolar FE module as a Thyra::ModelEvaluator.

#include <memory>

#include <Teuchos_ParameterList.hpp>

#include "grainbridge/core/MechanicsModelEvaluator.hpp"
#include "grainbridge/micropolar/MicropolarBeamElement.hpp"

namespace grainbridge::micropolar {

/// \brief Model evaluator of the 1D micropolar beam (seed eqs. 13-22), built from a scene's
/// "Micropolar Continuum" sublist and distributed over the ranks of \p comm.
///
/// The sublist holds "Material" (MicropolarMaterial), "Cross Section" (BeamCrossSection),
/// "Mesh" (BeamMesh), "Boundary Conditions" (BoundaryConditionSet with key "Nodes"),
/// "Shear Formulation" and "Mass" (see getValidParameters()). The dofs of node i are
/// (x, y, rotation) = (u, v, theta); the free / prescribed split D / D-hat is the core's.
class MicropolarBeamModel final : public MechanicsModelEvaluator {
 public:
  /// Validates \p list (InputError naming the parameter), filling in defaults, and builds the model.
  MicropolarBeamModel(Teuchos::ParameterList& list, const RCP<const Comm>& comm);
  /// The valid parameters of "Micropolar Continuum", with defaults and documentation.
  static Teuchos::RCP<const Teuchos::ParameterList> getValidParameters();

  const MicropolarBeamElement& element() const { return *element_; }
  const BeamMesh& mesh() const { return element_->mesh(); }

 private:
  MicropolarBeamModel(std::shared_ptr<const MicropolarBeamElement> element,
                      Teuchos::ParameterList& list, const RCP<const Comm>& comm);
  std::shared_ptr<const MicropolarBeamElement> element_;
};

}  // namespace grainbridge::micropolar
