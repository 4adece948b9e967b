// PointTableWriter: a step of many points goes to the file in several writes of whole rows (about
// 1 MiB each, issue 16 point 5); read back, the table must be exactly the rows of every point in
// order, each value round-tripping to the double written (17 significant digits), for steps
// that span several writes and one that fits in one.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "grainbridge/io/PointTableWriter.hpp"

using namespace grainbridge;

namespace {

/// A value of point p, component k at a step: irrational-looking doubles of varied exponents.
double value(long long p, int k, int step) {
  return std::sin(0.001 * static_cast<double>(p) + k + step) * std::pow(10.0, (p % 7) - 3);
}

void checkTable(const std::string& path, long long n, const std::vector<int>& steps) {
  std::ifstream in(path);
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line, "step,time,id,x0,qx,qy,omega,fx,fy,moment,role");
  for (int step : steps)
    for (long long p = 0; p < n; ++p) {
      ASSERT_TRUE(std::getline(in, line)) << "the table ends at step " << step << ", point " << p;
      std::istringstream row(line);
      std::string cell;
      std::vector<std::string> cells;
      while (std::getline(row, cell, ',')) cells.push_back(cell);
      ASSERT_EQ(cells.size(), 11u) << line;
      EXPECT_EQ(std::atoll(cells[0].c_str()), step);
      EXPECT_EQ(std::strtod(cells[1].c_str(), nullptr), 1e-7 * step);
      ASSERT_EQ(std::atoll(cells[2].c_str()), p) << "rows out of order at step " << step;
      EXPECT_EQ(std::strtod(cells[3].c_str(), nullptr), 1e-3 * static_cast<double>(p));
      for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(std::strtod(cells[4 + k].c_str(), nullptr), value(p, k, step));
        EXPECT_EQ(std::strtod(cells[7 + k].c_str(), nullptr), -value(p, k, step));
      }
      EXPECT_EQ(cells[10], p % 2 ? "free" : "prescribed");
    }
  EXPECT_FALSE(std::getline(in, line)) << "a row after the last step: " << line;
}

void writeAndCheck(long long n) {
  char dirTemplate[] = "/tmp/gb_point_table_XXXXXX";
  ASSERT_NE(::mkdtemp(dirTemplate), nullptr);
  const std::string dir = dirTemplate;
  io::PointSet points;
  points.name = "particles";
  for (long long p = 0; p < n; ++p) {
    points.x0.push_back(1e-3 * static_cast<double>(p));
    points.roles.push_back(p % 2 ? "free" : "prescribed");
  }
  {
    io::PointTableWriter writer(dir, {"particles.csv", {"qx", "qy", "omega"}, {"fx", "fy", "moment"}}, points);
    for (int step : {0, 3}) {
      std::vector<double> q(static_cast<size_t>(3 * n)), f(q.size());
      for (long long p = 0; p < n; ++p)
        for (int k = 0; k < 3; ++k) {
          q[static_cast<size_t>(3 * p + k)] = value(p, k, step);
          f[static_cast<size_t>(3 * p + k)] = -value(p, k, step);
        }
      writer.write(step, 1e-7 * step, q, f, {});
    }
    writer.finish("");
  }
  checkTable(dir + "/particles.csv", n, {0, 3});
  std::filesystem::remove_all(dir);
}

}  // namespace

TEST(PointTableWriter, AStepOfManyWritesIsEveryRowInOrder) {
  // About 200 bytes per row: 30,000 rows are about 6 MiB, six writes per step.
  writeAndCheck(30000);
}

TEST(PointTableWriter, AStepOfOneWriteIsEveryRowInOrder) { writeAndCheck(50); }
