#include "VtkReadBack.hpp"

#include <cmath>
#include <filesystem>
#include <functional>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>
#include <vtkCallbackCommand.h>
#include <vtkCellData.h>
#include <vtkCellArray.h>
#include <vtkCellType.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkXMLUnstructuredGridReader.h>

namespace grainbridge::test {

namespace {

/// One row of a point table.
struct TableRow {
  long long step = 0, id = 0;
  double time = 0, x0 = 0;
  double q[3] = {0, 0, 0}, f[3] = {0, 0, 0};
  std::string role;
};

/// The comma-separated cells of one table row.
std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream ss(line);
  for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
  return cells;
}

/// The rows of `<name>.csv`, grouped by step in file order.
std::vector<std::pair<long long, std::vector<TableRow>>> readTable(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::pair<long long, std::vector<TableRow>>> steps;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = splitCsv(line);
    if (cells.size() != 11) throw std::runtime_error(path + ": row with " + std::to_string(cells.size()) + " columns");
    TableRow r;
    r.step = std::stoll(cells[0]);
    r.time = std::stod(cells[1]);
    r.id = std::stoll(cells[2]);
    r.x0 = std::stod(cells[3]);
    for (int k = 0; k < 3; ++k) {
      r.q[k] = std::stod(cells[4 + k]);
      r.f[k] = std::stod(cells[7 + k]);
    }
    r.role = cells[10];
    if (steps.empty() || steps.back().first != r.step) steps.emplace_back(r.step, std::vector<TableRow>());
    steps.back().second.push_back(r);
  }
  return steps;
}

int roleCode(const std::string& role) {
  return role == "free" ? 0 : role == "prescribed" ? 1 : role == "ghost" ? 2 : -1;
}

std::string expectedFile(const std::string& name, long long step) {
  std::ostringstream os;
  os << "vtk/" << name << '_';
  os.width(6);
  os.fill('0');
  os << step << ".vtu";
  return os.str();
}

/// One row of bond_failures.csv: the step at which a bond failed and how.
struct FailureRow {
  long long step = 0, bond = 0;
  std::string mode;
};

/// The rows of `bond_failures.csv` (step,time,bond,particle_a,particle_b,mode,...).
std::vector<FailureRow> readFailures(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::string line;
  std::getline(in, line);  // header
  std::vector<FailureRow> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = splitCsv(line);
    if (cells.size() < 6) throw std::runtime_error(path + ": row with " + std::to_string(cells.size()) + " columns");
    rows.push_back({std::stoll(cells[0]), std::stoll(cells[2]), cells[5]});
  }
  return rows;
}

/// The code VtkPointSetWriter documents for a bond failure mode (-2 for an unknown word).
int failureCode(const std::string& mode) {
  const char* modes[] = {"tension", "bending", "shear", "unbonded"};
  for (int k = 0; k < 4; ++k)
    if (mode == modes[k]) return k + 1;
  return -2;
}

/// Each cell of \p grid against the expected cells: \p vertices VTK_VERTEX p, then \p lines
/// VTK_LINE (c, c + 1).
void compareCells(vtkUnstructuredGrid& grid, long long vertices, long long lines,
                  const std::function<void(const std::string&)>& differ) {
  for (long long c = 0; c < vertices + lines; ++c) {
    const bool line = c >= vertices;
    const long long first = line ? c - vertices : c;
    const int type = grid.GetCellType(c);
    vtkIdType count = 0;
    const vtkIdType* ids = nullptr;
    grid.GetCellPoints(c, count, ids);
    const bool ok = line ? (type == VTK_LINE && count == 2 && ids[0] == first && ids[1] == first + 1)
                         : (type == VTK_VERTEX && count == 1 && ids[0] == first);
    if (!ok) differ("cell " + std::to_string(c) + " is not the expected " + (line ? "line" : "vertex"));
  }
}

