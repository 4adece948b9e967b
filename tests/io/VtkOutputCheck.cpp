// vtk_output_check DIR [--stopped]: the VTK output of a grainbridge run (Output -> VTK = true)
// read back with VTK and compared with the run's point tables (compareSeriesWithTable). For every
// table of DIR (particles.csv, nodes.csv) the series must be there and agree, and its .pvd must
// say "run stopped" exactly when --stopped is given; exit 0 if all holds, else 1 with the
// differences. Used by the driver regression tests (tests/driver/CMakeLists.txt).
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "VtkReadBack.hpp"

int main(int argc, char** argv) {
  const bool stopped = argc == 3 && std::string(argv[2]) == "--stopped";
  if (argc != 2 && !stopped) {
    std::cerr << "usage: vtk_output_check OUTPUT_DIR [--stopped]\n";
    return 2;
  }
  const std::string dir = argv[1];
  int sets = 0, problems = 0;
  for (const char* name : {"particles", "nodes"}) {
    if (!std::filesystem::exists(dir + "/" + name + ".csv")) continue;
    ++sets;
    auto bad = grainbridge::test::compareSeriesWithTable(dir, name);
    std::ifstream pvd(dir + "/" + name + ".pvd");
    std::stringstream text;
    text << pvd.rdbuf();
    if ((text.str().find("<!-- run stopped: ") != std::string::npos) != stopped)
      bad.push_back(dir + "/" + name + ".pvd " + (stopped ? "does not say" : "says") + " the run stopped");
    for (const auto& b : bad) std::cerr << "FAIL: " << b << "\n";
    problems += static_cast<int>(bad.size());
    if (bad.empty())
      std::cout << "ok: " << dir << "/" << name << ".pvd agrees with " << name << ".csv ("
                << grainbridge::test::readCollection(dir + "/" + name + ".pvd").size() << " steps)\n";
  }
  if (sets == 0) {
    std::cerr << "FAIL: " << dir << " holds neither particles.csv nor nodes.csv\n";
    return 1;
  }
  return problems ? 1 : 0;
}
