#pragma once
/// \file CriticalTimeStep.hpp
/// \brief The stability limit of central differences, dt_crit = 2 / omega_max.

#include <Thyra_ModelEvaluator.hpp>

namespace grainbridge::solvers {

/// \brief omega_max^2, the largest eigenvalue of M^-1 K on the free dofs, for a diagonal M.
///
/// K is the model's W_op with (beta, W_x_dot_dot_coeff) = (1, 0) at \p point. We solve the
/// symmetric problem D^-1/2 K D^-1/2 y = lambda y (D = diag M): densely with LAPACK when there
/// are at most 400 free dofs, otherwise with Anasazi's block Krylov-Schur (tolerance 1e-10).
double maxSquaredFrequency(const Thyra::ModelEvaluator<double>& model,
                           const Thyra::ModelEvaluatorBase::InArgs<double>& point,
                           const Thyra::VectorBase<double>& massDiagonal);

/// dt_crit = 2 / sqrt(maxSquaredFrequency(...)), the central-difference stability limit of the
/// linearised system (Belytschko & Hughes 1983; Hughes 1987, sec. 9.1).
double criticalTimeStep(const Thyra::ModelEvaluator<double>& model,
                        const Thyra::ModelEvaluatorBase::InArgs<double>& point,
                        const Thyra::VectorBase<double>& massDiagonal);

}  // namespace grainbridge::solvers
