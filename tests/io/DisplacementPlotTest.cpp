// DisplacementPlot: displacement.png of an output directory from synthetic particles.csv and
// nodes.csv with two steps each; the plot shows the last one. The cases that run gnuplot are
// skipped when gnuplot is not installed; the refusals (no table, wrong header) are not.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "TemporaryDirectoryTest.hpp"
#include "grainbridge/core/Errors.hpp"
#include "grainbridge/io/DisplacementPlot.hpp"

using grainbridge::InputError;
using grainbridge::RunError;
using grainbridge::io::DisplacementPlot;
namespace fs = std::filesystem;

namespace {

class DisplacementPlotTest : public grainbridge::test::TemporaryDirectoryTest {};

using grainbridge::test::readFile;
using grainbridge::test::writeFile;

// Step 0 at rest; step 3 (t = 0.75) with values that identify the point: particle i has
// qx = -(i+1) 1e-9, qy = (i+1) 2e-10, omega = (i+1) 3e-7; node j has u = -(j+1) 1.5e-9,
// v = (j+1) 2.5e-10, theta = (j+1) 3.5e-7. Particles 3 and 4 are ghosts, nodes 0 and 1 prescribed.
constexpr int kParticles = 5, kNodes = 4;

void writeParticles(const fs::path& dir) {
  std::ostringstream os;
  os.precision(17);
  os << "step,time,id,x0,qx,qy,omega,fx,fy,moment,role\n";
  for (int step : {0, 3})
    for (int i = 0; i < kParticles; ++i) {
      const double s = step == 0 ? 0.0 : 1.0;
      const char* role = i == 0 ? "prescribed" : i >= 3 ? "ghost" : "free";
      os << step << ',' << 0.25 * step << ',' << i << ',' << i * 1.0e-3 << ',' << -s * (i + 1) * 1e-9 << ','
         << s * (i + 1) * 2e-10 << ',' << s * (i + 1) * 3e-7 << ",0.5,0,0," << role << '\n';
    }
  writeFile(dir / "particles.csv", os.str());
}

void writeNodes(const fs::path& dir) {
  std::ostringstream os;
  os.precision(17);
  os << "step,time,id,x0,u,v,theta,fu,fv,ftheta,role\n";
  for (int step : {0, 3})
    for (int j = 0; j < kNodes; ++j) {
      const double s = step == 0 ? 0.0 : 1.0;
      const char* role = j <= 1 ? "prescribed" : "free";
      os << step << ',' << 0.25 * step << ',' << j << ',' << (3 + 2 * j) * 1.0e-3 << ','
         << -s * (j + 1) * 1.5e-9 << ',' << s * (j + 1) * 2.5e-10 << ',' << s * (j + 1) * 3.5e-7 << ",0,0,0,"
         << role << '\n';
    }
  writeFile(dir / "nodes.csv", os.str());
}

struct Row {
  double x0, axial, transverse, rotation;
  std::string role;
};

/// The rows of an extracted data file (comment lines skipped) and its comment lines.
std::vector<Row> readData(const fs::path& path, std::string* comments = nullptr) {
  std::ifstream in(path);
  std::vector<Row> rows;
  for (std::string line; std::getline(in, line);) {
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    if (line[line.find_first_not_of(" \t")] == '#') {
      if (comments) *comments += line + "\n";
      continue;
    }
    std::istringstream ls(line);
    Row r;
    ls >> r.x0 >> r.axial >> r.transverse >> r.rotation >> r.role;
    EXPECT_TRUE(static_cast<bool>(ls)) << "unreadable row in " << path << ": " << line;
    rows.push_back(r);
  }
  return rows;
}

void expectPng(const fs::path& path) {
  ASSERT_TRUE(fs::exists(path)) << path;
  const std::string png = readFile(path);
  ASSERT_GE(png.size(), 8u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << "not a PNG: " << path;
  // three panels with a key at 1000 x 1100 pixels: tens of kB; a blank or broken image is far smaller
  EXPECT_GT(png.size(), 15000u) << path;
  EXPECT_LT(png.size(), 5000000u) << path;
}

/// Restores PATH on scope exit.
struct PathGuard {
  std::string saved = std::getenv("PATH") ? std::getenv("PATH") : "";
  ~PathGuard() { ::setenv("PATH", saved.c_str(), 1); }
};

}  // namespace

TEST_F(DisplacementPlotTest, PlotsTheLastStepOfParticlesAndNodes) {
  if (!DisplacementPlot::available()) GTEST_SKIP() << "gnuplot not on PATH";
  writeParticles(dir_);
  writeNodes(dir_);
  const std::string title = "Bob's coupled chain_1 {x}";  // quote and enhanced-text characters
  const std::string image = DisplacementPlot(dir_.string(), title).write();
  EXPECT_EQ(fs::path(image), fs::absolute(dir_) / "displacement.png");
  expectPng(image);

  const std::string script = readFile(dir_ / "displacement.gp");
  EXPECT_NE(script.find("title = 'Bob''s coupled chain_1 {x}'"), std::string::npos) << script.substr(0, 400);
  EXPECT_NE(script.find("particles = 'particles.csv'"), std::string::npos);
  EXPECT_NE(script.find("nodes = 'nodes.csv'"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "displacement.log")) << "the log is removed after a successful run";

  // the extracted data are the rows of step 3 only, every point once, with its role
  std::string comments;
  const auto particles = readData(dir_ / "displacement_particles.dat", &comments);
  EXPECT_NE(comments.find("step 3, t = 0.75"), std::string::npos) << comments;
  ASSERT_EQ(particles.size(), static_cast<size_t>(kParticles));
  for (int i = 0; i < kParticles; ++i) {
    const Row& r = particles[i];
    EXPECT_NEAR(r.x0, i * 1.0e-3, 1e-9);
    EXPECT_NEAR(r.axial, -(i + 1) * 1e-9, 1e-14) << "particle " << i << " is not from the last step";
    EXPECT_NEAR(r.transverse, (i + 1) * 2e-10, 1e-15);
    EXPECT_NEAR(r.rotation, (i + 1) * 3e-7, 1e-12);
    EXPECT_EQ(r.role, i == 0 ? "prescribed" : i >= 3 ? "ghost" : "free");
  }
  comments.clear();
  const auto nodes = readData(dir_ / "displacement_nodes.dat", &comments);
  EXPECT_NE(comments.find("step 3, t = 0.75"), std::string::npos) << comments;
  ASSERT_EQ(nodes.size(), static_cast<size_t>(kNodes));
  for (int j = 0; j < kNodes; ++j) {
    const Row& r = nodes[j];
    EXPECT_NEAR(r.x0, (3 + 2 * j) * 1.0e-3, 1e-9);
    EXPECT_NEAR(r.axial, -(j + 1) * 1.5e-9, 1e-14) << "node " << j << " is not from the last step";
    EXPECT_NEAR(r.transverse, (j + 1) * 2.5e-10, 1e-15);
    EXPECT_NEAR(r.rotation, (j + 1) * 3.5e-7, 1e-12);
    EXPECT_EQ(r.role, j <= 1 ? "prescribed" : "free");
  }
}

TEST_F(DisplacementPlotTest, PlotsAPureDeRunAndReplacesAnOldPlot) {
  if (!DisplacementPlot::available()) GTEST_SKIP() << "gnuplot not on PATH";
  writeParticles(dir_);
  writeFile(dir_ / "displacement.png", "stale");
  writeFile(dir_ / "displacement_nodes.dat", "stale");
  DisplacementPlot(dir_.string(), "").write();
  expectPng(dir_ / "displacement.png");
  EXPECT_NE(readFile(dir_ / "displacement.gp").find("nodes = ''"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "displacement_nodes.dat"));
  EXPECT_EQ(readData(dir_ / "displacement_particles.dat").size(), static_cast<size_t>(kParticles));
}

TEST_F(DisplacementPlotTest, PlotsAPureFeRun) {
  if (!DisplacementPlot::available()) GTEST_SKIP() << "gnuplot not on PATH";
  writeNodes(dir_);
  DisplacementPlot(dir_.string(), "FE cantilever").write();
  expectPng(dir_ / "displacement.png");
  EXPECT_FALSE(fs::exists(dir_ / "displacement_particles.dat"));
  EXPECT_EQ(readData(dir_ / "displacement_nodes.dat").size(), static_cast<size_t>(kNodes));
}

TEST_F(DisplacementPlotTest, RefusesADirectoryWithoutTables) {
  writeFile(dir_ / "energy.csv", "step,time,kinetic,potential,external_work,total\n0,0,0,0,0,0\n");
  DisplacementPlot plot(dir_.string(), "nothing");
  try {
    plot.write();
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("neither particles.csv nor nodes.csv"), std::string::npos) << what;
    EXPECT_NE(what.find(dir_.string()), std::string::npos) << what;
  }
  EXPECT_FALSE(fs::exists(dir_ / "displacement.gp"));
  EXPECT_THROW(DisplacementPlot((dir_ / "missing").string(), "").write(), InputError);
}

