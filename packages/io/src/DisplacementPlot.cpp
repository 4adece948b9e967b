#include "grainbridge/io/DisplacementPlot.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#include "grainbridge/core/Errors.hpp"
#include "grainbridge/io/Gnuplot.hpp"
#include "grainbridge/io/DisplacementPlotTemplate.hpp"  // generated from tools/displacement.gp

namespace grainbridge::io {

namespace fs = std::filesystem;

namespace {

constexpr const char* kParticleTable = "particles.csv";
constexpr const char* kNodeTable = "nodes.csv";
constexpr const char* kParticleHeader = "step,time,id,x0,qx,qy,omega,fx,fy,moment,role";
constexpr const char* kNodeHeader = "step,time,id,x0,u,v,theta,fu,fv,ftheta,role";

/// True if \p dir/\p name exists; then checks that it is a point table of a run: the header
/// \p header and at least one row (InputError otherwise).
bool checkTable(const fs::path& dir, const char* name, const char* header) {
  const fs::path path = dir / name;
  std::error_code ec;
  if (!fs::exists(path, ec)) return false;
  std::ifstream in(path);
  if (!in) throw InputError("displacement plot: cannot read " + path.string());
  std::string first, row;
  std::getline(in, first);
  if (!first.empty() && first.back() == '\r') first.pop_back();
  if (first != header)
    throw InputError("displacement plot: " + path.string() + " is not a point table of a run: header '" +
                     first + "', expected '" + header + "'");
  while (std::getline(in, row))
    if (row.find_first_not_of(" \t\r") != std::string::npos) return true;
  throw InputError("displacement plot: " + path.string() + " has a header but no rows");
}

}  // namespace

DisplacementPlot::DisplacementPlot(std::string directory, std::string title)
    : directory_(std::move(directory)), title_(std::move(title)) {}

std::string DisplacementPlot::gnuplotPath() { return Gnuplot::path(); }

bool DisplacementPlot::available() { return Gnuplot::available(); }

std::string DisplacementPlot::script() const {
  const fs::path dir(directory_);
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InputError("displacement plot: output directory '" + directory_ + "' does not exist");
  const bool particles = checkTable(dir, kParticleTable, kParticleHeader);
  const bool nodes = checkTable(dir, kNodeTable, kNodeHeader);
  if (!particles && !nodes)
    throw InputError("displacement plot: '" + directory_ + "' has neither " + kParticleTable + " nor " +
                     kNodeTable + ", nothing to plot");

  std::ostringstream os;
  os << "# " << kScriptFile << ": written by grainbridge (grainbridge::io::DisplacementPlot) from the\n"
     << "# template tools/displacement.gp. Edit and re-run it in this directory: gnuplot " << kScriptFile
     << "\n"
     << "title = " << Gnuplot::quote(title_) << "\n"
     << "particles = '" << (particles ? kParticleTable : "") << "'\n"
     << "nodes = '" << (nodes ? kNodeTable : "") << "'\n"
     << "output = '" << kImageFile << "'\n\n"
     << kDisplacementPlotTemplate;
  return os.str();
}

std::string DisplacementPlot::write() const {
  const std::string text = script();  // InputError before anything is written
  return Gnuplot::run(directory_, kScriptFile, text, kImageFile, kLogFile, {kParticleData, kNodeData},
                      "displacement plot");
}

}  // namespace grainbridge::io
