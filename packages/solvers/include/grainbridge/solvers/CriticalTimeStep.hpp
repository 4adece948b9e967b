#pragma once
/// \file CriticalTimeStep.hpp
/// \brief The stability limit of central differences, dt_crit = 2 / omega_max.

#include <Thyra_ModelEvaluator.hpp>

namespace grainbridge::solvers {

class MassMatrixInverse;

/// \brief omega_max^2, the largest eigenvalue of M^-1 K on the free dofs, for a diagonal M.
///
/// K is the model's W_op with (beta, W_x_dot_dot_coeff) = (1, 0) at \p point. We solve the
/// symmetric problem D^-1/2 K D^-1/2 y = lambda y (D = diag M): densely with LAPACK when there
/// are at most 400 free dofs, otherwise with Anasazi's block Krylov-Schur (tolerance 1e-10).
double maxSquaredFrequency(const Thyra::ModelEvaluator<double>& model,
                           const Thyra::ModelEvaluatorBase::InArgs<double>& point,
                           const Thyra::VectorBase<double>& massDiagonal);

/// \brief omega_max^2 of K x = omega^2 M x for any symmetric positive definite M (the coupled mass
/// B^T M B where ghosts lie inside elements, a consistent FE mass).
///
/// A diagonal M takes the path above. Otherwise: LAPACK SYGV on the dense pencil (K, M) up to 400
/// free dofs, above that Anasazi's block Krylov-Schur on M^-1 K (applied with \p Minv's
/// factorization), which is self-adjoint in the M inner product the solver is given.
double maxSquaredFrequency(const Thyra::ModelEvaluator<double>& model,
                           const Thyra::ModelEvaluatorBase::InArgs<double>& point, const MassMatrixInverse& Minv);

/// dt_crit = 2 / sqrt(maxSquaredFrequency(...)), the central-difference stability limit of the
/// linearised system (Belytschko & Hughes 1983; Hughes 1987, sec. 9.1).
double criticalTimeStep(const Thyra::ModelEvaluator<double>& model,
                        const Thyra::ModelEvaluatorBase::InArgs<double>& point,
                        const Thyra::VectorBase<double>& massDiagonal);
/// The same for any symmetric positive definite mass.
double criticalTimeStep(const Thyra::ModelEvaluator<double>& model,
                        const Thyra::ModelEvaluatorBase::InArgs<double>& point, const MassMatrixInverse& Minv);

}  // namespace grainbridge::solvers
