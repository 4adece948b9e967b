#pragma once
/// \file VtkPointSetWriter.hpp
/// \brief VTK XML files of one module for ParaView: an unstructured grid per written step and
/// their time series.

#include <ostream>
#include <string>
#include <vector>

#include "grainbridge/io/PointSet.hpp"
#include "grainbridge/io/PointSetWriter.hpp"
#include "grainbridge/io/VtkCollection.hpp"

namespace grainbridge::io {

/// \brief Writes `vtk/<name>_NNNNNN.vtu` at every written step and `<name>.pvd` at the end.
///
/// Each `.vtu` is an ASCII VTK XML UnstructuredGrid (hand-written, 17 significant digits):
///  - points at the reference positions (x0, 0, 0);
///  - cells: one VTK_VERTEX (1) per particle, or one VTK_LINE (3) per FE element (nodes c, c+1);
///    for particles whose bonds can fail (PointSet::cellsCanFail()) also one VTK_LINE per bond
///    (particles c, c+1) after the vertices, and cell data `<cell word>_failure` (Int32,
///    `bond_failure`): -1 on a particle's vertex, else the bond's failure mode code (0 intact,
///    then the modes the file's comment names: 1 tension, 2 bending, 3 shear, 4 unbonded), so
///    that a Threshold on it shows the broken bonds;
///  - point data `displacement` (x, y, 0; m), `rotation` (rad), `force` (the internal forces
///    f_x, f_y, 0; N), `moment` (the internal generalized force of the rotation; N m), `role`
///    (Int32: 0 free, 1 prescribed, 2 ghost, 3 striker, see roleCode()) and, for particles, `radius` (m):
///    the columns of the point table;
///  - field data `TimeValue` (the step's time) and `step`.
/// NNNNNN is the step, zero-padded to 6 digits. `<name>.pvd` (VtkCollection) lists the written
/// steps with their times; finish() writes it, for a stopped run too (the steps up to the last
/// good state, with a comment saying why it stopped), so a run that dies leaves no `.pvd` (its
/// `.vtu` files open in ParaView as a file series). The first write() creates `vtk/` and
/// removes the `<name>.pvd` and `vtk/<name>_*.vtu` of an earlier run in the directory.
class VtkPointSetWriter final : public PointSetWriter {
 public:
  VtkPointSetWriter(std::string directory, PointSet points);

  void write(long long step, double time, Teuchos::ArrayView<const double> displacement,
             Teuchos::ArrayView<const double> force, Teuchos::ArrayView<const int> cellFailures) override;
  /// Writes `<name>.pvd` if any step was written.
  void setPoints(PointSet points) override { points_ = std::move(points); }
  void finish(const std::string& stopMessage) override;
  /// The series so far: records NAME.times and NAME.steps.
  void save(Checkpoint& checkpoint, const std::string& name) const override;
  /// The series up to \p lastWritten from the checkpoint; the `.vtu` files of this set after it
  /// (a killed run's, or the one written because the run stopped there) are removed.
  void resume(const Checkpoint& checkpoint, const std::string& name, long long lastWritten) override;

  /// `vtk/<name>_NNNNNN.vtu`, relative to the output directory.
  static std::string stepFile(const std::string& name, long long step);
  /// 0 free, 1 prescribed, 2 ghost, 3 striker (std::invalid_argument for another word).
  static int roleCode(const std::string& role);
  /// VTK cell type codes (vtkCellType.h).
  static constexpr int kVtkVertex = 1, kVtkLine = 3;

 private:
  /// The PointData block: the dof arrays of \p q and \p f, role, radius.
  void writePointData(std::ostream& os, Teuchos::ArrayView<const double> q, Teuchos::ArrayView<const double> f) const;
  /// Removes the files an earlier run left under this set's names, creates `vtk/`.
  void prepareDirectory() const;

  std::string directory_;
  PointSet points_;
  VtkCollection series_;
  bool started_ = false;
};

}  // namespace grainbridge::io