TEST_F(DisplacementPlotTest, RefusesTablesThatAreNotPointTables) {
  writeFile(dir_ / "particles.csv", "step,time,id,x0,u,v,theta,fu,fv,ftheta,role\n0,0,0,0,0,0,0,0,0,0,free\n");
  try {
    DisplacementPlot(dir_.string(), "").script();
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("expected 'step,time,id,x0,qx,qy,omega"), std::string::npos) << e.what();
  }
  writeFile(dir_ / "particles.csv", "step,time,id,x0,qx,qy,omega,fx,fy,moment,role\n");
  try {
    DisplacementPlot(dir_.string(), "").script();
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no rows"), std::string::npos) << e.what();
  }
}

TEST_F(DisplacementPlotTest, ScriptIsTheTemplateAfterTheSettings) {
  writeNodes(dir_);
  const std::string script = DisplacementPlot(dir_.string(), "T").script();
  const std::string templ = readFile(fs::path(GB_SOURCE_DIR) / "tools" / "displacement.gp");
  ASSERT_FALSE(templ.empty());
  ASSERT_GE(script.size(), templ.size());
  EXPECT_EQ(script.substr(script.size() - templ.size()), templ)
      << "the embedded template differs from tools/displacement.gp (re-run cmake)";
  EXPECT_NE(script.find("particles = ''"), std::string::npos);
}

