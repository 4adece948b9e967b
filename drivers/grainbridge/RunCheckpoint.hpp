#pragma once
/// \file RunCheckpoint.hpp
/// \brief Checkpoints of a transient run (Output -> Checkpoint) and the restart from one
/// (`grainbridge SCENE --restart DIR`). docs/checkpoint.md.

#include <chrono>
#include <functional>
#include <string>

#include <Teuchos_Comm.hpp>
#include <Teuchos_ParameterList.hpp>

#include "grainbridge/core/Checkpoint.hpp"
#include "grainbridge/core/HistoryDependentModel.hpp"
#include "grainbridge/io/ResumableOutput.hpp"
#include "grainbridge/solvers/PiroStyleSolver.hpp"

namespace grainbridge::app {

/// \brief Writes a checkpoint at the step ends a scene asks for, and restarts a run from one.
///
/// A checkpoint holds everything the next step depends on: the solver's state and statistics
/// (solvers::saveStepEnd), the model's committed history (HistoryDependentModel::saveHistory), the
/// outputs' counters, energy balance and VTK series (io::ResumableOutput), plus a header: the
/// format and grainbridge versions, the number of ranks and the scene in canonical form (the
/// validated parameter list without the entries a restart may change: Final Time, Maximum
/// Steps, Output -> Directory, Plot, Energy Plot and Checkpoint). It is written
///  - every Interval steps and every Wall Time Interval seconds (Output -> Checkpoint), and
///  - when the run is interrupted (SIGINT / SIGTERM), whatever the scene says,
/// into io::CheckpointFiles, the last two kept.
class RunCheckpoint {
 public:
  /// The valid parameters of Output -> Checkpoint.
  static void addValidParameters(Teuchos::ParameterList& output);

  /// \param output the scene's validated Output list
  /// \param scene the validated scene (for the canonical form)
  /// \param directory the run's output directory
  RunCheckpoint(const Teuchos::ParameterList& output, const Teuchos::ParameterList& scene, std::string directory,
                Teuchos::RCP<const Teuchos::Comm<int>> comm);

  /// Writes checkpoints at \p solver's step ends (its model's history and \p outputs with it).
  /// InputError if the scene asks for checkpoints and the solver cannot resume (a static solve),
  /// or \p refusal says why this run cannot be checkpointed; then none is written at a stop either.
  void install(solvers::PiroStyleSolver& solver, io::ResumableOutput& outputs, const std::string& refusal = {});

  /// Collective: the newest checkpoint of the directory, read and checked: a checkpoint of this
  /// grainbridge version and of this scene. Nothing is written.
  /// \throws InputError naming the checkpoint and why it cannot be used
  Checkpoint readLatest() const;
  /// Collective: continues \p solver's next run from \p checkpoint (readLatest()): loads the
  /// model's history and hands the solver its resume point; once the integrator accepts it (the
  /// step fits the scene's grid), \p beforeOutputs runs (the directory's end-of-run files are
  /// removed) and the outputs continue their files after the checkpoint's last written step.
  /// \throws InputError the checkpoint does not fit the model
  void restart(solvers::PiroStyleSolver& solver, io::ResumableOutput& outputs, const Checkpoint& checkpoint,
               std::function<void()> beforeOutputs);

  /// The step the last restart() continued from (-1: none).
  long long resumedStep() const { return resumedStep_; }
  /// The scene in the canonical form a checkpoint compares (one line per parameter, with types).
  static std::string canonicalScene(const Teuchos::ParameterList& scene);

 private:
  bool due(const solvers::StepEnd& end);
  void write(const solvers::StepEnd& end, const solvers::PiroStyleSolver& solver, const io::ResumableOutput& outputs);
  Checkpoint read() const;
  void check(const Checkpoint& checkpoint) const;

  std::string directory_, scene_;
  Teuchos::RCP<const Teuchos::Comm<int>> comm_;
  int interval_ = 0;
  double wallInterval_ = 0.0;
  std::chrono::steady_clock::time_point lastWrite_;
  long long resumedStep_ = -1;
};

}  // namespace grainbridge::app
