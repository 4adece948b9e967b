#pragma once
/// \file Types.hpp
/// \brief The Tpetra and Thyra types grainbridge uses everywhere.
///
/// Debian's Tpetra 13.2 is instantiated for Scalar = double, LocalOrdinal = int,
/// GlobalOrdinal = long long and the Serial node only, so we use the default template arguments.

#include <Teuchos_RCP.hpp>
#include <Tpetra_Map_decl.hpp>
#include <Tpetra_Vector_decl.hpp>
#include <Tpetra_CrsMatrix_decl.hpp>
#include <Tpetra_Import_decl.hpp>

namespace grainbridge {

using Teuchos::RCP;
using Teuchos::rcp;

using Map = Tpetra::Map<>;
using LO = Map::local_ordinal_type;
using GO = Map::global_ordinal_type;
using Node = Map::node_type;
using Vector = Tpetra::Vector<double, LO, GO, Node>;
using MultiVector = Tpetra::MultiVector<double, LO, GO, Node>;
using CrsGraph = Tpetra::CrsGraph<LO, GO, Node>;
using CrsMatrix = Tpetra::CrsMatrix<double, LO, GO, Node>;
using Import = Tpetra::Import<LO, GO, Node>;
using Comm = Teuchos::Comm<int>;

/// Degrees of freedom of every point (particle or FE node) of a 1D chain: axial displacement,
/// transverse displacement and rotation about z (seed eq. 1 and eq. 13).
inline constexpr int kDofsPerPoint = 3;

/// pi, for the laws' closed forms (contact discs, cross sections, pulses).
inline constexpr double kPi = 3.14159265358979323846;

/// The name of a dof component as it appears in scenes and output.
inline const char* componentName(int component) {
  static const char* names[kDofsPerPoint] = {"x", "y", "rotation"};
  return (component >= 0 && component < kDofsPerPoint) ? names[component] : "?";
}

}  // namespace grainbridge
