#pragma once
/// \file Gnuplot.hpp
/// \brief Runs a gnuplot script in an output directory and checks that it drew its image.

#include <string>
#include <vector>

namespace grainbridge::io {

/// \brief The one way grainbridge calls gnuplot (the plots of a run: DisplacementPlot,
/// EnergyPlot). Serial: call it on rank 0 only.
///
/// run() writes the script into the directory, removes the stale files of an earlier plot, and
/// runs `gnuplot -e "cd '<dir>'" <script>` by posix_spawn (no shell to quote for, and no fork()
/// of an MPI process) with stdin from /dev/null and stdout/stderr into a log file. A failing
/// gnuplot removes the (half-drawn) image and keeps the log; success removes the log (only
/// warnings are left in it then).
class Gnuplot {
 public:
  /// Full path of the `gnuplot` found on PATH, empty if none.
  static std::string path();
  /// True if an executable `gnuplot` is on PATH.
  static bool available() { return !path().empty(); }
  /// A gnuplot single-quoted string literal of \p s: ' doubled, line breaks as spaces.
  static std::string quote(const std::string& s);

  /// Writes \p scriptText to \p directory/\p scriptFile and runs it there.
  /// \param what the plot's name in error messages, e.g. "displacement plot"
  /// \param stale files of the directory removed first (the image and the log always are)
  /// \returns the path of \p directory/\p imageFile
  /// \throws RunError gnuplot is not on PATH, cannot be started, exits with an error (the
  ///   message quotes the end of its output) or writes no image
  static std::string run(const std::string& directory, const std::string& scriptFile,
                         const std::string& scriptText, const std::string& imageFile,
                         const std::string& logFile, const std::vector<std::string>& stale,
                         const std::string& what);
};

}  // namespace grainbridge::io