/// Cell data bond_failure of a particle grid with \p n particles against the failures of
/// bond_failures.csv up to \p step: -1 on every vertex, each bond's mode code (0 intact).
void compareFailures(vtkUnstructuredGrid& grid, long long n, long long step, const std::vector<FailureRow>& failures,
                     const std::function<void(const std::string&)>& differ) {
  vtkDataArray* a = grid.GetCellData()->GetArray("bond_failure");
  if (!a || a->GetNumberOfComponents() != 1 || a->GetNumberOfTuples() != 2 * n - 1) {
    differ("no cell data bond_failure with one value per particle and per bond");
    return;
  }
  std::vector<int> expected(static_cast<size_t>(n - 1), 0);
  for (const FailureRow& r : failures)
    if (r.step <= step && r.bond >= 0 && r.bond < n - 1) expected[static_cast<size_t>(r.bond)] = failureCode(r.mode);
  for (long long c = 0; c < 2 * n - 1; ++c) {
    const double want = c < n ? -1.0 : expected[static_cast<size_t>(c - n)];
    if (a->GetComponent(c, 0) != want)
      differ("bond_failure of cell " + std::to_string(c) + " is " + std::to_string(a->GetComponent(c, 0)) +
             ", bond_failures.csv says " + std::to_string(want));
  }
}

/// Differences of the grid of one step against its table rows (and, for particles whose bonds
/// can fail, against bond_failures.csv: \p failures non-null).
void compareStep(const std::string& where, vtkUnstructuredGrid& grid, const std::string& name,
                 long long step, const std::vector<TableRow>& rows, const std::vector<FailureRow>* failures,
                 std::vector<std::string>& bad) {
  auto differ = [&](const std::string& what) { bad.push_back(where + ": " + what); };
  const long long n = static_cast<long long>(rows.size());
  const bool lines = name == "nodes";
  const long long vertices = lines ? 0 : n, joins = lines || failures ? n - 1 : 0;
  if (grid.GetNumberOfPoints() != n) differ("points " + std::to_string(grid.GetNumberOfPoints()) + " != " + std::to_string(n));
  if (grid.GetNumberOfCells() != vertices + joins)
    differ("cells " + std::to_string(grid.GetNumberOfCells()) + " != " + std::to_string(vertices + joins));
  if (!bad.empty()) return;
  compareCells(grid, vertices, joins, differ);
  if (failures) compareFailures(grid, n, step, *failures, differ);
  else if (grid.GetCellData()->GetNumberOfArrays() != 0) differ("cell data without bond_failures.csv");
  const auto displacement = pointArray(grid, "displacement"), rotation = pointArray(grid, "rotation"),
             force = pointArray(grid, "force"), moment = pointArray(grid, "moment"),
             role = pointArray(grid, "role"), radius = pointArray(grid, "radius");
  const std::pair<const char*, int> shapes[] = {{"displacement", 3}, {"rotation", 1}, {"force", 3},
                                                {"moment", 1}, {"role", 1}};
  for (const auto& [array, components] : shapes)
    if (pointArrayComponents(grid, array) != components)
      differ(std::string("point data ") + array + " has " + std::to_string(pointArrayComponents(grid, array)) +
             " components, expected " + std::to_string(components));
  if (lines != radius.empty()) differ(lines ? "nodes have a radius" : "particles have no radius");
  if (!bad.empty()) return;
  for (long long p = 0; p < n; ++p) {
    const TableRow& r = rows[static_cast<size_t>(p)];
    double x[3];
    grid.GetPoint(p, x);
    const auto i = static_cast<size_t>(p);
    const std::pair<const char*, bool> fields[] = {
        {"position", x[0] == r.x0 && x[1] == 0 && x[2] == 0},
        {"displacement", displacement[3 * i] == r.q[0] && displacement[3 * i + 1] == r.q[1] &&
                             displacement[3 * i + 2] == 0},
        {"rotation", rotation[i] == r.q[2]},
        {"force", force[3 * i] == r.f[0] && force[3 * i + 1] == r.f[1] && force[3 * i + 2] == 0},
        {"moment", moment[i] == r.f[2]},
        {"role", role[i] == roleCode(r.role)},
        {"radius", lines || radius[i] > 0}};
    for (const auto& [field, same] : fields)
      if (!same) differ("point " + std::to_string(p) + ": " + field + " differs from the table row");
  }
  if (fieldValue(grid, "TimeValue") != rows.front().time) differ("field data TimeValue is not the step's time");
  if (fieldValue(grid, "step") != static_cast<double>(step)) differ("field data step is not " + std::to_string(step));
}

}  // namespace

