#include "grainbridge/solvers/PartitionedSolver.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_StandardParameterEntryValidators.hpp>
#include <Thyra_LinearOpWithSolveFactoryHelpers.hpp>
#include <Thyra_TpetraThyraWrappers.hpp>
#include <Thyra_VectorStdOps.hpp>
#include <Tpetra_CrsGraph.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Import.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_MultiVector.hpp>
#include <Tpetra_Vector.hpp>

#include "grainbridge/core/Errors.hpp"
#include "grainbridge/core/ParameterChecks.hpp"
#include "grainbridge/solvers/FixedTimeModel.hpp"
#include "grainbridge/solvers/LinearSolverFactory.hpp"
#include "grainbridge/solvers/LoadSteppingSolver.hpp"
#include "grainbridge/solvers/NewtonConvergenceTest.hpp"

namespace grainbridge::solvers {

using MEB = Thyra::ModelEvaluatorBase;
using Extract = Thyra::TpetraOperatorVectorExtraction<double, LO, GO, Node>;

namespace {

enum class Scheme { GaussSeidel, Jacobi };
enum class Relaxation { Constant, Aitken, IQNILS };

Relaxation relaxationOf(const Teuchos::ParameterList& p) {
  const std::string r = p.get<std::string>("Relaxation");
  return r == "Aitken" ? Relaxation::Aitken : r == "IQN-ILS" ? Relaxation::IQNILS : Relaxation::Constant;
}

double globalSum(const Comm& comm, double local) {
  double global = 0.0;
  Teuchos::reduceAll<int, double>(comm, Teuchos::REDUCE_SUM, local, Teuchos::ptr(&global));
  return global;
}

/// Entries \p lids of \p v.
std::vector<double> gather(const Vector& v, const std::vector<LO>& lids) {
  auto a = v.getLocalViewHost(Tpetra::Access::ReadOnly);
  std::vector<double> out(lids.size());
  for (size_t j = 0; j < lids.size(); ++j) out[j] = a(lids[j], 0);
  return out;
}

void scatter(const std::vector<double>& values, const std::vector<LO>& lids, Vector& v) {
  auto a = v.getLocalViewHost(Tpetra::Access::ReadWrite);
  for (size_t j = 0; j < lids.size(); ++j) a(lids[j], 0) = values[j];
}

double dot(const Comm& comm, const std::vector<double>& a, const std::vector<double>& b) {
  double local = 0.0;
  for (size_t j = 0; j < a.size(); ++j) local += a[j] * b[j];
  return globalSum(comm, local);
}

const char* schemeName(Scheme s) { return s == Scheme::GaussSeidel ? "Gauss-Seidel" : "Jacobi"; }
const char* relaxationName(Relaxation r) {
  return r == Relaxation::Aitken ? "Aitken" : r == Relaxation::IQNILS ? "IQN-ILS" : "Constant";
}

/// Global sums of the entries of \p local (one reduction).
std::vector<double> globalSums(const Comm& comm, const std::vector<double>& local) {
  std::vector<double> global(local.size(), 0.0);
  if (!local.empty())
    Teuchos::reduceAll<int, double>(comm, Teuchos::REDUCE_SUM, static_cast<int>(local.size()),
                                    local.data(), global.data());
  return global;
}

/// One column pair of IQN-ILS: V column (difference of successive interface residuals
/// r = H(x) - x) and W column (difference of successive H(x)), with the load step it came from.
struct QNColumn {
  std::vector<double> v, w;
  int step;
};

/// IQN-ILS update (Degroote, Bathe, Vierendeels 2009): with V = [dr_newest, ...] and
/// W = [dH_newest, ...], solve min_alpha |V alpha + r| by a QR decomposition of V (classical
/// Gram-Schmidt with re-orthogonalisation, one reduction per column pass), newest column first;
/// a column whose part orthogonal to the newer kept ones is below \p filter times its own norm is
/// removed from \p cols for good (the QR2 filter of Haelterman et al. 2016). Returns
/// H = x + r plus W alpha in \p xNew and the number of columns used.
int iqnIlsUpdate(const Comm& comm, std::deque<QNColumn>& cols, const std::vector<double>& rIn,
                 const std::vector<double>& h, double filter, const std::vector<double>& scale,
                 std::vector<double>& xNew) {
  const size_t n = rIn.size();
  std::vector<double> r = rIn;
  for (size_t j = 0; j < n; ++j) r[j] *= scale[j];
  std::vector<std::vector<double>> Q;
  std::vector<std::vector<double>> R;  // R[j] = column j of R (length j + 1)
  for (auto it = cols.begin(); it != cols.end();) {
    std::vector<double> q = it->v;
    for (size_t j = 0; j < n; ++j) q[j] *= scale[j];
    const double norm0 = std::sqrt(dot(comm, q, q));
    std::vector<double> rc(Q.size() + 1, 0.0);
    for (int pass = 0; pass < 2 && !Q.empty(); ++pass) {
      std::vector<double> local(Q.size(), 0.0);
      for (size_t i = 0; i < Q.size(); ++i)
        for (size_t j = 0; j < n; ++j) local[i] += Q[i][j] * q[j];
      const auto c = globalSums(comm, local);
      for (size_t i = 0; i < Q.size(); ++i) {
        rc[i] += c[i];
        for (size_t j = 0; j < n; ++j) q[j] -= c[i] * Q[i][j];
      }
    }
    const double norm = std::sqrt(dot(comm, q, q));
    if (!(norm0 > 0.0) || !(norm > filter * norm0)) {
      it = cols.erase(it);
      continue;
    }
    for (double& e : q) e /= norm;
    rc.back() = norm;
    Q.push_back(std::move(q));
    R.push_back(std::move(rc));
    ++it;
  }
  const size_t m = Q.size();
  // alpha = -R^{-1} Q^T r.
  std::vector<double> local(m, 0.0);
  for (size_t i = 0; i < m; ++i)
    for (size_t j = 0; j < n; ++j) local[i] += Q[i][j] * r[j];
  const auto qtr = globalSums(comm, local);
  std::vector<double> alpha(m, 0.0);
  for (size_t ii = m; ii-- > 0;) {
    double s = -qtr[ii];
    for (size_t j = ii + 1; j < m; ++j) s -= R[j][ii] * alpha[j];
    alpha[ii] = s / R[ii][ii];
  }
  xNew = h;
  size_t i = 0;
  for (const QNColumn& c : cols) {
    for (size_t j = 0; j < n; ++j) xNew[j] += alpha[i] * c.w[j];
    ++i;
  }
  return static_cast<int>(m);
}

}  // namespace

/// One block of unknowns: its local indices in x, its own distributed map (block global ids are
/// contiguous, rank by rank in local order), the block W_bb as a Tpetra CrsMatrix whose values
/// are copied from the model's W (entry k of the block's local values is entry src[k] of W's),
/// and its linear solver.
struct PartitionedSolver::Block {
  std::vector<LO> lids;
  RCP<const Map> map;
  RCP<const Thyra::VectorSpaceBase<double>> space;
  RCP<CrsMatrix> A;
  RCP<const Thyra::LinearOpBase<double>> op;
  RCP<Thyra::LinearOpWithSolveBase<double>> solver;
  std::vector<size_t> src;
  RCP<Vector> rhs, dx;
};

Teuchos::RCP<const Teuchos::ParameterList> PartitionedSolver::getValidParameters() {
  auto valid = Teuchos::rcp(new Teuchos::ParameterList("Partitioned"));
  Teuchos::setStringToIntegralParameter<int>(
      "Scheme", "Gauss-Seidel",
      "Block Gauss-Seidel (newest values of the other blocks) or block Jacobi (previous iterate)",
      Teuchos::tuple<std::string>("Gauss-Seidel", "Jacobi"), valid.get());
  Teuchos::setStringToIntegralParameter<int>(
      "Relaxation", "Aitken",
      "Relaxation of the last (interface) block's update: constant factor, Aitken's dynamic one or "
      "interface quasi-Newton (IQN-ILS, least squares on the differences of the load step's iterates)",
      Teuchos::tuple<std::string>("Constant", "Aitken", "IQN-ILS"), valid.get());
  valid->set("Relaxation Factor", 1.0,
             "omega in (0, 1]: the constant factor, Aitken's first factor, or IQN-ILS's factor in "
             "an iteration without difference columns",
             Teuchos::rcp(new Teuchos::EnhancedNumberValidator<double>(0.0, 1.0)));
  valid->set("Reuse Steps", 0,
             "IQN-ILS: difference columns of this many previous load steps are kept (>= 0)",
             Teuchos::rcp(new Teuchos::EnhancedNumberValidator<int>(0, std::numeric_limits<int>::max())));
  valid->set("Maximum Columns", 100,
             "IQN-ILS: at most this many (newest) difference columns are kept (>= 1)",
             Teuchos::rcp(new Teuchos::EnhancedNumberValidator<int>(1, std::numeric_limits<int>::max())));
  Teuchos::setStringToIntegralParameter<int>(
      "Scaling", "Stiffness Diagonal",
      "IQN-ILS: the least-squares problem in the plain 2-norm or weighted by sqrt |diag W| of the "
      "relaxed unknowns (at the start of the load step)",
      Teuchos::tuple<std::string>("None", "Stiffness Diagonal"), valid.get());
  valid->set("Filter Limit", 1.0e-2,
             "IQN-ILS, in (0, 1): a column whose part orthogonal to the newer columns is below this "
             "times its norm is dropped (QR2 filter)",
             Teuchos::rcp(new Teuchos::EnhancedNumberValidator<double>(0.0, 1.0)));
  valid->set("Tolerance", 1.0e-12,
             "in (0, 1): converged when ||f|| <= this * F_ref and |interface update| <= this * |x_I|",
             Teuchos::rcp(new Teuchos::EnhancedNumberValidator<double>(0.0, 1.0)));
  valid->set("Maximum Iterations", 200,
             "Outer iterations per load step before the run stops (>= 1)",
             Teuchos::rcp(new Teuchos::EnhancedNumberValidator<int>(1, std::numeric_limits<int>::max())));
  valid->set("Block Newton Iterations", 25,
             "Newton iterations per block and outer iteration (>= 1; linear models need 1)",
             Teuchos::rcp(new Teuchos::EnhancedNumberValidator<int>(1, std::numeric_limits<int>::max())));
  return valid;
}

PartitionedSolver::~PartitionedSolver() = default;

PartitionedSolver::PartitionedSolver(const Teuchos::RCP<Teuchos::ParameterList>& piroParams,
                                     const Teuchos::RCP<Teuchos::ParameterList>& partitionedParams,
                                     const Teuchos::RCP<Thyra::ModelEvaluator<double>>& model,
                                     std::vector<std::vector<LO>> blocks,
                                     const Teuchos::RCP<Piro::ObserverBase<double>>& observer)
    : PiroStyleSolver(model, observer, "Partitioned"), piroParams_(piroParams),
      blockIndices_(std::move(blocks)),
      fixed_(Teuchos::rcp(new FixedTimeModel(model))) {
  TEUCHOS_TEST_FOR_EXCEPTION(is_null(piroParams) || is_null(partitionedParams) || is_null(model),
                             std::invalid_argument, "PartitionedSolver needs parameter lists and a model");
  // Parameters: ours, then the parts of "Piro" we read.
  Teuchos::ParameterList& pp = *partitionedParams;
  validateAndSetDefaults(pp, *getValidParameters());
  requireInRange(pp, "Relaxation Factor", pp.get<double>("Relaxation Factor"), 0.0, 1.0);
  requireInRange(pp, "Tolerance", pp.get<double>("Tolerance"), 0.0, 1.0);
  if (!(pp.get<double>("Tolerance") < 1.0))
    throw InputError("parameter \"" + parameterPath(pp, "Tolerance") + "\" = 1 is out of range: allowed (0, 1)");
  getIntInRange(pp, "Maximum Iterations", 1, std::numeric_limits<int>::max());
  getIntInRange(pp, "Block Newton Iterations", 1, std::numeric_limits<int>::max());
  getIntInRange(pp, "Reuse Steps", 0, std::numeric_limits<int>::max());
  getIntInRange(pp, "Maximum Columns", 1, std::numeric_limits<int>::max());
  requireInRange(pp, "Filter Limit", pp.get<double>("Filter Limit"), 0.0, 1.0);
  if (!(pp.get<double>("Filter Limit") < 1.0))
    throw InputError("parameter \"" + parameterPath(pp, "Filter Limit") + "\" = 1 is out of range: allowed (0, 1)");
  params_ = pp;

  if (piroParams->isParameter("Solver Type") &&
      piroParams->get<std::string>("Solver Type") != "NOX")
    throw InputError("\"" + parameterPath(*piroParams, "Solver Type") + "\" = " +
                     piroParams->get<std::string>("Solver Type") +
                     ": the partitioned solver solves static problems only (Solver Type NOX)");
  Teuchos::ParameterList& ls = piroParams->sublist("Load Stepping");
  validateAndSetDefaults(ls, *LoadSteppingSolver::getValidParameters());
  getIntInRange(ls, "Number of Steps", 1, std::numeric_limits<int>::max());
  getPositive(ls, "Final Time");
  Teuchos::ParameterList& newton = piroParams->sublist("Newton");
  validateAndSetDefaults(newton, *NewtonConvergenceTest::getValidParameters());
  requireInRange(newton, "Relative Tolerance", newton.get<double>("Relative Tolerance"), 0.0, 1.0);
  requireInRange(newton, "Step Tolerance", newton.get<double>("Step Tolerance"), 0.0, 1.0);

  const Scheme scheme = params_.get<std::string>("Scheme") == "Jacobi" ? Scheme::Jacobi : Scheme::GaussSeidel;
  const Relaxation relax = relaxationOf(params_);
  stats_.origin = std::string("grainbridge (block ") + schemeName(scheme) + ", " + relaxationName(relax) +
                  " relaxation), load stepping by grainbridge";

  // The model: Tpetra x and a Tpetra CrsMatrix W whose rows are x's map.
  RCP<const Map> xMap;
  RCP<CrsMatrix> W;
  try {
    xMap = Extract::getTpetraMap(model->get_x_space());
    W_ = model->create_W_op();
    W = Teuchos::rcp_dynamic_cast<CrsMatrix>(Extract::getTpetraOperator(W_), true);
  } catch (const std::exception& e) {
    throw InputError(std::string("the partitioned solver needs a model with a Tpetra x space and a "
                                 "Tpetra CrsMatrix W_op: ") + e.what());
  }
  const RCP<const Comm> comm = xMap->getComm();
  if (!W->getRowMap()->isSameAs(*xMap) || !W->getDomainMap()->isSameAs(*xMap))
    throw InputError("the partitioned solver needs W's row and domain maps to be the map of x");

  // The blocks: disjoint, covering all local indices, each non-empty somewhere, the same count on
  // every rank. Checked on every rank, reported on every rank.
  const size_t nLocal = xMap->getNodeNumElements();
  std::string problem;
  {
    std::vector<int> owner(nLocal, -1);
    for (size_t b = 0; b < blockIndices_.size() && problem.empty(); ++b)
      for (LO i : blockIndices_[b]) {
        if (i < 0 || static_cast<size_t>(i) >= nLocal) {
          problem = "block " + std::to_string(b) + " has local index " + std::to_string(i) +
                    ", outside [0, " + std::to_string(nLocal) + ")";
          break;
        }
        if (owner[i] >= 0) {
          problem = "local index " + std::to_string(i) + " is in blocks " + std::to_string(owner[i]) +
                    " and " + std::to_string(b);
          break;
        }
        owner[i] = static_cast<int>(b);
      }
    for (size_t i = 0; i < nLocal && problem.empty(); ++i)
      if (owner[i] < 0) problem = "local index " + std::to_string(i) + " is in no block";
  }
  const int nBlocks = static_cast<int>(blockIndices_.size());
  int minBlocks = 0, maxBlocks = 0, bad = problem.empty() ? 0 : 1, anyBad = 0;
  Teuchos::reduceAll<int, int>(*comm, Teuchos::REDUCE_MIN, nBlocks, Teuchos::ptr(&minBlocks));
  Teuchos::reduceAll<int, int>(*comm, Teuchos::REDUCE_MAX, nBlocks, Teuchos::ptr(&maxBlocks));
  Teuchos::reduceAll<int, int>(*comm, Teuchos::REDUCE_MAX, bad, Teuchos::ptr(&anyBad));
  if (minBlocks != maxBlocks)
    throw InputError("the partitioned solver got different numbers of blocks on different ranks (" +
                     std::to_string(minBlocks) + " to " + std::to_string(maxBlocks) + ")");
  if (nBlocks < 1) throw InputError("the partitioned solver needs at least one block");
  if (anyBad)
    throw InputError("invalid blocks for the partitioned solver on rank " +
                     std::to_string(comm->getRank()) + ": " +
                     (problem.empty() ? std::string("(the problem is on another rank)") : problem));

  // Block id and block global id of every column of W (ghost columns included).
  MultiVector tags(xMap, 2);
  std::vector<RCP<const Map>> maps;
  for (int b = 0; b < nBlocks; ++b) {
    maps.push_back(Teuchos::rcp(new Map(Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid(),
                                        blockIndices_[b].size(), 0, comm)));
    if (maps.back()->getGlobalNumElements() == 0)
      throw InputError("block " + std::to_string(b) + " of the partitioned solver is empty on every rank");
    auto t = tags.getLocalViewHost(Tpetra::Access::ReadWrite);
    for (size_t j = 0; j < blockIndices_[b].size(); ++j) {
      t(blockIndices_[b][j], 0) = b;
      t(blockIndices_[b][j], 1) = static_cast<double>(maps.back()->getGlobalElement(static_cast<LO>(j)));
    }
  }
  MultiVector colTags(W->getColMap(), 2);
  colTags.doImport(tags, Import(xMap, W->getColMap()), Tpetra::INSERT);
  auto ct = colTags.getLocalViewHost(Tpetra::Access::ReadOnly);
  const auto Wl = W->getLocalMatrixHost();

  const Teuchos::RCP<Teuchos::ParameterList> strat = Teuchos::sublist(piroParams, "Stratimikos");
  lows_ = createLinearSolveFactory(*strat, comm->getSize());

  for (int b = 0; b < nBlocks; ++b) {
    auto blk = std::make_unique<Block>();
    blk->lids = blockIndices_[b];
    blk->map = maps[b];
    size_t maxRow = 1;
    for (LO i : blk->lids) maxRow = std::max<size_t>(maxRow, Wl.graph.row_map(i + 1) - Wl.graph.row_map(i));
    auto graph = Teuchos::rcp(new CrsGraph(blk->map, maxRow));
    std::vector<GO> cols;
    for (size_t j = 0; j < blk->lids.size(); ++j) {
      const LO i = blk->lids[j];
      cols.clear();
      for (auto k = Wl.graph.row_map(i); k < Wl.graph.row_map(i + 1); ++k) {
        const LO c = Wl.graph.entries(k);
        if (static_cast<int>(ct(c, 0)) == b) cols.push_back(static_cast<GO>(ct(c, 1)));
      }
      graph->insertGlobalIndices(blk->map->getGlobalElement(static_cast<LO>(j)),
                                 Teuchos::ArrayView<const GO>(cols.data(), cols.size()));
    }
    graph->fillComplete(blk->map, blk->map);
    blk->A = Teuchos::rcp(new CrsMatrix(graph));
    blk->A->setAllToScalar(0.0);
    blk->A->fillComplete();
    // Where each entry of A comes from in W.
    const auto Al = blk->A->getLocalMatrixHost();
    const Map& aCols = *blk->A->getColMap();
    blk->src.assign(Al.values.extent(0), std::numeric_limits<size_t>::max());
    for (size_t j = 0; j < blk->lids.size(); ++j) {
      const LO i = blk->lids[j];
      for (auto k = Wl.graph.row_map(i); k < Wl.graph.row_map(i + 1); ++k) {
        const LO c = Wl.graph.entries(k);
        if (static_cast<int>(ct(c, 0)) != b) continue;
        const LO ac = aCols.getLocalElement(static_cast<GO>(ct(c, 1)));
        for (auto a = Al.graph.row_map(j); a < Al.graph.row_map(j + 1); ++a)
          if (Al.graph.entries(a) == ac) blk->src[a] = k;
      }
    }
    TEUCHOS_TEST_FOR_EXCEPTION(
        std::find(blk->src.begin(), blk->src.end(), std::numeric_limits<size_t>::max()) != blk->src.end(),
        std::logic_error, "PartitionedSolver: a block matrix entry has no source in W");
    blk->space = Thyra::createVectorSpace<double, LO, GO, Node>(blk->map);
    blk->op = Thyra::createConstLinearOp<double, LO, GO, Node>(
        Teuchos::rcp_implicit_cast<const Tpetra::Operator<double, LO, GO, Node>>(
            Teuchos::rcp_implicit_cast<const CrsMatrix>(blk->A)),
        blk->space, blk->space);
    blk->solver = lows_->createOp();
    blk->rhs = Teuchos::rcp(new Vector(blk->map));
    blk->dx = Teuchos::rcp(new Vector(blk->map));
    blocks_.push_back(std::move(blk));
  }
}

void PartitionedSolver::evaluate(const RCP<const Thyra::VectorBase<double>>& x, double t,
                                 const RCP<const Thyra::VectorBase<double>>& p,
                                 const RCP<Thyra::VectorBase<double>>& f,
                                 const RCP<Thyra::LinearOpBase<double>>& W) const {
  fixed_->setTime(t);
  auto in = fixed_->createInArgs();
  in.set_x(x);
  if (in.Np() > 0) in.set_p(0, p);
  auto out = fixed_->createOutArgs();
  out.set_f(f);
  if (nonnull(W)) out.set_W_op(W);
  fixed_->evalModel(in, out);
}

int PartitionedSolver::solveBlock(Block& b, const RCP<Thyra::VectorBase<double>>& x, double t,
                                  const RCP<const Thyra::VectorBase<double>>& p, double floor) const {
  const Teuchos::ParameterList& newton = piroParams_->sublist("Newton");
  const double relTol = newton.get<double>("Relative Tolerance");
  const double stepTol = newton.get<double>("Step Tolerance");
  const int maxIts = params_.get<int>("Block Newton Iterations");
  const Comm& comm = *b.map->getComm();
  const RCP<Vector> xt = Extract::getTpetraVector(x);
  auto f = Thyra::createMember(model_->get_f_space());
  const RCP<Vector> ft = Extract::getTpetraVector(f);
  const auto Wcrs = Teuchos::rcp_dynamic_cast<CrsMatrix>(Extract::getTpetraOperator(W_), true);
  auto rhsT = Thyra::createVector(b.rhs, b.space);
  auto dxT = Thyra::createVector(b.dx, b.space);

  double norm0 = 0.0;
  int its = 0;
  for (int i = 0; i < maxIts; ++i) {
    evaluate(x, t, p, f, W_);
    {
      auto fv = ft->getLocalViewHost(Tpetra::Access::ReadOnly);
      auto r = b.rhs->getLocalViewHost(Tpetra::Access::OverwriteAll);
      for (size_t j = 0; j < b.lids.size(); ++j) r(j, 0) = -fv(b.lids[j], 0);
    }
    const double norm = b.rhs->norm2();
    if (i == 0) norm0 = norm;
    if (norm <= floor || (i > 0 && norm <= relTol * norm0)) break;
    {
      const auto Wl = Wcrs->getLocalMatrixHost();
      const auto Al = b.A->getLocalMatrixHost();
      for (size_t k = 0; k < b.src.size(); ++k) Al.values(k) = Wl.values(b.src[k]);
    }
    Thyra::initializeOp<double>(*lows_, b.op, b.solver.ptr());
    b.dx->putScalar(0.0);
    Thyra::solve<double>(*b.solver, Thyra::NOTRANS, *rhsT, dxT.ptr());
    ++its;
    double dxLocal = 0.0, xLocal = 0.0;
    {
      auto d = b.dx->getLocalViewHost(Tpetra::Access::ReadOnly);
      auto xv = xt->getLocalViewHost(Tpetra::Access::ReadWrite);
      for (size_t j = 0; j < b.lids.size(); ++j) {
        xv(b.lids[j], 0) += d(j, 0);
        dxLocal += d(j, 0) * d(j, 0);
        xLocal += xv(b.lids[j], 0) * xv(b.lids[j], 0);
      }
    }
    const double dxNorm = std::sqrt(globalSum(comm, dxLocal)), xNorm = std::sqrt(globalSum(comm, xLocal));
    if (!std::isfinite(dxNorm))
      throw RunError("partitioned solver: non-finite Newton update of a block at t = " + std::to_string(t));
    if (dxNorm <= stepTol * xNorm) break;
  }
  return its;
}

void PartitionedSolver::evalModelImpl(const MEB::InArgs<double>& inArgs,
                                      const MEB::OutArgs<double>& outArgs) const {
  const Teuchos::ParameterList& ls = piroParams_->sublist("Load Stepping");
  const int n = ls.get<int>("Number of Steps");
  const double T = ls.get<double>("Final Time");
  const Scheme scheme = params_.get<std::string>("Scheme") == "Jacobi" ? Scheme::Jacobi : Scheme::GaussSeidel;
  const Relaxation relax = relaxationOf(params_);
  const double omega0 = params_.get<double>("Relaxation Factor");
  const int reuse = params_.get<int>("Reuse Steps");
  const size_t maxColumns = static_cast<size_t>(params_.get<int>("Maximum Columns"));
  const double filter = params_.get<double>("Filter Limit");
  const bool useScaling = params_.get<std::string>("Scaling") == "Stiffness Diagonal";
  // IQN-ILS difference columns, newest first (kept across load steps up to Reuse Steps).
  std::deque<QNColumn> columns;
  // The relaxed unknowns: the last block, except for IQN-ILS under Jacobi, which accelerates the
  // map of all blocks together (the last block's new value is not a function of its old one).
  std::vector<LO> relaxed = blocks_.back()->lids;
  if (relax == Relaxation::IQNILS) {
    relaxed.clear();
    for (const auto& b : blocks_) relaxed.insert(relaxed.end(), b->lids.begin(), b->lids.end());
  }
  const double tol = params_.get<double>("Tolerance");
  const int maxOuter = params_.get<int>("Maximum Iterations");
  const Block& last = *blocks_.back();
  const Comm& comm = *last.map->getComm();
  const bool print = piroParams_->sublist("Newton").get<bool>("Print Iterations") && comm.getRank() == 0;

  stats_.steps = 0;
  stats_.newtonIterations = 0;
  stats_.maxNewtonIterations = 0;
  stats_.partitionedIterations = 0;
  stats_.maxPartitionedIterations = 0;
  stats_.lastResidualHistory.clear();
  iterationsPerStep_.clear();
  lastOmegas_.clear();
  lastColumns_.clear();

  const auto p = loadFactor(inArgs);
  auto x = model_->getNominalValues().get_x()->clone_v();
  const RCP<Vector> xt = Extract::getTpetraVector(x);
  auto zero = Thyra::createMember(model_->get_x_space());
  Thyra::assign(zero.ptr(), 0.0);
  observe(*x, *zero, *zero, 0.0);
  auto f = Thyra::createMember(model_->get_f_space());

  double forceScale = 0.0;
  for (int k = 1; k <= n; ++k) {
    const double t = T * static_cast<double>(k) / static_cast<double>(n);
    evaluate(x, t, p, f, Teuchos::null);
    const double r0 = Thyra::norm_2(*f);
    forceScale = std::max(forceScale, r0);
    // A block residual below a tenth of the outer tolerance is as good as zero for the outer
    // test; Newton iterations below it only stir round-off (on the glued chain a block solve
    // relative to its own, already tiny, start residual asks for less than the round-off floor).
    const double blockFloor = 0.1 * tol * forceScale;
    std::vector<double> history{r0}, updates, omegas;
    std::vector<int> columnsUsed;
    double omega = omega0;
    std::vector<double> rPrev, hPrev, scale;
    while (!columns.empty() && columns.back().step < k - reuse) columns.pop_back();
    int it = 0;
    bool converged = r0 == 0.0;
    while (!converged) {
      if (it == maxOuter) {
        std::ostringstream os;
        os << std::setprecision(6) << "partitioned solution (block " << schemeName(scheme) << ", "
           << relaxationName(relax) << " relaxation) did not converge in " << maxOuter
           << " outer iterations (\"" << parameterPath(params_, "Maximum Iterations") << "\") in load step "
           << k << " of " << n << " (t = " << t << "); F_ref = " << forceScale
           << ", tolerance " << tol << "; residual history ||f||:";
        for (double h : history) os << " " << h;
        os << "; relative interface updates:";
        for (double u : updates) os << " " << u;
        if (relax != Relaxation::IQNILS)
          os << " (a split that is compliant in bending next to a stiff coupling needs Relaxation = "
                "IQN-ILS: docs/solvers.md)";
        throw RunError(os.str());
      }
      ++it;
      long long newtonIts = 0;
      std::vector<double> xOldI, xNewI;
      if (scheme == Scheme::GaussSeidel) {
        if (relax == Relaxation::IQNILS) xOldI = gather(*xt, relaxed);
        for (size_t b = 0; b + 1 < blocks_.size(); ++b) {
          const int its = solveBlock(*blocks_[b], x, t, p, blockFloor);
          newtonIts += its;
          stats_.maxNewtonIterations = std::max<long long>(stats_.maxNewtonIterations, its);
        }
        if (relax != Relaxation::IQNILS) xOldI = gather(*xt, relaxed);
        const int its = solveBlock(*blocks_.back(), x, t, p, blockFloor);
        newtonIts += its;
        stats_.maxNewtonIterations = std::max<long long>(stats_.maxNewtonIterations, its);
        xNewI = gather(*xt, relaxed);
      } else {
        const auto xOld = x->clone_v();
        for (size_t b = 0; b < blocks_.size(); ++b) {
          auto y = xOld->clone_v();
          const int its = solveBlock(*blocks_[b], y, t, p, blockFloor);
          newtonIts += its;
          stats_.maxNewtonIterations = std::max<long long>(stats_.maxNewtonIterations, its);
          scatter(gather(*Extract::getConstTpetraVector(y), blocks_[b]->lids), blocks_[b]->lids, *xt);
        }
        xOldI = gather(*Extract::getConstTpetraVector(xOld), relaxed);
        xNewI = gather(*xt, relaxed);
      }
      stats_.newtonIterations += newtonIts;

      // Relaxation of the interface block: x_I = x_I,old + omega r with r the unrelaxed update.
      std::vector<double> r(xNewI.size());
      for (size_t j = 0; j < r.size(); ++j) r[j] = xNewI[j] - xOldI[j];
      // The sweep's own state H(x), every block just solved, is tested first: near the round-off
      // floor its residual is the cleaner one (a relaxed or least-squares combination of noisy
      // iterates is not an equilibrium of any block), so it is returned when it passes.
      {
        evaluate(x, t, p, f, Teuchos::null);
        const double fSweep = Thyra::norm_2(*f);
        const double rNorm = std::sqrt(dot(comm, r, r)), xNorm = std::sqrt(dot(comm, xNewI, xNewI));
        if (std::isfinite(fSweep) && fSweep <= tol * forceScale && rNorm <= tol * xNorm) {
          history.push_back(fSweep);
          updates.push_back(xNorm > 0.0 ? rNorm / xNorm : rNorm);
          omegas.push_back(std::numeric_limits<double>::quiet_NaN());
          columnsUsed.push_back(0);
          if (print)
            std::cout << "  partitioned step " << k << " iteration " << it << ": ||f|| / F_ref = "
                      << fSweep / forceScale << ", |r| / |x_I| = " << updates.back()
                      << " (unrelaxed sweep accepted), block Newton iterations " << newtonIts << "\n";
          converged = true;
          continue;
        }
      }
      // (it > 1, not !rPrev.empty(): the interface may have no entries on this rank, and the
      // dot products are collective.)
      if (relax == Relaxation::Aitken && it > 1) {
        std::vector<double> d(r.size());
        for (size_t j = 0; j < r.size(); ++j) d[j] = r[j] - rPrev[j];
        const double dd = dot(comm, d, d);
        if (dd > 0.0)
          omega = std::clamp(-omega * dot(comm, rPrev, d) / dd, minAitkenFactor(), maxAitkenFactor());
      }
      std::vector<double> xI(r.size());
      int used = 0;
      if (relax == Relaxation::IQNILS) {
        // New column pair from the previous iterate of this step; then the least-squares update
        // x_I = H(x_I,old) + W alpha, alpha = argmin |V alpha + r| (constant factor without columns).
        if (it > 1) {
          QNColumn c{std::vector<double>(r.size()), std::vector<double>(r.size()), k};
          for (size_t j = 0; j < r.size(); ++j) {
            c.v[j] = r[j] - rPrev[j];
            c.w[j] = xNewI[j] - hPrev[j];
          }
          columns.push_front(std::move(c));
          if (columns.size() > maxColumns) columns.pop_back();
        }
        // (columns.size() is the same on every rank: the filter's decisions use global norms.)
        if (it == 1) {
          // Scaling of the least-squares problem: sqrt of |diag W| of the relaxed unknowns at the
          // start of the step (an energy-like norm); 1 where the diagonal is 0 (multipliers).
          evaluate(x, t, p, f, W_);
          const auto Wc = Teuchos::rcp_dynamic_cast<CrsMatrix>(Extract::getTpetraOperator(W_), true);
          Vector diag(Wc->getRowMap());
          Wc->getLocalDiagCopy(diag);
          scale = gather(diag, relaxed);
          for (double& d : scale) d = useScaling && std::abs(d) > 0.0 ? std::sqrt(std::abs(d)) : 1.0;
        }
        if (!columns.empty()) used = iqnIlsUpdate(comm, columns, r, xNewI, filter, scale, xI);
        if (used == 0)
          for (size_t j = 0; j < r.size(); ++j) xI[j] = xOldI[j] + omega0 * r[j];
        hPrev = xNewI;
      } else {
        for (size_t j = 0; j < r.size(); ++j) xI[j] = xOldI[j] + omega * r[j];
      }
      scatter(xI, relaxed, *xt);
      omegas.push_back(relax == Relaxation::IQNILS && used > 0 ? std::numeric_limits<double>::quiet_NaN()
                                                              : (relax == Relaxation::IQNILS ? omega0 : omega));
      columnsUsed.push_back(used);
      const double rNorm = std::sqrt(dot(comm, r, r)), xINorm = std::sqrt(dot(comm, xI, xI));
      rPrev = std::move(r);

      evaluate(x, t, p, f, Teuchos::null);
      const double fNorm = Thyra::norm_2(*f);
      history.push_back(fNorm);
      updates.push_back(xINorm > 0.0 ? rNorm / xINorm : rNorm);
      if (!std::isfinite(fNorm) || !std::isfinite(rNorm)) {
        std::ostringstream os;
        os << "partitioned solution: non-finite residual or interface update in outer iteration " << it
           << " of load step " << k << " (t = " << t << "); residual history ||f||:";
        for (double h : history) os << " " << h;
        throw RunError(os.str());
      }
      if (print)
        std::cout << "  partitioned step " << k << " iteration " << it << ": ||f|| / F_ref = "
                  << fNorm / forceScale << ", |r| / |x_I| = " << updates.back() << (relax == Relaxation::IQNILS ? ", IQN-ILS columns " : ", omega = ")
                  << (relax == Relaxation::IQNILS ? static_cast<double>(used) : omega)
                  << ", block Newton iterations " << newtonIts << "\n";
      converged = fNorm <= tol * forceScale && rNorm <= tol * xINorm;
    }
    iterationsPerStep_.push_back(it);
    stats_.partitionedIterations += it;
    stats_.maxPartitionedIterations = std::max<long long>(stats_.maxPartitionedIterations, it);
    stats_.lastResidualHistory = history;
    lastOmegas_ = omegas;
    lastColumns_ = columnsUsed;
    stats_.steps = k;
    stats_.finalTime = t;
    observe(*x, *zero, *zero, t);
  }
  returnFinalState(outArgs, *x);
}

}  // namespace grainbridge::solvers
