#include "grainbridge/solvers/ForceJump.hpp"

#include <stdexcept>

#include <Thyra_TpetraThyraWrappers.hpp>

namespace grainbridge::solvers {

ForceJump::ForceJump(const Thyra::ModelEvaluator<double>& model)
    : model_(model), branching_(dynamic_cast<const BranchingResidual*>(&model)) {}

bool ForceJump::branched() {
  if (!branching_ || !branching_->lastEvaluationBranched()) return false;
  if (Teuchos::is_null(jump_)) jump_ = Thyra::createMember(model_.get_f_space());
  branching_->residualJump(*jump_);
  return true;
}

Teuchos::RCP<const Vector> ForceJump::tpetraJump() const {
  using Extract = Thyra::TpetraOperatorVectorExtraction<double, LO, GO, Node>;
  auto v = Extract::getConstTpetraVector(jump_.getConst());
  if (Teuchos::is_null(v)) throw std::logic_error("ForceJump: the model's f space is not a Tpetra space");
  return v;
}

}  // namespace grainbridge::solvers