TEST_F(DisplacementPlotTest, MissingGnuplotIsARunError) {
  writeNodes(dir_);
  PathGuard guard;
  const fs::path empty = dir_ / "empty-bin";
  fs::create_directories(empty);
  ::setenv("PATH", empty.c_str(), 1);
  EXPECT_FALSE(DisplacementPlot::available());
  EXPECT_EQ(DisplacementPlot::gnuplotPath(), "");
  try {
    DisplacementPlot(dir_.string(), "").write();
    FAIL() << "expected RunError";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("gnuplot not found on PATH"), std::string::npos) << e.what();
  }
}

TEST_F(DisplacementPlotTest, GnuplotFailureIsARunErrorWithItsMessage) {
  if (!DisplacementPlot::available()) GTEST_SKIP() << "gnuplot not on PATH";
  // right header, but no row gnuplot can read: its stats command fails
  writeFile(dir_ / "nodes.csv", "step,time,id,x0,u,v,theta,fu,fv,ftheta,role\nx,y,z,a,b,c,d,e,f,g,free\n");
  try {
    DisplacementPlot(dir_.string(), "").write();
    FAIL() << "expected RunError";
  } catch (const RunError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("gnuplot exited with status"), std::string::npos) << what;
    EXPECT_NE(what.find("displacement.gp"), std::string::npos) << what;
  }
  EXPECT_TRUE(fs::exists(dir_ / "displacement.log"));
  EXPECT_FALSE(fs::exists(dir_ / "displacement.png"));
}

TEST_F(DisplacementPlotTest, ShellToolWritesTheSameScript) {
  if (!DisplacementPlot::available()) GTEST_SKIP() << "gnuplot not on PATH";
  writeParticles(dir_);
  const std::string title = "It's a chain";
  const std::string tool = (fs::path(GB_SOURCE_DIR) / "tools" / "plot_displacement.sh").string();
  const std::string command = "'" + tool + "' '" + dir_.string() + "' \"It's a chain\" > /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  expectPng(dir_ / "displacement.png");
  const std::string fromShell = readFile(dir_ / "displacement.gp");
  const std::string fromClass = DisplacementPlot(dir_.string(), title).script();
  // identical but for the first comment line, which says who wrote the script
  ASSERT_NE(fromShell.find('\n'), std::string::npos);
  EXPECT_EQ(fromShell.substr(fromShell.find('\n')), fromClass.substr(fromClass.find('\n')));
  EXPECT_EQ(readData(dir_ / "displacement_particles.dat").size(), static_cast<size_t>(kParticles));
}
