#include "grainbridge/io/EnergyPlot.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

#include "grainbridge/core/Errors.hpp"
#include "grainbridge/io/EnergyPlotTemplate.hpp"  // generated from tools/energy.gp
#include "grainbridge/io/Gnuplot.hpp"

namespace grainbridge::io {

namespace fs = std::filesystem;

namespace {
constexpr const char* kTable = "energy.csv";
constexpr const char* kHeader = "step,time,kinetic,potential,external_work,total";
}  // namespace

EnergyPlot::EnergyPlot(std::string directory, std::string title)
    : directory_(std::move(directory)), title_(std::move(title)) {}

std::string EnergyPlot::script() const {
  const fs::path path = fs::path(directory_) / kTable;
  std::ifstream in(path);
  if (!in) throw InputError("energy plot: cannot read " + path.string());
  std::string first, row;
  std::getline(in, first);
  if (!first.empty() && first.back() == '\r') first.pop_back();
  const std::string header(kHeader);
  if (first.compare(0, header.size(), header) != 0 || (first.size() > header.size() && first[header.size()] != ','))
    throw InputError("energy plot: " + path.string() + " is not the energy table of a run: header '" + first +
                     "', expected '" + header + "[,...]'");
  bool rows = false;
  while (!rows && std::getline(in, row)) rows = row.find_first_not_of(" \t\r") != std::string::npos;
  if (!rows) throw InputError("energy plot: " + path.string() + " has a header but no rows");

  std::ostringstream os;
  os << "# " << kScriptFile << ": written by grainbridge (grainbridge::io::EnergyPlot) from the\n"
     << "# template tools/energy.gp. Edit and re-run it in this directory: gnuplot " << kScriptFile << "\n"
     << "title = " << Gnuplot::quote(title_) << "\n"
     << "table = '" << kTable << "'\n"
     << "output = '" << kImageFile << "'\n\n"
     << kEnergyPlotTemplate;
  return os.str();
}

std::string EnergyPlot::write() const {
  const std::string text = script();  // InputError before anything is written
  return Gnuplot::run(directory_, kScriptFile, text, kImageFile, kLogFile, {}, "energy plot");
}

}  // namespace grainbridge::io
