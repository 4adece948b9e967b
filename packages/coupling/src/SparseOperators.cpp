#include "grainbridge/coupling/SparseOperators.hpp"

#include <TpetraExt_MatrixMatrix.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_RowMatrixTransposer.hpp>
#include <Tpetra_Vector.hpp>

namespace grainbridge::coupling {

RCP<const Map> selectedPointDofs(const Map& allMap, const std::vector<char>& selected) {
  std::vector<GO> gids;
  for (size_t i = 0; i < allMap.getNodeNumElements(); ++i) {
    const GO g = allMap.getGlobalElement(static_cast<LO>(i));
    if (selected[static_cast<size_t>(g / kDofsPerPoint)]) gids.push_back(g);
  }
  return rcp(new Map(Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid(),
                     Teuchos::ArrayView<const GO>(gids.data(), gids.size()), 0, allMap.getComm()));
}

void MatrixBuilder::addRows(const CrsMatrix& A, double s) {
  const Map& rows = *A.getRowMap();
  const Map& cols = *A.getColMap();
  for (size_t i = 0; i < rows.getNodeNumElements(); ++i) {
    typename CrsMatrix::local_inds_host_view_type idx;
    typename CrsMatrix::values_host_view_type vals;
    A.getLocalRowView(static_cast<LO>(i), idx, vals);
    const GO g = rows.getGlobalElement(static_cast<LO>(i));
    for (size_t k = 0; k < idx.extent(0); ++k) add(g, cols.getGlobalElement(idx(k)), s * vals(k));
  }
}

RCP<CrsMatrix> MatrixBuilder::build(const RCP<const Map>& rowMap, const RCP<const Map>& domainMap,
                                    const RCP<const Map>& rangeMap) const {
  const size_t n = rowMap->getNodeNumElements();
  Teuchos::Array<size_t> lengths(n, 0);
  for (const auto& [row, entries] : rows_) {
    const LO lid = rowMap->getLocalElement(row);
    TEUCHOS_TEST_FOR_EXCEPTION(lid == Teuchos::OrdinalTraits<LO>::invalid(), std::logic_error,
                               "MatrixBuilder: row " << row << " is not owned by this rank");
    lengths[lid] = entries.size();
  }
  auto A = rcp(new CrsMatrix(rowMap, lengths()));
  std::vector<GO> cols;
  std::vector<double> vals;
  for (const auto& [row, entries] : rows_) {
    cols.clear();
    vals.clear();
    for (const auto& [c, v] : entries) {
      cols.push_back(c);
      vals.push_back(v);
    }
    A->insertGlobalValues(row, Teuchos::ArrayView<const GO>(cols.data(), cols.size()),
                          Teuchos::ArrayView<const double>(vals.data(), vals.size()));
  }
  A->fillComplete(domainMap, rangeMap);
  return A;
}

RCP<CrsMatrix> restrictRows(const CrsMatrix& A, const RCP<const Map>& rows,
                            const RCP<const Map>& domainMap) {
  MatrixBuilder builder;
  const Map& cols = *A.getColMap();
  for (size_t i = 0; i < rows->getNodeNumElements(); ++i) {
    const GO g = rows->getGlobalElement(static_cast<LO>(i));
    const LO lid = A.getRowMap()->getLocalElement(g);
    typename CrsMatrix::local_inds_host_view_type idx;
    typename CrsMatrix::values_host_view_type vals;
    A.getLocalRowView(lid, idx, vals);
    for (size_t k = 0; k < idx.extent(0); ++k) builder.add(g, cols.getGlobalElement(idx(k)), vals(k));
  }
  return builder.build(rows, domainMap, rows);
}

RCP<CrsMatrix> transposeOf(const CrsMatrix& A) {
  Tpetra::RowMatrixTransposer<double, LO, GO, Node> transposer(Teuchos::rcpFromRef(A));
  return transposer.createTranspose();
}

RCP<CrsMatrix> product(const CrsMatrix& A, bool transposeA, const CrsMatrix& B) {
  auto C = rcp(new CrsMatrix(transposeA ? A.getDomainMap() : A.getRowMap(), 0));
  Tpetra::MatrixMatrix::Multiply(A, transposeA, B, false, *C, true);
  return C;
}

void applyAdd(const CrsMatrix& A, const Vector& x, Vector& y) {
  Vector Ax(A.getRowMap());
  A.apply(x, Ax);
  auto a = Ax.getLocalViewHost(Tpetra::Access::ReadOnly);
  auto yv = y.getLocalViewHost(Tpetra::Access::ReadWrite);
  const Map& rows = *A.getRowMap();
  const Map& ymap = *y.getMap();
  for (size_t i = 0; i < rows.getNodeNumElements(); ++i)
    yv(ymap.getLocalElement(rows.getGlobalElement(static_cast<LO>(i))), 0) += a(i, 0);
}

}  // namespace grainbridge::coupling
