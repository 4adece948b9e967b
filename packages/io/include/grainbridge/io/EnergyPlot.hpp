#pragma once
/// \file EnergyPlot.hpp
/// \brief energy.png of a run: the energy history from its energy.csv.

#include <string>

namespace grainbridge::io {

/// \brief The energy-history plot of an output directory: T, U, W_ext and the balance
/// T + U - W_ext against time (for a coupled run also the DE, FE and overlap parts), and below
/// the balance's drift relative to max |T + U| (summary.json's max_relative_energy_error).
///
/// write() puts the gnuplot script `energy.gp` into the directory and runs it there through
/// Gnuplot::run(). The script is the template `tools/energy.gp` (embedded at build time) after
/// a few settings lines; it stays in the directory to be edited and re-run (`gnuplot energy.gp`).
///
/// Serial: call it on rank 0 only, after energy.csv is complete.
class EnergyPlot {
 public:
  static constexpr const char* kScriptFile = "energy.gp";   ///< written into the directory
  static constexpr const char* kImageFile = "energy.png";   ///< what gnuplot draws
  static constexpr const char* kLogFile = "energy.log";     ///< gnuplot's output, kept if it fails

  /// \param directory output directory of a run, holding `energy.csv`
  /// \param title scene title, first line of the figure title
  EnergyPlot(std::string directory, std::string title);

  /// The text of `energy.gp`: the settings lines, then the template.
  /// \throws InputError the directory has no `energy.csv`, or its header is not one the run
  ///   writes (step,time,kinetic,potential,external_work,total[,parts]), or it has no rows
  std::string script() const;

  /// Writes `energy.gp` and runs gnuplot (RunError as Gnuplot::run()); returns the PNG's path.
  std::string write() const;

 private:
  std::string directory_, title_;
};

}  // namespace grainbridge::io
