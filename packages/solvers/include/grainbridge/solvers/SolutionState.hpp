#pragma once
/// \file SolutionState.hpp
/// \brief The state a second-order time integrator advances: (x_n, x'_n, x''_n, t_n).

#include <Teuchos_RCP.hpp>
#include <Thyra_ModelEvaluator.hpp>
#include <Thyra_VectorBase.hpp>
#include <Thyra_VectorStdOps.hpp>

namespace grainbridge::solvers {

/// \brief Unknowns, their rates and the time of one step (Tempus' SolutionState, reduced to
/// what grainbridge's steppers need). The vectors are the model's free dofs.
struct SolutionState {
  Teuchos::RCP<Thyra::VectorBase<double>> x, v, a;  ///< x_n, x'_n, x''_n
  double t = 0.0;                                  ///< t_n
  long long step = 0;                              ///< n

  /// The state a run starts from: x and x' copied from \p model's nominal values, x'' = 0
  /// (the stepper computes the consistent x''_0), t = 0, step 0.
  static SolutionState nominal(const Thyra::ModelEvaluator<double>& model) {
    const auto in = model.getNominalValues();
    SolutionState s{in.get_x()->clone_v(), in.get_x_dot()->clone_v(), Thyra::createMember(model.get_x_space())};
    Thyra::assign(s.a.ptr(), 0.0);
    return s;
  }
  /// A deep copy (a step that fails is retried from it).
  SolutionState clone() const { return {x->clone_v(), v->clone_v(), a->clone_v(), t, step}; }
  /// Copies \p other's values into this state's vectors (which keep their identity: a stepper
  /// may hold them).
  void assign(const SolutionState& other) {
    Thyra::V_V(x.ptr(), *other.x);
    Thyra::V_V(v.ptr(), *other.v);
    Thyra::V_V(a.ptr(), *other.a);
    t = other.t;
    step = other.step;
  }
};

}  // namespace grainbridge::solvers
