// MassMatrixInverse (issue 16, point 5): a model with a lumped mass (LumpedMass) gives its
// diagonal without the Jacobian's graph or W = M being built. Checked against the path every
// other model takes, the assembled W = M of the same model seen through a plain
// Thyra::ModelEvaluatorDelegatorBase (which is not a LumpedMass): the same M^-1, and the same
// refusal of a free unknown without inertia, named in the scene's words. Runs on 1 and 2 ranks
// (solvers_mass_matrix_inverse_test_np2).
#include <gtest/gtest.h>

#include <string>

#include <Thyra_ModelEvaluatorDelegatorBase.hpp>
#include <Thyra_VectorStdOps.hpp>
#include <Tpetra_Core.hpp>

#include "LinearSpringCell.hpp"
#include "ModelTesting.hpp"
#include "grainbridge/core/BoundaryConditions.hpp"
#include "grainbridge/core/CellKernel.hpp"
#include "grainbridge/core/ChainTopology.hpp"
#include "grainbridge/core/Errors.hpp"
#include "grainbridge/core/MechanicsModelEvaluator.hpp"
#include "grainbridge/solvers/MassMatrixInverse.hpp"

using namespace grainbridge;

namespace {

/// Linear springs on every component, a different lumped mass at every point (m_p = 1 + p/10,
/// rotational inertia m_p / 20), and optionally no rotational inertia at one point.
class GradedMassKernel final : public CellKernel {
 public:
  explicit GradedMassKernel(long long withoutRotationalInertia = -1) : without_(withoutRotationalInertia) {}
  std::string pointWord() const override { return "node"; }
  std::string cellWord() const override { return "spring"; }
  double pointPosition(long long point) const override { return static_cast<double>(point); }
  void evaluateCell(long long, const double* q, double* energy, double* gradient, double* hessian) const override {
    test::linearSpringCell(1.0, q, energy, gradient, hessian);
  }
  void pointMass(long long point, double* m) const override {
    m[0] = m[1] = 1.0 + 0.1 * static_cast<double>(point);
    m[2] = point == without_ ? 0.0 : m[0] / 20.0;
  }

 private:
  long long without_;
};

/// The model with point 0 clamped (x, y, rotation): the free dofs are points 1..N-1.
RCP<MechanicsModelEvaluator> clampedChain(long long points, long long withoutRotationalInertia = -1) {
  Teuchos::ParameterList list("Boundary Conditions");
  Teuchos::ParameterList& c = list.sublist("clamp");
  c.set("Type", "Displacement");
  c.set("Nodes", Teuchos::Array<int>(1, 0));
  c.set("Components", Teuchos::Array<std::string>(std::vector<std::string>{"x", "y", "rotation"}));
  return rcp(new MechanicsModelEvaluator(rcp(new ChainTopology(points, Tpetra::getDefaultComm())),
                                         std::make_shared<GradedMassKernel>(withoutRotationalInertia),
                                         BoundaryConditionSet::create(list, points, "Nodes"), "test chain"));
}

/// The model as a plain Thyra::ModelEvaluator: everything forwarded, but not a LumpedMass (nor an
/// UnknownDescription), so MassMatrixInverse assembles W = M.
class PlainModel final : public Thyra::ModelEvaluatorDelegatorBase<double> {
 public:
  explicit PlainModel(const RCP<const Thyra::ModelEvaluator<double>>& model) { initialize(model); }

 private:
  void evalModelImpl(const Thyra::ModelEvaluatorBase::InArgs<double>& in,
                     const Thyra::ModelEvaluatorBase::OutArgs<double>& out) const override {
    getUnderlyingModel()->evalModel(in, out);
  }
};

/// M^-1 applied to a vector of ones: the inverse diagonal, entry by entry (gathered on every rank).
std::vector<double> inverseDiagonal(const solvers::MassMatrixInverse& Minv,
                                    const Thyra::VectorSpaceBase<double>& space) {
  auto ones = Thyra::createMember(space), a = Thyra::createMember(space);
  Thyra::assign(ones.ptr(), 1.0);
  Minv.apply(*ones, *a);
  return test::gatherAll(*a);
}

}  // namespace

TEST(MassMatrixInverse, ALumpedMassIsTheDiagonalOfTheAssembledOne) {
  const long long N = 9;
  const auto model = clampedChain(N);
  ASSERT_TRUE(model->hasLumpedMass());
  const auto nominal = model->getNominalValues();
  const solvers::MassMatrixInverse lumped(*model, nominal, Teuchos::null);
  const PlainModel plain(model);
  const solvers::MassMatrixInverse assembled(plain, nominal, Teuchos::null);
  ASSERT_TRUE(lumped.isDiagonal());
  ASSERT_TRUE(assembled.isDiagonal());
  const auto fromLumped = inverseDiagonal(lumped, *model->get_x_space());
  const auto fromW = inverseDiagonal(assembled, *model->get_x_space());
  ASSERT_EQ(fromLumped.size(), static_cast<size_t>(3 * (N - 1)));
  for (size_t i = 0; i < fromLumped.size(); ++i) {
    // Free dof i is component i % 3 of point 1 + i / 3 (point 0 clamped): 1/m of the closed form,
    // bit for bit in both (one division of the same double).
    const double m = 1.0 + 0.1 * static_cast<double>(1 + i / 3);
    EXPECT_EQ(fromLumped[i], 1.0 / (i % 3 == 2 ? m / 20.0 : m)) << "free dof " << i;
    EXPECT_EQ(fromLumped[i], fromW[i]) << "free dof " << i;
  }
}

TEST(MassMatrixInverse, BothPathsRefuseAFreeUnknownWithoutInertia) {
  const auto model = clampedChain(9, 5);
  const auto nominal = model->getNominalValues();
  // The lumped path names the unknown in the model's words (UnknownDescription).
  try {
    const solvers::MassMatrixInverse lumped(*model, nominal, Teuchos::null);
    FAIL() << "a free rotation without inertia was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("the mass matrix has no positive diagonal entry for test chain: dof rotation of node 5"),
              std::string::npos)
        << e.what();
  }
  // The assembled path finds the same unknown: free dof 3 * (5 - 1) + 2 = 14.
  const PlainModel plain(model);
  try {
    const solvers::MassMatrixInverse assembled(plain, nominal, Teuchos::null);
    FAIL() << "a free rotation without inertia was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no positive diagonal entry for free dof 14"), std::string::npos) << e.what();
  }
}
