#pragma once
/// \file VtkReadBack.hpp
/// \brief Test helpers that read grainbridge's VTK output back with VTK's own reader and compare
/// it with the point tables of the same run.

#include <string>
#include <vector>

#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>

namespace grainbridge::test {

/// One DataSet of a `.pvd`.
struct CollectionEntry {
  double time = 0.0;
  std::string file;  ///< relative to the `.pvd`
};

/// The DataSets of a `.pvd` in file order, parsed as generic XML (boost::property_tree); checks
/// the root is a VTKFile of type Collection. Throws std::runtime_error otherwise.
std::vector<CollectionEntry> readCollection(const std::string& pvdPath);

/// A `.vtu` read by vtkXMLUnstructuredGridReader; throws std::runtime_error if VTK reports an
/// error or a warning while reading.
vtkSmartPointer<vtkUnstructuredGrid> readGrid(const std::string& vtuPath);

/// All values of point-data array \p name (tuple after tuple), empty if there is no such array.
std::vector<double> pointArray(vtkUnstructuredGrid& grid, const std::string& name);
/// Number of components of point-data array \p name (0 if absent).
int pointArrayComponents(vtkUnstructuredGrid& grid, const std::string& name);
/// The one value of field-data array \p name (NaN if absent).
double fieldValue(vtkUnstructuredGrid& grid, const std::string& name);

/// Compares the VTK series \p name ("particles" or "nodes") of output directory \p directory with
/// its point table `<name>.csv`: `<name>.pvd` lists exactly the table's steps with their times
/// and files `vtk/<name>_NNNNNN.vtu`; each of those has one point per table row at (x0, 0, 0),
/// one VTK_VERTEX per particle or one VTK_LINE per element (c, c+1), point data displacement,
/// rotation, force, moment and role equal to the table's columns (to the last bit), a positive
/// radius for particles and none for nodes, and field data TimeValue and step. For particles
/// whose run wrote `bond_failures.csv` (breakable bonds), also one VTK_LINE per bond (c, c+1)
/// after the vertices and cell data bond_failure: -1 on the vertices, on each bond the code of
/// the mode with which the table says it failed at or before the step (1 tension, 2 bending,
/// 3 shear, 4 unbonded), 0 if it did not. Returns the differences found (empty: consistent).
std::vector<std::string> compareSeriesWithTable(const std::string& directory, const std::string& name);

}  // namespace grainbridge::test
