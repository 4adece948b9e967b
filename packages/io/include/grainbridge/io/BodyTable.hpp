#pragma once
/// \file BodyTable.hpp
/// \brief The record of a striking body (the DE striker): `<name>.csv`, a penetrometer record.

#include <string>

#include "grainbridge/core/PhysicsModule.hpp"
#include "grainbridge/core/PointDescription.hpp"
#include "grainbridge/io/OutputFile.hpp"

namespace grainbridge::io {

/// \brief `<body name>.csv` (striker.csv): step,time,displacement,velocity,force,overlap
/// at the steps of the point table, for one PointDescription::Body of a module:
///   displacement u = direction * q_x(body), velocity u' (toward the struck point > 0),
///   force F = direction * f_int,x(body) (the contact force on the body, > 0 in compression),
///   overlap delta = direction * (q_x(body) - q_x(target)) - gap (> 0 in contact).
/// The body's and the target's dofs may live on any ranks: each row is summed onto every rank
/// from the owners (one reduction of four numbers) and rank 0 writes it in one checked write
/// (OutputFile); a failure there stops the run on every rank (onRankZero()).
class BodyTable {
 public:
  static constexpr const char* kHeader = "step,time,displacement,velocity,force,overlap";

  BodyTable(const PhysicsModule& model, PointDescription::Body body, const std::string& directory);
  /// The table's file name for \p body: `<name>.csv`.
  static std::string fileName(const PointDescription::Body& body) { return body.name + ".csv"; }

  /// Collective: one row from the owned all-dof displacement \p q, velocity \p v and internal
  /// force \p fint of a step.
  void write(long long step, double t, const Vector& q, const Vector& v, const Vector& fint);
  /// Collective: continues the table of a restarted run (docs/checkpoint.md): rank 0 reopens it
  /// with the rows up to step \p written (OutputFile::resume cuts off later and torn ones).
  void resume(long long written);
  /// Later steps are those of \p body of \p model (a DE window that grew renumbers the
  /// particles, docs/adaptivity.md); the file continues.
  void changeModule(const PhysicsModule& model, PointDescription::Body body);
  /// Collective: closes the file (RunError naming it if it cannot be written).
  void finish();

 private:
  const PhysicsModule* model_;
  PointDescription::Body body_;
  std::string path_;
  OutputFile file_;
};

}  // namespace grainbridge::io