std::vector<CollectionEntry> readCollection(const std::string& pvdPath) {
  boost::property_tree::ptree tree;
  try {
    boost::property_tree::read_xml(pvdPath, tree);
  } catch (const std::exception& e) {
    throw std::runtime_error(pvdPath + " is not well-formed XML: " + e.what());
  }
  const auto& root = tree.get_child("VTKFile");
  if (root.get<std::string>("<xmlattr>.type", "") != "Collection")
    throw std::runtime_error(pvdPath + ": root is not a VTKFile of type Collection");
  std::vector<CollectionEntry> entries;
  for (const auto& [tag, node] : root.get_child("Collection")) {
    if (tag != "DataSet") continue;
    entries.push_back({node.get<double>("<xmlattr>.timestep"), node.get<std::string>("<xmlattr>.file")});
  }
  return entries;
}

vtkSmartPointer<vtkUnstructuredGrid> readGrid(const std::string& vtuPath) {
  auto reader = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
  int complaints = 0;
  auto counter = vtkSmartPointer<vtkCallbackCommand>::New();
  counter->SetClientData(&complaints);
  counter->SetCallback([](vtkObject*, unsigned long, void* data, void*) { ++*static_cast<int*>(data); });
  reader->AddObserver(vtkCommand::ErrorEvent, counter);
  reader->AddObserver(vtkCommand::WarningEvent, counter);
  if (!reader->CanReadFile(vtuPath.c_str())) throw std::runtime_error("VTK cannot read " + vtuPath);
  reader->SetFileName(vtuPath.c_str());
  reader->Update();
  if (complaints) throw std::runtime_error("VTK reported errors reading " + vtuPath);
  vtkSmartPointer<vtkUnstructuredGrid> grid = reader->GetOutput();
  return grid;
}

std::vector<double> pointArray(vtkUnstructuredGrid& grid, const std::string& name) {
  vtkDataArray* a = grid.GetPointData()->GetArray(name.c_str());
  std::vector<double> values;
  if (!a) return values;
  for (vtkIdType t = 0; t < a->GetNumberOfTuples(); ++t)
    for (int c = 0; c < a->GetNumberOfComponents(); ++c) values.push_back(a->GetComponent(t, c));
  return values;
}

int pointArrayComponents(vtkUnstructuredGrid& grid, const std::string& name) {
  vtkDataArray* a = grid.GetPointData()->GetArray(name.c_str());
  return a ? a->GetNumberOfComponents() : 0;
}

double fieldValue(vtkUnstructuredGrid& grid, const std::string& name) {
  vtkDataArray* a = grid.GetFieldData()->GetArray(name.c_str());
  return a && a->GetNumberOfTuples() == 1 ? a->GetComponent(0, 0) : std::numeric_limits<double>::quiet_NaN();
}

std::vector<std::string> compareSeriesWithTable(const std::string& directory, const std::string& name) {
  std::vector<std::string> bad;
  try {
    const auto table = readTable(directory + "/" + name + ".csv");
    const auto series = readCollection(directory + "/" + name + ".pvd");
    std::optional<std::vector<FailureRow>> failures;  // particles whose bonds can fail
    if (name == "particles" && std::filesystem::exists(directory + "/bond_failures.csv"))
      failures = readFailures(directory + "/bond_failures.csv");
    if (series.size() != table.size())
      bad.push_back(name + ".pvd lists " + std::to_string(series.size()) + " steps, " + name + ".csv has " +
                    std::to_string(table.size()));
    for (size_t s = 0; s < std::min(series.size(), table.size()); ++s) {
      const auto& [step, rows] = table[s];
      const std::string where = name + ".pvd step " + std::to_string(step);
      if (series[s].file != expectedFile(name, step)) bad.push_back(where + ": file " + series[s].file);
      if (series[s].time != rows.front().time) bad.push_back(where + ": timestep is not the table's time");
      auto grid = readGrid(directory + "/" + series[s].file);
      compareStep(directory + "/" + series[s].file, *grid, name, step, rows, failures ? &*failures : nullptr, bad);
    }
  } catch (const std::exception& e) {
    bad.push_back(e.what());
  }
  return bad;
}

}  // namespace grainbridge::test
