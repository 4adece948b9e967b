#include "grainbridge/core/MechanicsModelEvaluator.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <Teuchos_CommHelpers.hpp>
#include <Thyra_TpetraLinearOp.hpp>
#include <Thyra_TpetraThyraWrappers.hpp>
#include <Thyra_VectorStdOps.hpp>
#include <Tpetra_CrsGraph.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Import.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_Vector.hpp>

#include "grainbridge/core/Checkpoint.hpp"
#include "grainbridge/core/Errors.hpp"
#include "grainbridge/core/FirstNonFinite.hpp"
#include "grainbridge/core/ModelArguments.hpp"
#include "grainbridge/core/TopologyTransfer.hpp"

namespace grainbridge {
namespace {

using Extract = Thyra::TpetraOperatorVectorExtraction<double, LO, GO, Node>;
using MEB = Thyra::ModelEvaluatorBase;

RCP<const Thyra::VectorSpaceBase<double>> replicatedSpace(int n, const RCP<const Comm>& comm) {
  auto map = rcp(new Map(n, 0, comm, Tpetra::LocallyReplicated));
  return Thyra::createVectorSpace<double, LO, GO, Node>(map);
}

/// The message of the failure of lowest \p priority (ties: of the lowest rank) over all ranks
/// (empty if none failed), known on every rank, so that all ranks stop together with the same
/// explanation. One integer reduction when nothing failed (the broadcasts only on failure).
/// Points are owned by contiguous blocks of ranks in rank order (ChainTopology), so the lowest
/// rank's first bad dof is the first bad dof of the chain.
/// The same reduction tells whether \p localFlag holds on any rank (\p anyFlag).
std::string agreeOnFailure(const Comm& comm, const std::string& local, int priority, bool localFlag, bool& anyFlag) {
  const int size = comm.getSize();
  const int none = std::numeric_limits<int>::max();
  const int mine[2] = {local.empty() ? none : priority * size + comm.getRank(), localFlag ? 0 : 1};
  int agreed[2] = {none, 1};
  Teuchos::reduceAll<int, int>(comm, Teuchos::REDUCE_MIN, 2, mine, agreed);
  anyFlag = agreed[1] == 0;
  const int key = agreed[0];
  if (key == none) return std::string();
  const int first = key % size;
  int length = static_cast<int>(local.size());
  Teuchos::broadcast<int, int>(comm, first, Teuchos::outArg(length));
  std::string message(local);
  message.resize(static_cast<size_t>(length));
  Teuchos::broadcast<int, char>(comm, first, length, message.data());
  return message;
}

/// Adds vals into the locally owned row \p row of a fill-complete matrix at global columns
/// \p cols, writing into its local storage. Tpetra 13.2 only allows sumInto* while fill is
/// active; writing in place avoids a resumeFill / fillComplete cycle (and its re-checks of the
/// graph) on every evaluation. (This did not cure Amesos2's wrong solves on several ranks:
/// docs/solvers.md.)
template <class LocalMatrix>
void sumIntoRow(const LocalMatrix& A, const Map& colMap, LO row, int n, const GO* cols,
                const double* vals) {
  const auto begin = A.graph.row_map(row), end = A.graph.row_map(row + 1);
  for (int k = 0; k < n; ++k) {
    const LO lc = colMap.getLocalElement(cols[k]);
    auto j = begin;
    while (j < end && A.graph.entries(j) != lc) ++j;
    TEUCHOS_TEST_FOR_EXCEPTION(j == end, std::logic_error, "W entry outside its graph");
    A.values(j) += vals[k];
  }
}

/// The local state of cell \p c (its two points' dofs, CellKernel's q) from the overlap vector's
/// host view \p q.
template <class View>
void cellDofs(const ChainTopology& topo, const View& q, long long c, double* qc) {
  for (int k = 0; k < kDofsPerPoint; ++k) {
    qc[k] = q(topo.overlapDof(c, k), 0);
    qc[kDofsPerPoint + k] = q(topo.overlapDof(c + 1, k), 0);
  }
}

RCP<const Vector> tpetraOf(const Thyra::VectorBase<double>& v) {
  return Extract::getConstTpetraVector(Teuchos::rcpFromRef(v));
}

/// The description of a module that gives none: the kernel's point word in the plural, the
/// scene's component names, separate points.
PointDescription defaultPoints(const CellKernel& kernel) {
  PointDescription d;
  d.setName = kernel.pointWord() + "s";
  for (int k = 0; k < kDofsPerPoint; ++k) {
    d.displacementNames.emplace_back(componentName(k));
    d.forceNames.push_back(std::string("f") + componentName(k));
  }
  return d;
}

}  // namespace

MechanicsModelEvaluator::MechanicsModelEvaluator(const RCP<const ChainTopology>& topology,
                                                 std::shared_ptr<const CellKernel> kernel,
                                                 const BoundaryConditionSet& conditions,
                                                 std::string moduleName, PointDescription points)
    : topology_(topology),
      kernel_(std::move(kernel)),
      conditions_(conditions),
      moduleName_(std::move(moduleName)),
      points_(points.setName.empty() ? defaultPoints(*kernel_) : std::move(points)) {
  const ChainTopology& topo = *topology_;
  const LO nOwned = static_cast<LO>(topo.ownedDofMap()->getNodeNumElements());
  conditions_.checkConsistency(topo.numPoints());

  // Free / prescribed split (seed: Q and Q-hat).
  prescribedBy_.assign(nOwned, nullptr);
  std::vector<bool> prescribed(nOwned, false);
  for (const auto& c : conditions_.conditions()) {
    if (!topo.ownsPoint(c.point)) continue;
    const LO lid = topo.ownedDof(c.point, c.component);
    if (c.kind == DofCondition::Kind::Displacement) {
      prescribed[lid] = true;
      prescribedBy_[lid] = &c;
    } else {
      loads_.emplace_back(lid, &c);
    }
  }
  split_ = rcp(new DofSplit(topo.ownedDofMap(), topo.overlapDofMap(), topo.overlapImporter(),
                            prescribed));
  if (split_->numGlobalFree() == 0)
    throw InputError(moduleName_ + ": every dof is prescribed; nothing is left to solve for");

  xSpace_ = Thyra::createVectorSpace<double, LO, GO, Node>(split_->freeMap());
  pSpace_ = replicatedSpace(1, topo.comm());
  g0Space_ = replicatedSpace(2, topo.comm());
  g1Space_ = replicatedSpace(kDofsPerPoint, topo.comm());
  g0Names_ = {"kinetic energy", "potential energy"};
  g1Names_ = {"reaction x", "reaction y", "reaction rotation"};

  work_.q = rcp(new Vector(topo.ownedDofMap()));
  work_.force = rcp(new Vector(topo.ownedDofMap()));
  work_.overlap = rcp(new Vector(topo.overlapDofMap()));
  work_.overlapOwned = work_.overlap->offsetViewNonConst(topo.ownedDofMap(), topo.ownedOffsetInOverlap());
  work_.ghosts = rcp(new Vector(topo.ghostDofMap()));
  for (size_t i = 0; i < topo.ghostDofMap()->getNodeNumElements(); ++i)
    work_.ghostToOverlap.push_back(
        topo.overlapDofMap()->getLocalElement(topo.ghostDofMap()->getGlobalElement(static_cast<LO>(i))));
  for (auto* c : prescribedBy_) hasPrescribedDofs_ = hasPrescribedDofs_ || c != nullptr;

  pointMass_.assign(static_cast<size_t>(nOwned), 0.0);
  for (long long p = topo.firstOwnedPoint(); p < topo.firstOwnedPoint() + topo.numOwnedPoints(); ++p)
    kernel_->pointMass(p, &pointMass_[topo.ownedDof(p, 0)]);

  // History: only for a kernel that declares some, for every cell this rank evaluates (owned
  // cells and the one straddling the boundary with the previous rank, see CellState).
  const int nHistory = kernel_->historySize();
  if (nHistory < 0) throw std::logic_error(moduleName_ + ": negative number of history variables");
  if (nHistory > 0) {
    std::vector<std::string> names = kernel_->historyNames();
    if (static_cast<int>(names.size()) != nHistory)
      throw std::logic_error(moduleName_ + ": the " + kernel_->cellWord() + " law declares " +
                             std::to_string(nHistory) + " history variables but " +
                             std::to_string(names.size()) + " names");
    state_ = std::make_unique<CellState>(topo.firstCell(), topo.numLocalCells(), std::move(names));
    state_->initialize([this](long long c, double* h) { kernel_->initialHistory(c, h); });
  }


  MEB::InArgs<double> nominal = createInArgs();
  setRestNominalValues(nominal, xSpace_, pSpace_);
  nominal_ = nominal;
}

RCP<const Thyra::VectorSpaceBase<double>> MechanicsModelEvaluator::get_p_space(int l) const {
  TEUCHOS_TEST_FOR_EXCEPTION(l != 0, std::out_of_range, "parameter index must be 0");
  return pSpace_;
}

RCP<const Teuchos::Array<std::string>> MechanicsModelEvaluator::get_p_names(int l) const {
  TEUCHOS_TEST_FOR_EXCEPTION(l != 0, std::out_of_range, "parameter index must be 0");
  return rcp(new Teuchos::Array<std::string>(1, "Load Factor"));
}

RCP<const Thyra::VectorSpaceBase<double>> MechanicsModelEvaluator::get_g_space(int j) const {
  TEUCHOS_TEST_FOR_EXCEPTION(j < 0 || j > 1, std::out_of_range, "response index must be 0 or 1");
  return j == 0 ? g0Space_ : g1Space_;
}

Teuchos::ArrayView<const std::string> MechanicsModelEvaluator::get_g_names(int j) const {
  TEUCHOS_TEST_FOR_EXCEPTION(j < 0 || j > 1, std::out_of_range, "response index must be 0 or 1");
  const auto& names = j == 0 ? g0Names_ : g1Names_;
  return Teuchos::ArrayView<const std::string>(names.data(), names.size());
}

MEB::InArgs<double> MechanicsModelEvaluator::createInArgs() const {
  return secondOrderInArgs(moduleName_);
}

MEB::OutArgs<double> MechanicsModelEvaluator::createOutArgsImpl() const {
  return secondOrderOutArgs(moduleName_, 2);
}

const RCP<const CrsGraph>& MechanicsModelEvaluator::jacobianGraph() const {
  if (nonnull(graph_)) return graph_;
  const ChainTopology& topo = *topology_;
  // Graph of W on the free dofs: every dof couples to the free dofs of its own point and of the
  // points it shares a cell with (at most 3 points of a chain), built row by row without
  // intermediate sets (they would dominate the memory peak of large chains).
  auto graph = rcp(new CrsGraph(split_->freeMap(), 3 * kDofsPerPoint));
  {
    std::vector<GO> cols;
    const long long firstOwn = topo.firstOwnedPoint();
    for (long long p = firstOwn; p < firstOwn + topo.numOwnedPoints(); ++p) {
      cols.clear();
      for (long long pc = std::max(0LL, p - 1); pc <= std::min(topo.numPoints() - 1, p + 1); ++pc)
        for (int j = 0; j < kDofsPerPoint; ++j) {
          const GO col = split_->freeGidOfOverlapDof(topo.overlapDof(pc, j));
          if (col >= 0) cols.push_back(col);
        }
      for (int i = 0; i < kDofsPerPoint; ++i) {
        const LO rl = topo.ownedDof(p, i);
        if (split_->isPrescribed(rl)) continue;
        graph->insertGlobalIndices(split_->freeMap()->getGlobalElement(split_->splitLid(rl)),
                                   Teuchos::ArrayView<const GO>(cols.data(), cols.size()));
      }
    }
  }
  graph->fillComplete(split_->freeMap(), split_->freeMap());
  graph_ = graph;
  return graph_;
}

RCP<Thyra::LinearOpBase<double>> MechanicsModelEvaluator::create_W_op() const {
  auto W = rcp(new CrsMatrix(jacobianGraph()));
  W->setAllToScalar(0.0);
  W->fillComplete();
  return Thyra::createLinearOp<double, LO, GO, Node>(
      Teuchos::rcp_implicit_cast<Tpetra::Operator<double, LO, GO, Node>>(W), xSpace_, xSpace_);
}

void MechanicsModelEvaluator::lumpedMass(Thyra::VectorBase<double>& m) const {
  auto mv = Extract::getTpetraVector(Teuchos::rcpFromRef(m));
  auto out = mv->getLocalViewHost(Tpetra::Access::OverwriteAll);
  const std::vector<LO>& freeToAll = split_->freeToAll();
  for (size_t i = 0; i < freeToAll.size(); ++i) out(i, 0) = pointMass_[static_cast<size_t>(freeToAll[i])];
}

void MechanicsModelEvaluator::setNominalState(const RCP<const Thyra::VectorBase<double>>& x,
                                              const RCP<const Thyra::VectorBase<double>>& xDot) {
  if (nonnull(x)) nominal_.set_x(x->clone_v());
  if (nonnull(xDot)) nominal_.set_x_dot(xDot->clone_v());
}

RCP<MechanicsModelEvaluator> MechanicsModelEvaluator::withConditions(
    const BoundaryConditionSet& newConditions) const {
  auto model = rcp(new MechanicsModelEvaluator(topology_, kernel_, newConditions, moduleName_, points_));
  if (state_) {
    // Same topology, so the same cells on this rank: the history is copied entry by entry.
    CellState& to = *model->state_;
    const CellState& from = *state_;
    const long long n = from.numCells() * from.size();
    const double* committed = from.committedData();
    const double* trial = from.trial(from.firstCell());
    // initialize() sets both arrays of a cell from one function: commit the committed values
    // first, then overwrite the trial ones.
    to.initialize([&](long long c, double* h) {
      const double* src = committed + (c - from.firstCell()) * from.size();
      for (int i = 0; i < from.size(); ++i) h[i] = src[i];
    });
    if (n > 0)
      for (long long c = from.firstCell(); c < from.firstCell() + from.numCells(); ++c)
        for (int i = 0; i < from.size(); ++i) to.trial(c)[i] = trial[(c - from.firstCell()) * from.size() + i];
  }
  return model;
}

RCP<MechanicsModelEvaluator> MechanicsModelEvaluator::withTopology(const TopologyChange& change,
                                                                  std::shared_ptr<const CellKernel> kernel,
                                                                  const BoundaryConditionSet& conditions,
                                                                  PointDescription points) const {
  change.checkSizes(numPoints(), change.newNumPoints(), moduleName_ + " and its new layout");
  auto topology = rcp(new ChainTopology(change.newNumPoints(), topology_->comm()));
  auto model = rcp(new MechanicsModelEvaluator(topology, std::move(kernel), conditions, moduleName_,
                                               std::move(points)));
  model->takeHistory(*this, change);
  return model;
}

void MechanicsModelEvaluator::takeHistory(const MechanicsModelEvaluator& from, const TopologyChange& change) {
  if (!state_) return;
  // The Imports are collective: every rank builds the transfer, also one that holds no cells.
  const TopologyTransfer::History h = TopologyTransfer(from, *this, change).history();
  state_->assign(h.committed, h.trial);
}

RCP<MechanicsModelEvaluator> MechanicsModelEvaluator::withKernel(
    std::shared_ptr<const CellKernel> kernel, const BoundaryConditionSet& conditions) const {
  return rcp(new MechanicsModelEvaluator(topology_, std::move(kernel), conditions, moduleName_, points_));
}

void MechanicsModelEvaluator::referencePosition(long long point, double* x) const {
  x[0] = kernel_->pointPosition(point);
}

void MechanicsModelEvaluator::pointMass(long long point, double* m) const {
  kernel_->pointMass(point, m);
  if (!kernel_->hasCellMass()) return;
  // Cell c joins points c and c + 1: the point is the second of cell point - 1, the first of
  // cell point.
  constexpr int n = CellKernel::kCellDofs;
  double M[n * n];
  for (long long c = point - 1; c <= point; ++c) {
    if (c < 0 || c >= topology_->numCells()) continue;
    kernel_->cellMass(c, M);
    // Component k of the point carries the entries of its row in the columns of component k
    // (its share of the mass under a uniform motion of that component).
    const int first = c == point ? 0 : kDofsPerPoint;
    for (int k = 0; k < kDofsPerPoint; ++k)
      for (int other = 0; other < n; other += kDofsPerPoint) m[k] += M[(first + k) * n + other + k];
  }
}

std::vector<std::string> MechanicsModelEvaluator::pointRoles() const {
  std::vector<std::string> roles(static_cast<size_t>(topology_->numPoints()), "free");
  for (const auto& c : conditions_.conditions())
    if (c.kind == DofCondition::Kind::Displacement) roles[static_cast<size_t>(c.point)] = "prescribed";
  return roles;
}

void MechanicsModelEvaluator::allDofValues(const Thyra::VectorBase<double>* free, double t,
                                           double lambda, int derivative, Vector& all) const {
  if (free) {
    const RCP<const Vector> f = tpetraOf(*free);
    assembleAllDofs(f.get(), t, lambda, derivative, all);
  } else {
    assembleAllDofs(nullptr, t, lambda, derivative, all);
  }
}

LO MechanicsModelEvaluator::assembleAllDofs(const Vector* free, double t, double lambda,
                                            int derivative, Vector& all) const {
  auto a = all.getLocalViewHost(Tpetra::Access::OverwriteAll);
  const auto& freeToAll = split_->freeToAll();
  LO bad = FirstNonFinite::kNone;
  if (free) {
    auto f = free->getLocalViewHost(Tpetra::Access::ReadOnly);
    const double* fp = f.data();
    double* ap = a.data();
    if (split_->copyFreeFlagging(fp, ap, true)) bad = FirstNonFinite::firstIn(fp, freeToAll.size());
  } else {
    for (size_t j = 0; j < freeToAll.size(); ++j) a(freeToAll[j], 0) = 0.0;
  }
  for (LO i : split_->prescribedToAll()) {
    const TimeFunction& g = *prescribedBy_[i]->function;
    a(i, 0) = lambda * (derivative == 0 ? g.value(t) : derivative == 1 ? g.rate(t)
                                                                       : g.acceleration(t));
  }
  return bad;
}

std::string MechanicsModelEvaluator::assembleInternal(const Vector& qAll, Vector* fint, double* energy,
                                                      CrsMatrix* W, double beta, double massCoeff,
                                                      bool skipCells) const {
  if (!W && fint && !energy) return sweepInternalForces(qAll, *fint, skipCells);
  // The only history test of an assembly: a stateless kernel runs the loops compiled without any
  // history code (no pointer arithmetic, no branch per cell) and calls evaluateCell() directly.
  if (state_) return assembleCells<true>(qAll, fint, energy, W, beta, massCoeff, skipCells);
  return assembleCells<false>(qAll, fint, energy, W, beta, massCoeff, skipCells);
}

std::string MechanicsModelEvaluator::sweepInternalForces(const Vector& qAll, Vector& fint, bool skipCells) const {
  // Residual only (the explicit-dynamics hot path): the kernel writes every owned point's force
  // once, in one pass over its cells, with its cell law chosen once per range of cells
  // (CellKernel::internalForces). The two points of a cell are adjacent in the overlap map, so
  // the cells' states are one contiguous array.
  // Only the ghosts come from the neighbours: the owned values are in the overlap vector already.
  const ChainTopology& topo = *topology_;
  Vector& qOv = *work_.overlap;
  if (&qAll != work_.overlapOwned.get()) Tpetra::deep_copy(*work_.overlapOwned, qAll);
  work_.ghosts->doImport(*work_.overlapOwned, *topo.ghostImporter(), Tpetra::INSERT);  // collective
  branched_.clear();
  if (skipCells) return std::string();
  {
    auto g = work_.ghosts->getLocalViewHost(Tpetra::Access::ReadOnly);
    auto ov = qOv.getLocalViewHost(Tpetra::Access::ReadWrite);
    for (size_t i = 0; i < work_.ghostToOverlap.size(); ++i) ov(work_.ghostToOverlap[i], 0) = g(i, 0);
  }
  auto q = qOv.getLocalViewHost(Tpetra::Access::ReadOnly);
  auto f = fint.getLocalViewHost(Tpetra::Access::OverwriteAll);
  const long long firstCell = topo.firstCell();
  CellForceSweep sweep(q.data(), topo.firstOverlapPoint(), f.data(), topo.firstOwnedPoint(),
                       topo.firstOwnedPoint() + topo.numOwnedPoints(), firstCell, firstCell + topo.numLocalCells(),
                       state_ ? state_->committedData() : nullptr, state_ ? state_->trialData() : nullptr,
                       state_ ? state_->size() : 0, kernel_->failureVariable(), &branched_);
  try {
    kernel_->internalForces(sweep);
  } catch (const RunError& err) {
    return err.what();
  }
  return std::string();
}

template <bool kHistory>
std::string MechanicsModelEvaluator::assembleCells(const Vector& qAll, Vector* fint, double* energy,
                                                   CrsMatrix* W, double beta, double massCoeff,
                                                   bool skipCells) const {
  const ChainTopology& topo = *topology_;
  Vector& qOv = *work_.overlap;
  qOv.doImport(qAll, *topo.overlapImporter(), Tpetra::INSERT);
  auto q = qOv.getLocalViewHost(Tpetra::Access::ReadOnly);
  constexpr int n = CellKernel::kCellDofs;

  std::string failure;
  double localEnergy = 0.0;
  {
    decltype(fint->getLocalViewHost(Tpetra::Access::ReadWrite)) f;
    if (fint) {
      fint->putScalar(0.0);
      f = fint->getLocalViewHost(Tpetra::Access::ReadWrite);
    }
    double qc[n], grad[n], hess[n * n], mass[n * n], e = 0.0;
    GO cols[n];
    double vals[n];
    const bool cellMass = W && massCoeff != 0.0 && kernel_->hasCellMass();
    decltype(W->getLocalMatrixHost()) Wlocal;
    if (W) Wlocal = W->getLocalMatrixHost();
    // A rank whose state is not finite evaluates no cell (it still takes part in the import and
    // the reductions, which are collective).
    const long long firstCell = topo.firstCell(), endCell = skipCells ? firstCell : firstCell + topo.numLocalCells();
    // History of the cells [firstCell, endCell), cell-major: cell c at (c - firstCell) * nh. Every
    // evaluation rewrites the trial history of every cell from its committed one.
    [[maybe_unused]] const std::size_t nh = kHistory ? static_cast<std::size_t>(state_->size()) : 0;
    [[maybe_unused]] const double* committed = kHistory ? state_->committedData() : nullptr;
    [[maybe_unused]] double* trial = kHistory ? state_->trialData() : nullptr;
    [[maybe_unused]] const int failureVariable = kernel_->failureVariable();
    branched_.clear();
    for (long long c = firstCell; c < endCell; ++c) {
      cellDofs(topo, q, c, qc);
      try {
        if constexpr (kHistory) {
          const std::size_t h = static_cast<std::size_t>(c - firstCell) * nh;
          kernel_->evaluateCellWithHistory(c, qc, committed + h, trial + h, energy ? &e : nullptr,
                                           fint ? grad : nullptr, W ? hess : nullptr);
          if (failureVariable >= 0 && trial[h + failureVariable] != committed[h + failureVariable])
            branched_.push_back(c);
        } else {
          kernel_->evaluateCell(c, qc, energy ? &e : nullptr, fint ? grad : nullptr,
                                W ? hess : nullptr);
        }
      } catch (const RunError& err) {
        failure = err.what();
        break;
      }
      if (energy && topo.ownsCell(c)) localEnergy += e;
      if (cellMass) kernel_->cellMass(c, mass);
      for (int a = 0; a < 2; ++a) {
        const long long pr = c + a;
        if (!topo.ownsPoint(pr)) continue;
        for (int i = 0; i < kDofsPerPoint; ++i) {
          const int ri = a * kDofsPerPoint + i;
          const LO rl = topo.ownedDof(pr, i);
          if (fint) f(rl, 0) += grad[ri];
          if (!W || split_->isPrescribed(rl)) continue;
          int nc = 0;
          for (int b = 0; b < 2; ++b)
            for (int j = 0; j < kDofsPerPoint; ++j) {
              const int cj = b * kDofsPerPoint + j;
              const GO col = split_->freeGidOfOverlapDof(topo.overlapDof(c + b, j));
              if (col < 0) continue;
              cols[nc] = col;
              vals[nc] = beta * hess[ri * n + cj] + (cellMass ? massCoeff * mass[ri * n + cj] : 0.0);
              ++nc;
            }
          sumIntoRow(Wlocal, *W->getColMap(), split_->splitLid(rl), nc, cols, vals);
        }
      }
    }
  }
  if (energy) Teuchos::reduceAll<int, double>(*topo.comm(), Teuchos::REDUCE_SUM, localEnergy, Teuchos::ptr(energy));
  if (W && massCoeff != 0.0) {
    for (size_t i = 0; i < pointMass_.size(); ++i) {
      const LO lid = static_cast<LO>(i);
      if (split_->isPrescribed(lid) || pointMass_[i] == 0.0) continue;
      const GO g = split_->freeMap()->getGlobalElement(split_->splitLid(lid));
      const double v = massCoeff * pointMass_[i];
      sumIntoRow(W->getLocalMatrixHost(), *W->getColMap(), split_->splitLid(lid), 1, &g, &v);
    }
  }
  return failure;
}

void MechanicsModelEvaluator::commitState() {
  if (state_) state_->commit();
}

void MechanicsModelEvaluator::restoreState() {
  if (state_) state_->restore();
}

namespace {
std::string joinedLines(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += n + "\n";
  return out;
}
}  // namespace

void MechanicsModelEvaluator::residualJump(Thyra::VectorBase<double>& jump) const {
  const ChainTopology& topo = *topology_;
  if (is_null(jump_)) jump_ = rcp(new Vector(topo.ownedDofMap()));
  jump_->putScalar(0.0);
  jumpTime_ = lastEvaluationTime_;
  if (!branched_.empty()) {
    constexpr int n = CellKernel::kCellDofs;
    auto q = work_.overlap->getLocalViewHost(Tpetra::Access::ReadOnly);  // the last evaluated state
    auto J = jump_->getLocalViewHost(Tpetra::Access::ReadWrite);
    std::vector<double> scratch(static_cast<size_t>(state_->size()));
    double qc[n], left[n], right[n];
    for (const long long c : branched_) {
      cellDofs(topo, q, c, qc);
      kernel_->committedBranchGradient(c, qc, state_->committed(c), left);
      kernel_->evaluateCellWithHistory(c, qc, state_->committed(c), scratch.data(), nullptr, right, nullptr);
      for (int a = 0; a < 2; ++a)
        if (topo.ownsPoint(c + a))
          for (int i = 0; i < kDofsPerPoint; ++i)
            J(topo.ownedDof(c + a, i), 0) += left[a * kDofsPerPoint + i] - right[a * kDofsPerPoint + i];
    }
  }
  split_->gatherFreeFindingNonFinite(*jump_, *Extract::getTpetraVector(Teuchos::rcpFromRef(jump)));
}

void MechanicsModelEvaluator::saveHistory(Checkpoint& checkpoint, const std::string& name) const {
  if (!state_) return;
  std::vector<long long> cells(static_cast<std::size_t>(state_->numCells()));
  for (std::size_t i = 0; i < cells.size(); ++i) cells[i] = state_->firstCell() + static_cast<long long>(i);
  const double* data = state_->committedData();
  const std::vector<double> values(data, data + cells.size() * static_cast<std::size_t>(state_->size()));
  checkpoint.gather(name + ".cells", *topology_->comm(), cells, values, state_->size());
  checkpoint.setText(name + ".variables", joinedLines(state_->names()));
}

void MechanicsModelEvaluator::loadHistory(const Checkpoint& checkpoint, const std::string& name) {
  if (!state_) return;
  if (checkpoint.text(name + ".variables") != joinedLines(state_->names()))
    throw InputError("checkpoint " + checkpoint.source() + ": the history variables of " + name +
                     " are not those of this scene's " + kernel_->cellWord() + " law");
  std::vector<long long> cells(static_cast<std::size_t>(state_->numCells()));
  for (std::size_t i = 0; i < cells.size(); ++i) cells[i] = state_->firstCell() + static_cast<long long>(i);
  state_->assign(checkpoint.scatter(name + ".cells", cells, state_->size()));
}

void MechanicsModelEvaluator::applyMass(const Vector& aAll, Vector& inertia) const {
  const ChainTopology& topo = *topology_;
  {
    auto a = aAll.getLocalViewHost(Tpetra::Access::ReadOnly);
    auto m = inertia.getLocalViewHost(Tpetra::Access::OverwriteAll);
    for (size_t i = 0; i < pointMass_.size(); ++i) m(i, 0) = pointMass_[i] * a(i, 0);
  }
  if (!kernel_->hasCellMass()) return;
  Vector& aOv = *work_.overlap;
  aOv.doImport(aAll, *topo.overlapImporter(), Tpetra::INSERT);
  auto a = aOv.getLocalViewHost(Tpetra::Access::ReadOnly);
  auto m = inertia.getLocalViewHost(Tpetra::Access::ReadWrite);
  constexpr int n = CellKernel::kCellDofs;
  double M[n * n], ac[n];
  for (long long c = topo.firstCell(); c < topo.firstCell() + topo.numLocalCells(); ++c) {
    kernel_->cellMass(c, M);
    for (int k = 0; k < kDofsPerPoint; ++k) {
      ac[k] = a(topo.overlapDof(c, k), 0);
      ac[kDofsPerPoint + k] = a(topo.overlapDof(c + 1, k), 0);
    }
    for (int r = 0; r < 2; ++r) {
      if (!topo.ownsPoint(c + r)) continue;
      for (int i = 0; i < kDofsPerPoint; ++i) {
        double s = 0.0;
        for (int j = 0; j < n; ++j) s += M[(r * kDofsPerPoint + i) * n + j] * ac[j];
        m(topo.ownedDof(c + r, i), 0) += s;
      }
    }
  }
}

void MechanicsModelEvaluator::assembleExternal(double t, double lambda, Vector& fext) const {
  fext.putScalar(0.0);
  auto f = fext.getLocalViewHost(Tpetra::Access::ReadWrite);
  for (const auto& [lid, c] : loads_) f(lid, 0) += lambda * c->function->value(t);
}

std::string MechanicsModelEvaluator::nonFiniteMessage(const char* what, LO freeLid, double t) const {
  const GO allDof = topology_->ownedDofMap()->getGlobalElement(split_->freeToAll()[static_cast<size_t>(freeLid)]);
  std::ostringstream os;
  os << moduleName_ << ": non-finite " << what << " at dof " << componentName(static_cast<int>(allDof % kDofsPerPoint))
     << " of " << kernel_->pointWord() << " " << allDof / kDofsPerPoint << " (t = " << t << ")";
  return os.str();
}

void MechanicsModelEvaluator::throwIfAnyFailed(const std::string& local, Failure kind) const {
  const std::string first =
      agreeOnFailure(*topology_->comm(), local, static_cast<int>(kind), !branched_.empty(), branchedAnywhere_);
  if (first.empty()) return;
  throw RunError(first);
}

std::string MechanicsModelEvaluator::cellFailure(const std::string& cellMessage, double t) const {
  if (cellMessage.empty()) return cellMessage;
  std::ostringstream os;
  os << moduleName_ << " at t = " << t << ": " << cellMessage;
  return os.str();
}

void MechanicsModelEvaluator::evalModelImpl(const MEB::InArgs<double>& in,
                                            const MEB::OutArgs<double>& out) const {
  const double t = in.get_t();
  const double lambda = nonnull(in.get_p(0)) ? Thyra::get_ele(*in.get_p(0), 0) : 1.0;
  lastEvaluationTime_ = t;

  const RCP<Thyra::VectorBase<double>> fOut = out.get_f();
  const RCP<Thyra::LinearOpBase<double>> WOut = out.get_W_op();
  const RCP<Thyra::VectorBase<double>> g0 = out.get_g(0), g1 = out.get_g(1);
  TEUCHOS_TEST_FOR_EXCEPTION(is_null(in.get_x()), std::invalid_argument,
                             moduleName_ << ": evalModel needs x");
  const RCP<const Vector> x = tpetraOf(*in.get_x());

  // The state: free dofs from x, prescribed dofs lambda g(t), x checked in the same pass. A rank
  // with a non-finite entry evaluates no cell (no physics sees it); every failure of this
  // evaluation (that state, a cell, a non-finite residual, in this order of precedence) is agreed
  // on in one reduction at the end, and the run stops naming the first one.
  // The residual alone (explicit dynamics): the state goes straight into the overlap vector the
  // cells read (sweepInternalForces).
  Vector& qAll = nonnull(fOut) && is_null(WOut) && is_null(g0) ? *work_.overlapOwned : *work_.q;
  const LO badX = assembleAllDofs(x.get(), t, lambda, 0, qAll);
  std::string failure = badX == FirstNonFinite::kNone ? std::string() : nonFiniteMessage("displacement", badX, t);
  Failure kind = Failure::Displacement;

  const bool needForces = nonnull(fOut) || nonnull(g1);
  Vector& r = *work_.force;
  double potential = 0.0;
  RCP<CrsMatrix> W;
  if (nonnull(WOut)) {
    W = Teuchos::rcp_dynamic_cast<CrsMatrix>(Extract::getTpetraOperator(WOut), true);
    // Values change in place on the fill-complete matrix (static graph, see sumIntoRow).
    Kokkos::deep_copy(W->getLocalMatrixHost().values, 0.0);
  }
  if (needForces || nonnull(g0) || nonnull(W)) {
    const std::string cells = cellFailure(
        assembleInternal(qAll, needForces ? &r : nullptr, nonnull(g0) ? &potential : nullptr, W.get(),
                         in.get_beta(), in.get_W_x_dot_dot_coeff(), !failure.empty()),
        t);
    if (failure.empty() && !cells.empty()) {
      failure = cells;
      kind = Failure::Cell;
    }
  }
  if (needForces) {
    const LO bad = finishResidual(in, t, lambda, r, fOut.get());
    if (failure.empty() && bad != FirstNonFinite::kNone) {
      failure = nonFiniteMessage("residual", bad, t);
      kind = Failure::Residual;
    }
  }
  throwIfAnyFailed(failure, kind);
  if (nonnull(g1)) writeReactions(r, *g1);
  if (nonnull(g0)) {
    Vector& vAll = *work_.q;  // the state is no longer needed
    Vector& mv = *work_.force;
    RCP<const Vector> xd = nonnull(in.get_x_dot()) ? tpetraOf(*in.get_x_dot()) : Teuchos::null;
    assembleAllDofs(xd.get(), t, lambda, 1, vAll);
    applyMass(vAll, mv);
    Thyra::set_ele(0, 0.5 * vAll.dot(mv), g0.ptr());
    Thyra::set_ele(1, potential, g0.ptr());
  }
}

LO MechanicsModelEvaluator::finishResidual(const MEB::InArgs<double>& in, double t, double lambda, Vector& r,
                                           Thyra::VectorBase<double>* f) const {
  // r = M a + f_int - f_ext (seed eq. 2 / 20), accumulated in place in r.
  RCP<const Vector> xdd = nonnull(in.get_x_dot_dot()) ? tpetraOf(*in.get_x_dot_dot()) : Teuchos::null;
  addInertia(xdd.get(), t, lambda, r);
  {
    auto rv = r.getLocalViewHost(Tpetra::Access::ReadWrite);
    for (const auto& [lid, c] : loads_) rv(lid, 0) -= lambda * c->function->value(t);
  }
  if (!f) return FirstNonFinite::kNone;
  return split_->gatherFreeFindingNonFinite(r, *Extract::getTpetraVector(Teuchos::rcpFromRef(*f)));
}

void MechanicsModelEvaluator::writeReactions(const Vector& r, Thyra::VectorBase<double>& g1) const {
  double local[kDofsPerPoint] = {0, 0, 0}, global[kDofsPerPoint];
  auto rv = r.getLocalViewHost(Tpetra::Access::ReadOnly);
  for (size_t i = 0; i < prescribedBy_.size(); ++i)
    if (prescribedBy_[i]) local[i % kDofsPerPoint] += rv(i, 0);
  Teuchos::reduceAll<int, double>(*topology_->comm(), Teuchos::REDUCE_SUM, kDofsPerPoint, local, global);
  for (int k = 0; k < kDofsPerPoint; ++k) Thyra::set_ele(k, global[k], Teuchos::ptrFromRef(g1));
}

std::string MechanicsModelEvaluator::describeDof(GO allDofGid) const {
  return moduleName_ + ": dof " + componentName(static_cast<int>(allDofGid % kDofsPerPoint)) + " of " +
         kernel_->pointWord() + " " + std::to_string(allDofGid / kDofsPerPoint);
}

std::string MechanicsModelEvaluator::describeOwnedUnknown(GO xGid) const { return describeDof(allDofOfFree(xGid)); }

GO MechanicsModelEvaluator::allDofOfFree(GO freeGid) const {
  const LO freeLid = split_->freeMap()->getLocalElement(freeGid);
  for (size_t i = 0; i < prescribedBy_.size(); ++i)
    if (!prescribedBy_[i] && split_->splitLid(static_cast<LO>(i)) == freeLid)
      return topology_->ownedDofMap()->getGlobalElement(static_cast<LO>(i));
  return freeGid;
}

void MechanicsModelEvaluator::addInertia(const Vector* xdd, double t, double lambda, Vector& r) const {
  const bool prescribedMotion = hasPrescribedDofs_;
  if (!kernel_->hasCellMass()) {
    // Diagonal mass: r_i += m_i a_i, with a_i = x''_free or lambda g''(t); no vector needed.
    auto rv = r.getLocalViewHost(Tpetra::Access::ReadWrite);
    if (xdd) {
      auto a = xdd->getLocalViewHost(Tpetra::Access::ReadOnly);
      const auto& freeToAll = split_->freeToAll();
      for (size_t j = 0; j < freeToAll.size(); ++j) {
        const LO i = freeToAll[j];
        rv(i, 0) += pointMass_[i] * a(j, 0);
      }
    }
    if (prescribedMotion)
      for (LO i : split_->prescribedToAll())
        rv(i, 0) += pointMass_[i] * lambda * prescribedBy_[i]->function->acceleration(t);
    return;
  }
  Vector& aAll = *work_.q;  // the state has been used; reuse its storage
  assembleAllDofs(xdd, t, lambda, 2, aAll);
  Vector inertia(r.getMap());
  applyMass(aAll, inertia);
  r.update(1.0, inertia, 1.0);
}

void MechanicsModelEvaluator::evaluateFieldsInto(ChainFields& fields, const Thyra::VectorBase<double>& x,
                                                 const Thyra::VectorBase<double>* xDot,
                                                 const Thyra::VectorBase<double>* xDotDot, double t,
                                                 double lambda) const {
  const auto allMap = topology_->ownedDofMap();
  // Every entry of each vector is written below (assembleAllDofs, the sweep, applyMass and
  // assembleExternal overwrite), so a kept vector needs no zeroing.
  for (RCP<Vector>* v : {&fields.q, &fields.v, &fields.a, &fields.internal, &fields.external, &fields.inertia})
    if (v->is_null() || (*v)->getMap().get() != allMap.get()) *v = rcp(new Vector(allMap));
  fields.internalJump = Teuchos::null;
  fields.energies = ChainEnergies();
  fields.failures.clear();
  assembleAllDofs(tpetraOf(x).get(), t, lambda, 0, *fields.q);
  assembleAllDofs(xDot ? tpetraOf(*xDot).get() : nullptr, t, lambda, 1, *fields.v);
  assembleAllDofs(xDotDot ? tpetraOf(*xDotDot).get() : nullptr, t, lambda, 2, *fields.a);
  throwIfAnyFailed(
      cellFailure(assembleInternal(*fields.q, fields.internal.get(), &fields.energies.potential, nullptr, 0.0, 0.0),
                  t),
      Failure::Cell);
  assembleExternal(t, lambda, *fields.external);
  // T = 1/2 v.M v with M v in the inertia vector before it takes M a (one vector less).
  applyMass(*fields.v, *fields.inertia);
  fields.energies.kinetic = 0.5 * fields.v->dot(*fields.inertia);
  applyMass(*fields.a, *fields.inertia);
  addHistoryTotals(fields);
  if (nonnull(jump_) && t == jumpTime_) fields.internalJump = rcp(new Vector(*jump_, Teuchos::Copy));
}

void MechanicsModelEvaluator::addHistoryTotals(ChainFields& fields) const {
  ChainEnergies& energies = fields.energies;
  const std::vector<int> dissipation = kernel_->dissipationVariables();
  const int failure = kernel_->failureVariable();
  if (!state_ || (dissipation.empty() && failure < 0)) return;
  // Owned cells only (the ghost copy of the straddling cell is the owner's, counted there).
  std::vector<double> local(dissipation.size() + 1, 0.0);
  const ChainTopology& topo = *topology_;
  for (long long c = topo.firstCell(); c < topo.firstCell() + topo.numLocalCells(); ++c) {
    if (!topo.ownsCell(c)) continue;
    const double* h = state_->trial(c);
    for (size_t i = 0; i < dissipation.size(); ++i) local[i] += h[dissipation[i]];
    if (failure >= 0 && h[failure] > 0.0) {
      local.back() += 1.0;
      fields.failures.push_back({c, static_cast<int>(h[failure])});
    }
  }
  std::vector<double> global(local.size(), 0.0);
  Teuchos::reduceAll<int, double>(*topo.comm(), Teuchos::REDUCE_SUM, static_cast<int>(local.size()),
                                  local.data(), global.data());
  energies.dissipated.assign(global.begin(), global.end() - 1);
  energies.failedCells = static_cast<long long>(global.back());
}

}  // namespace grainbridge
