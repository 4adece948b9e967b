#pragma once
/// \file SceneRunner.hpp
/// \brief The grainbridge driver: scene in, outputs out.

#include <string>

#include <Teuchos_ParameterList.hpp>

namespace grainbridge::app {

/// \brief Reads a scene, validates it against every module's valid parameters, builds the
/// modules, runs the solver named by "Piro -> Solver Type" and writes the outputs.
///
/// Exit codes: 0 success, 2 bad input (nothing that looks like a result is left behind),
/// 3 a run that stopped (the steps up to the last good state are written, summary.json says why).
class SceneRunner {
 public:
  /// The valid top-level entries of a scene; module and solver sublists are validated by them.
  static Teuchos::RCP<const Teuchos::ParameterList> getValidParameters();
  /// Runs the command line; returns the exit code.
  static int main(int argc, char** argv);
  /// Usage text of `grainbridge --help`.
  static std::string usage();
  /// Every valid parameter of every module and solver, as one tree.
  static Teuchos::RCP<const Teuchos::ParameterList> getAllValidParameters();
  /// The scene reference (Markdown) generated from the validators: `grainbridge --print-parameters`
  /// writes it, docs/input-reference.md is its committed copy, a test keeps them equal.
  static void printReference(std::ostream& os);
};

}  // namespace grainbridge::app
