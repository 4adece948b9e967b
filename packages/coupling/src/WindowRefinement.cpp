#include "grainbridge/coupling/WindowRefinement.hpp"

#include <cmath>
#include <sstream>
#include <vector>

#include <Teuchos_Array.hpp>
#include <Thyra_TpetraThyraWrappers.hpp>
#include <Tpetra_Import.hpp>

#include "grainbridge/core/Errors.hpp"
#include "grainbridge/core/ParameterChecks.hpp"
#include "grainbridge/core/TopologyTransfer.hpp"
#include "grainbridge/coupling/ContinuumSide.hpp"
#include "grainbridge/coupling/CoupledModelEvaluator.hpp"
#include "grainbridge/coupling/GhostParticleInterpolation.hpp"
#include "grainbridge/dem/HeterogeneousProperty.hpp"
#include "grainbridge/dem/ParticleChain.hpp"
#include "grainbridge/micropolar/BeamMesh.hpp"

namespace grainbridge::coupling {

namespace {

using Extract = Thyra::TpetraOperatorVectorExtraction<double, LO, GO, Node>;

const char* kWhat = "growing the DE window";

/// The list with its defaults (a copy: the scene's is not changed).
Teuchos::ParameterList withDefaults(const Teuchos::ParameterList& list, const Teuchos::ParameterList& valid) {
  Teuchos::ParameterList copy = list;
  copy.validateParametersAndSetDefaults(valid);
  return copy;
}

/// The mesh of \p fe's "Mesh" list and whether the list gives it in the uniform form (Start, End,
/// Number of Elements, Grading = 1, no Node Coordinates), which the grown list keeps.
struct SceneMesh {
  micropolar::BeamMesh mesh;
  bool uniformForm;
};
SceneMesh sceneMesh(const Teuchos::ParameterList& fe) {
  const Teuchos::ParameterList m = withDefaults(fe.sublist("Mesh"), *micropolar::BeamMesh::getValidParameters());
  const bool uniform = m.get<Teuchos::Array<double>>("Node Coordinates").empty() && m.get<double>("Grading") == 1.0;
  return {micropolar::BeamMesh(m), uniform};
}

/// The whole number of particle spacings \p d in element \p e of \p mesh (length h_e); InputError
/// naming the mesh when h_e / d is not an integer to 1e-9.
long long spacingsIn(const micropolar::BeamMesh& mesh, long long e, double d, const Teuchos::ParameterList& fe) {
  const double h = mesh.elementLength(e), ratio = h / d;
  const long long p = std::llround(ratio);
  if (p < 1 || std::abs(ratio - static_cast<double>(p)) > 1e-9 * ratio) {
    std::ostringstream os;
    os.precision(12);
    os << parameterPath(fe, "Mesh") << ": " << kWhat << " needs elements of a whole number of particle spacings; element "
       << e << " (h = " << h << " m) is " << ratio << " spacings d = 2 R - delta0 = " << d << " m";
    throw InputError(os.str());
  }
  return p;
}

/// The uniform chain's spacing d = 2 R - delta0; InputError for a heterogeneous chain.
double particleSpacing(const Teuchos::ParameterList& de) {
  const Teuchos::ParameterList chain = withDefaults(de, *dem::ParticleChain::getValidParameters());
  if (!chain.get<Teuchos::Array<double>>("Radii").empty())
    throw InputError(parameterPath(de, "Radii") + ": " + kWhat +
                     " needs a uniform chain (one Radius): the added particles' radii would be unknown");
  for (const char* property : {"Radius", "Young's Modulus", "Poisson's Ratio"}) {
    const std::string name = dem::HeterogeneousProperty::sublistName(property);
    if (chain.sublist(name).get<std::string>("Type") != "Constant")
      throw InputError(parameterPath(de, name) + "->Type: " + kWhat +
                       " needs Constant: the particles' values are drawn by index, and the indices change");
  }
  for (const char* property : {"Tensile Strength", "Shear Strength"}) {
    const std::string name = dem::HeterogeneousProperty::sublistName(property);
    const Teuchos::ParameterList& bond = chain.sublist("Bond");
    if (bond.sublist(name).get<std::string>("Type") != "Constant")
      throw InputError(parameterPath(de.sublist("Bond"), name) + "->Type: " + kWhat +
                       " needs Constant: the bonds' values are drawn by index, and the indices change");
  }
  return 2.0 * chain.get<double>("Radius") - chain.sublist("Bond").get<double>("Initial Overlap");
}

/// Adds \p shift to every point index of the conditions of \p module's list (key \p key), an index
/// counted from the end (-1 the last of \p oldCount) first resolved; an index that falls outside
/// [0, \p count) is refused, naming the condition and the point.
void moveConditions(Teuchos::ParameterList& module, const char* key, long long shift, long long oldCount,
                    long long count) {
  if (!module.isSublist("Boundary Conditions")) return;
  Teuchos::ParameterList& all = module.sublist("Boundary Conditions");
  for (auto it = all.begin(); it != all.end(); ++it) {
    if (!all.entry(it).isList()) continue;
    Teuchos::ParameterList& c = all.sublist(all.name(it));
    if (!c.isParameter(key)) continue;
    auto points = c.get<Teuchos::Array<int>>(key);
    for (int& p : points) {
      const long long point = p < 0 ? p + oldCount : p;  // BoundaryConditionSet: -1 is the last
      const long long moved = point + shift;
      if (moved < 0 || moved >= count) {
        std::ostringstream os;
        os << parameterPath(c, key) << ": " << kWhat << " removes point " << point
           << " (it lies in the elements that become particles); hold a point beyond the grown window";
        throw InputError(os.str());
      }
      p = static_cast<int>(moved);
    }
    c.set(key, points);
  }
}

/// The old point ids -> new ones for \p oldCount points, each shifted by \p shift and removed if it
/// leaves [0, \p newCount).
TopologyChange shifted(long long oldCount, long long newCount, long long shift) {
  std::vector<long long> map(static_cast<size_t>(oldCount));
  for (long long i = 0; i < oldCount; ++i) {
    const long long n = i + shift;
    map[static_cast<size_t>(i)] = n >= 0 && n < newCount ? n : -1;
  }
  return TopologyChange(newCount, std::move(map));
}

RCP<Vector> replicated(const Vector& v) {
  const auto& map = *v.getMap();
  auto all = rcp(new Map(map.getGlobalNumElements(), 0, map.getComm(), Tpetra::LocallyReplicated));
  auto out = rcp(new Vector(all));
  out->doImport(v, Import(v.getMap(), all), Tpetra::INSERT);
  return out;
}

}  // namespace

WindowRefinement::WindowRefinement(const Scene& scene, int elements)
    : elements_(elements),
      refined_(scene),
      particleChange_(1, {0}),
      nodeChange_(1, {0}) {
  if (elements < 1) {
    std::ostringstream os;
    os << kWhat << ": the number of elements to grow by is " << elements << ", allowed: >= 1";
    throw InputError(os.str());
  }
  const double d = particleSpacing(scene.particles);
  const ContinuumSide side = ContinuumSide::read(scene.coupling);
  const bool left = side.side() == ContinuumSide::Side::Left;
  const auto [mesh0, uniformForm] = sceneMesh(scene.continuum);
  const long long ne = mesh0.numElements();
  if (ne - elements_ < 1) {
    std::ostringstream os;
    os << parameterPath(scene.continuum.sublist("Mesh"), uniformForm ? "Number of Elements" : "Node Coordinates")
       << ": " << kWhat << " by " << elements_ << " elements leaves the " << ne
       << "-element mesh without elements; allowed: at most " << ne - 1;
    throw InputError(os.str());
  }
  // The k elements at the mesh's particle end (its last on the Left, its first on the Right)
  // become particles: sum_j h_j / d of them, each element holding a whole number.
  long long added = 0;
  for (long long j = 0; j < elements_; ++j) added += spacingsIn(mesh0, left ? ne - 1 - j : j, d, scene.continuum);
  // L: on a uniform mesh k h, h = (End - Start) / N (the mesh is rebuilt from its list, so that
  // form keeps a grown uniform scene what it always was); on another mesh the distance between the
  // kept node and the removed end node (one rounding: the grown bound a lands on the kept node).
  const auto& x = mesh0.nodes();
  const double length = uniformForm ? elements_ * ((x.back() - x.front()) / static_cast<double>(ne))
                                    : (left ? x[ne] - x[ne - elements_] : x[elements_] - x[0]);
  const double shift = side.sign() * length;  // in x, toward the continuum

  // The chain: sum_j p_j particles more at its continuum end (on the Left its origin moves).
  Teuchos::ParameterList& de = refined_.particles;
  const Teuchos::ParameterList chain = withDefaults(de, *dem::ParticleChain::getValidParameters());
  const long long n = chain.get<int>("Number of Particles");
  de.set("Number of Particles", static_cast<int>(n + added));
  if (left) de.set("Origin", chain.get<double>("Origin") + shift);
  const long long points = n + (de.isSublist("Striker") ? 1 : 0);
  // Bonds that start broken keep their bond: bond i joins particles i and i + 1.
  if (de.isSublist("Bond") && de.sublist("Bond").isParameter("Unbonded Pairs") && left) {
    auto pairs = de.sublist("Bond").get<Teuchos::Array<int>>("Unbonded Pairs");
    for (int& b : pairs) b += static_cast<int>(added);
    de.sublist("Bond").set("Unbonded Pairs", pairs);
  }
  moveConditions(de, "Particles", left ? added : 0, n, n + added);
  // On the Right the new particles n .. n + added - 1 follow the old last one (no striker there).
  particleChange_ = left ? shifted(points, points + added, added) : TopologyChange::appended(points, added);

  // The mesh: k elements fewer at its particle end; a graded or explicit mesh as the node
  // coordinates that remain (the nodes beyond are kept where they were, not re-meshed).
  Teuchos::ParameterList& mesh = refined_.continuum.sublist("Mesh");
  if (uniformForm) {
    mesh.set("Number of Elements", static_cast<int>(ne - elements_));
    const char* end = left ? "End" : "Start";
    mesh.set(end, (left ? mesh0.nodes().back() : mesh0.nodes().front()) + shift);
  } else {
    // The uniform-form entries no longer describe it: removed, so that a dumped scene says one thing.
    for (const char* entry : {"Start", "End", "Number of Elements", "Grading"}) mesh.remove(entry, false);
    mesh.set("Node Coordinates", left ? Teuchos::Array<double>(x.begin(), x.end() - elements_)
                                      : Teuchos::Array<double>(x.begin() + elements_, x.end()));
  }
  const long long nodes = ne + 1;
  moveConditions(refined_.continuum, "Nodes", left ? 0 : -elements_, nodes, nodes - elements_);
  nodeChange_ = shifted(nodes, nodes - elements_, left ? 0 : -elements_);

  // The regions move with the window: the strategies' bounds (Bridging Scale: a, b, c; Arlequin:
  // the overlap; Interface has none, its interface is the chain's end and the mesh's start).
  const std::pair<const char*, std::vector<const char*>> bounds[] = {
      {"Regions", {"Prescribed Overlap Start", "Ghost Overlap Start", "Ghost Overlap End"}},
      {"Arlequin", {"Overlap Start", "Overlap End"}}};
  for (const auto& [list, names] : bounds) {
    if (!refined_.coupling.isSublist(list)) continue;
    Teuchos::ParameterList& l = refined_.coupling.sublist(list);
    for (const char* bound : names)
      if (l.isParameter(bound)) l.set(bound, l.get<double>(bound) + shift);
  }
}

WindowRefinement::State WindowRefinement::transfer(const CoupledModelEvaluator& from, CoupledModelEvaluator& to,
                                                   const Thyra::VectorBase<double>& x,
                                                   const Thyra::VectorBase<double>& xDot,
                                                   const Thyra::VectorBase<double>& xDotDot, double t) const {
  CoupledModelEvaluator::ModuleState de, fe;
  from.moduleStates(x, &xDot, &xDotDot, t, 1.0, de, fe);
  const MechanicsModelEvaluator &oldDE = from.particleModule(), &oldFE = from.continuumModule();
  const MechanicsModelEvaluator &newDE = to.particleModule(), &newFE = to.continuumModule();
  // The old continuum on every rank (its nodes are few: the window's coarse side), for the new
  // particles' values; the node coordinates too.
  const int dofs = oldFE.dofsPerPoint();
  std::vector<double> nodeX(static_cast<size_t>(oldFE.numPoints()));
  for (long long a = 0; a < oldFE.numPoints(); ++a) {
    std::vector<double> xa(static_cast<size_t>(oldFE.spatialDimension()));
    oldFE.referencePosition(a, xa.data());
    nodeX[static_cast<size_t>(a)] = xa[0];
  }
  const RCP<Vector> nodeFields[3] = {replicated(*fe.q), replicated(*fe.v), replicated(*fe.a)};

  TopologyTransfer particles(oldDE, newDE, particleChange_), nodes(oldFE, newFE, nodeChange_);
  particles.setNewPointValues([&](long long p, int derivative, double* values) {
    std::vector<double> xp(static_cast<size_t>(newDE.spatialDimension()));
    newDE.referencePosition(p, xp.data());
    long long e = 0;
    double S[3 * 6];
    if (!GhostParticleInterpolation::shapeMatrix(nodeX, xp[0], e, S)) {
      std::ostringstream os;
      os << kWhat << ": new particle " << p << " at x = " << xp[0] << " lies outside the old mesh";
      throw std::logic_error(os.str());
    }
    auto f = nodeFields[derivative]->getLocalViewHost(Tpetra::Access::ReadOnly);
    for (int i = 0; i < dofs; ++i) {
      double sum = 0.0;
      for (int j = 0; j < 2 * dofs; ++j) sum += S[i * 2 * dofs + j] * f(e * dofs + j, 0);
      values[i] = sum;
    }
  });
  const auto thyra = [](const RCP<const Vector>& v) { return Thyra::createConstVector<double, LO, GO, Node>(v); };
  const RCP<const Vector> deStates[3] = {de.q, de.v, de.a}, feStates[3] = {fe.q, fe.v, fe.a};
  State out;
  RCP<Thyra::VectorBase<double>>* targets[3] = {&out.x, &out.xDot, &out.xDotDot};
  for (int k = 0; k < 3; ++k) {
    const auto q = particles.transfer(*thyra(deStates[k]), t, 1.0, k);
    const auto dn = nodes.transfer(*thyra(feStates[k]), t, 1.0, k);
    *targets[k] = Thyra::createMember(to.get_x_space());
    to.restrictToUnknowns(*Extract::getConstTpetraVector(q), *Extract::getConstTpetraVector(dn), **targets[k]);
  }
  to.takeHistory(from, particleChange_, nodeChange_);
  return out;
}

}  // namespace grainbridge::coupling
