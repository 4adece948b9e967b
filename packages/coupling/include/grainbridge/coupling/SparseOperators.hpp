#pragma once
/// \file SparseOperators.hpp
/// \brief Small Tpetra helpers the coupling operators are built with.

#include <map>
#include <vector>

#include "grainbridge/core/Types.hpp"

namespace grainbridge::coupling {

/// \brief Collects entries (summing duplicates) and builds a CrsMatrix with exactly the row
/// lengths it needs (Tpetra 13.2 graphs cannot grow past their allocation).
class MatrixBuilder {
 public:
  void add(GO row, GO col, double value) { rows_[row][col] += value; }
  /// Adds s * (every owned row of A).
  void addRows(const CrsMatrix& A, double s = 1.0);
  /// The matrix on \p rowMap (every collected row must be owned there), fill complete.
  RCP<CrsMatrix> build(const RCP<const Map>& rowMap, const RCP<const Map>& domainMap,
                       const RCP<const Map>& rangeMap) const;

 private:
  std::map<GO, std::map<GO, double>> rows_;
};

/// The owned dofs (3 p + k) of the selected points of \p allMap (an owned all-dof map).
RCP<const Map> selectedPointDofs(const Map& allMap, const std::vector<char>& selected);

/// The rows of \p A on \p rows (a subset of A's owned rows) as a matrix with range \p rows and
/// domain \p domainMap (A's columns must be ids of it).
RCP<CrsMatrix> restrictRows(const CrsMatrix& A, const RCP<const Map>& rows,
                            const RCP<const Map>& domainMap);

/// A^T as a fill-complete matrix.
RCP<CrsMatrix> transposeOf(const CrsMatrix& A);

/// C = op(A) * B, fill complete.
RCP<CrsMatrix> product(const CrsMatrix& A, bool transposeA, const CrsMatrix& B);

/// y(rows of A) += A x, for a matrix whose rows are a subset of y's (owned) map.
void applyAdd(const CrsMatrix& A, const Vector& x, Vector& y);

}  // namespace grainbridge::coupling
