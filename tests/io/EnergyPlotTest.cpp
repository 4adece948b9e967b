// EnergyPlot: energy.png of an output directory from a synthetic energy.csv (a chain run's and a
// coupled run's header). The cases that run gnuplot are skipped when gnuplot is not installed; the
// refusals (no table, wrong header, no rows) are not.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "InputErrorOf.hpp"
#include "TemporaryDirectoryTest.hpp"
#include "grainbridge/core/Errors.hpp"
#include "grainbridge/io/EnergyPlot.hpp"
#include "grainbridge/io/Gnuplot.hpp"

#ifndef GB_SOURCE_DIR
#error "GB_SOURCE_DIR (the project's source directory) must be defined"
#endif

using grainbridge::InputError;
using grainbridge::RunError;
using grainbridge::io::EnergyPlot;
using grainbridge::io::Gnuplot;
using grainbridge::test::inputErrorOf;
namespace fs = std::filesystem;

namespace {

class EnergyPlotTest : public grainbridge::test::TemporaryDirectoryTest {};

using grainbridge::test::readFile;
using grainbridge::test::writeFile;

constexpr const char* kChainHeader = "step,time,kinetic,potential,external_work,total";

/// A harmonic oscillator's exchange of T and U over 50 steps, with W_ext = 0 and a balance that
/// drifts by 1e-9; \p parts appends the coupled columns (halves of T and U, zero overlaps).
void writeEnergy(const fs::path& dir, bool parts) {
  std::ostringstream os;
  os.precision(17);
  os << kChainHeader;
  if (parts) os << ",kinetic_de,potential_de,kinetic_fe,potential_fe,overlap_de,overlap_fe,constraint";
  os << "\n";
  for (int k = 0; k <= 50; ++k) {
    const double t = 1e-4 * k, T = std::pow(std::sin(0.2 * k), 2), U = std::pow(std::cos(0.2 * k), 2) + 1e-9 * k;
    os << k << ',' << t << ',' << T << ',' << U << ',' << 0.0 << ',' << T + U;
    if (parts) os << ',' << T / 2 << ',' << U / 2 << ',' << T / 2 << ',' << U / 2 << ",0,0,0";
    os << "\n";
  }
  writeFile(dir / "energy.csv", os.str());
}

}  // namespace

TEST_F(EnergyPlotTest, RefusesADirectoryWithoutAnEnergyTable) {
  const auto msg = inputErrorOf([&] { EnergyPlot(dir_.string(), "t").script(); });
  EXPECT_NE(msg.find("energy.csv"), std::string::npos) << msg;
}

TEST_F(EnergyPlotTest, RefusesATableThatIsNotARunsEnergyTable) {
  writeFile(dir_ / "energy.csv", "step,time,qx\n0,0,1\n");
  auto msg = inputErrorOf([&] { EnergyPlot(dir_.string(), "t").script(); });
  EXPECT_NE(msg.find("is not the energy table of a run"), std::string::npos) << msg;
  // A header that merely starts like one (a longer last column name) is not one either.
  writeFile(dir_ / "energy.csv", std::string(kChainHeader) + "s\n0,0,0,0,0,0\n");
  msg = inputErrorOf([&] { EnergyPlot(dir_.string(), "t").script(); });
  EXPECT_NE(msg.find("is not the energy table of a run"), std::string::npos) << msg;
  writeFile(dir_ / "energy.csv", std::string(kChainHeader) + "\n");
  msg = inputErrorOf([&] { EnergyPlot(dir_.string(), "t").script(); });
  EXPECT_NE(msg.find("has a header but no rows"), std::string::npos) << msg;
}

TEST_F(EnergyPlotTest, ScriptIsTheTemplateAfterItsSettings) {
  writeEnergy(dir_, false);
  const std::string script = EnergyPlot(dir_.string(), "It's a test").script();
  EXPECT_NE(script.find("title = 'It''s a test'\n"), std::string::npos) << script.substr(0, 400);
  EXPECT_NE(script.find("table = 'energy.csv'\n"), std::string::npos);
  EXPECT_NE(script.find("output = 'energy.png'\n"), std::string::npos);
  const std::string tmpl = readFile(fs::path(GB_SOURCE_DIR) / "tools" / "energy.gp");
  ASSERT_FALSE(tmpl.empty());
  EXPECT_EQ(script.substr(script.size() - tmpl.size()), tmpl) << "the embedded template is stale";
}

TEST_F(EnergyPlotTest, DrawsThePngOfAChainAndOfACoupledRun) {
  if (!Gnuplot::available()) GTEST_SKIP() << "gnuplot not on PATH";
  for (bool parts : {false, true}) {
    writeEnergy(dir_, parts);
    const std::string png = EnergyPlot(dir_.string(), "energy test").write();
    EXPECT_EQ(fs::path(png), fs::absolute(dir_ / "energy.png"));
    const std::string bytes = readFile(png);
    ASSERT_GT(bytes.size(), 8u) << parts;
    EXPECT_EQ(bytes.substr(1, 3), "PNG") << "not a PNG file";
    EXPECT_TRUE(fs::exists(dir_ / "energy.gp"));
    EXPECT_FALSE(fs::exists(dir_ / "energy.log")) << "the log of a successful plot is removed";
  }
}

TEST_F(EnergyPlotTest, AFailingGnuplotLeavesNoPngAndKeepsItsLog) {
  if (!Gnuplot::available()) GTEST_SKIP() << "gnuplot not on PATH";
  writeFile(dir_ / "energy.png", "an old plot");
  // The right header and a row, but no number in it: the script's own check stops gnuplot.
  writeFile(dir_ / "energy.csv", std::string(kChainHeader) + "\na,b,c,d,e,f\n");
  try {
    EnergyPlot(dir_.string(), "t").write();
    FAIL() << "gnuplot must fail on a table without numbers";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("energy plot: gnuplot exited with status"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir_ / "energy.png")) << "a stale or half-drawn plot must not stay";
  EXPECT_TRUE(fs::exists(dir_ / "energy.log"));
}
