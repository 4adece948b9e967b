#pragma once
/// \file ResumableOutput.hpp
/// \brief The outputs of a run as a checkpoint sees them: saved at a step end, continued on a
/// restart.

#include <Thyra_VectorBase.hpp>

namespace grainbridge {
class Checkpoint;
}

namespace grainbridge::io {

/// \brief An output observer whose state a checkpoint holds (ChainOutputObserver,
/// CoupledOutputObserver): step counters, the energy balance, the state of each file format.
class ResumableOutput {
 public:
  virtual ~ResumableOutput() = default;
  /// Collective: the run stops after the step just observed, whose state this is (a signal,
  /// StopRequest): an output that evaluates only some steps evaluates it now, for its last rows.
  virtual void prepareStop(const Thyra::VectorBase<double>& /*x*/, const Thyra::VectorBase<double>& /*xDot*/,
                           const Thyra::VectorBase<double>& /*xDotDot*/, double /*t*/) {}
  /// The solver hands over the last state observed whole when a run ends, also when a step fails
  /// (evaluateLastGood()): the output need not copy each state it skips in case it is that one.
  virtual void takeLastGoodFromSolver() {}
  /// Collective: (\p x, \p xDot, \p xDotDot, \p t) may be the state the output observed last (it
  /// compares \p t with that state's time); if it is, and the output skipped it, it evaluates it
  /// now, for the last rows finish() writes. Called when the run ends, by a failing step too.
  virtual void evaluateLastGood(const Thyra::VectorBase<double>& /*x*/, const Thyra::VectorBase<double>& /*xDot*/,
                                const Thyra::VectorBase<double>& /*xDotDot*/, double /*t*/) {}
  /// Collective: its state at the end of the step just observed, into records output.* of
  /// \p checkpoint (set on rank 0).
  virtual void saveCheckpoint(Checkpoint& checkpoint) const = 0;
  /// Collective: continues from \p checkpoint, whose step's state is (\p x, \p xDot, \p xDotDot,
  /// \p t) and whose history the model already holds: the energy balance goes on from that step
  /// and every file is continued after the last step written by then (OutputFile::resume()).
  virtual void resume(const Checkpoint& checkpoint, const Thyra::VectorBase<double>& x,
                      const Thyra::VectorBase<double>& xDot, const Thyra::VectorBase<double>& xDotDot,
                      double t) = 0;
};

}  // namespace grainbridge::io
