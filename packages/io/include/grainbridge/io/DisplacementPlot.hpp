#pragma once
/// \file DisplacementPlot.hpp
/// \brief displacement.png of a run: displacements and rotation of the last step against x0.

#include <string>

namespace grainbridge::io {

/// \brief The displacement plot of an output directory (like Fig. 5 of the seed paper): three
/// stacked panels, axial displacement, transverse displacement and rotation against the reference
/// position x0, of the last step written to `particles.csv` (DE particles as markers, ghost and
/// prescribed particles distinct) and to `nodes.csv` (FE nodes as a line with markers, prescribed
/// nodes distinct), either table may be absent.
///
/// write() puts the gnuplot script `displacement.gp` into the directory and runs `gnuplot` there.
/// The script is the template `tools/displacement.gp` (embedded at build time, the one source of
/// the plot, also used by `tools/plot_displacement.sh`) after a few settings lines (title, which
/// tables). It extracts the last step of each table to `displacement_particles.dat` /
/// `displacement_nodes.dat` (columns x0, axial, transverse, rotation, role) and draws
/// `displacement.png` (terminal `pngcairo`, or `png` when gnuplot lacks cairo). The script stays
/// in the directory: edit it and re-run it there with `gnuplot displacement.gp`.
///
/// Serial: call it on rank 0 only, after the tables are complete.
class DisplacementPlot {
 public:
  static constexpr const char* kScriptFile = "displacement.gp";     ///< written into the directory
  static constexpr const char* kImageFile = "displacement.png";     ///< what gnuplot draws
  static constexpr const char* kParticleData = "displacement_particles.dat";  ///< extracted last step
  static constexpr const char* kNodeData = "displacement_nodes.dat";          ///< extracted last step
  static constexpr const char* kLogFile = "displacement.log";  ///< gnuplot's output, kept if it fails

  /// \param directory output directory of a run, holding `particles.csv` and/or `nodes.csv`
  /// \param title scene title, first line of the figure title (the second: step and time)
  DisplacementPlot(std::string directory, std::string title);

  /// Writes `displacement.gp` into the directory and runs gnuplot there (previous plot files are
  /// replaced). Returns the path of `displacement.png`.
  /// \throws InputError the directory has neither `particles.csv` nor `nodes.csv`, or a table
  ///   has not the header the run writes, or no rows
  /// \throws RunError gnuplot is not on PATH, exits with an error (the message quotes its output,
  ///   also left in `displacement.log`) or writes no PNG
  std::string write() const;

  /// The text of `displacement.gp` for the tables present now: the settings lines, then the
  /// template. Checks the tables like write() (same InputError); does not need gnuplot.
  std::string script() const;

  /// True if an executable `gnuplot` is on PATH.
  static bool available();
  /// Full path of the `gnuplot` found on PATH, empty if none.
  static std::string gnuplotPath();

 private:
  std::string directory_, title_;
};

}  // namespace grainbridge::io
