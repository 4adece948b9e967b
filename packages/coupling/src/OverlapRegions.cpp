#include "grainbridge/coupling/OverlapRegions.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "grainbridge/core/Errors.hpp"
#include "grainbridge/core/ParameterChecks.hpp"

namespace grainbridge::coupling {

namespace {
/// Positions closer than this (relative to the layout's length) count as the same point.
constexpr double kRelativeTolerance = 1e-12;
}  // namespace

Teuchos::RCP<const Teuchos::ParameterList> OverlapRegions::getValidParameters() {
  auto valid = Teuchos::rcp(new Teuchos::ParameterList("Regions"));
  valid->set("Prescribed Overlap Start", 0.0, "a in m: B-hat^h = [a, b] (FE nodes prescribed by the particles)");
  valid->set("Ghost Overlap Start", 0.0, "b in m (>= a): B-tilde^h = (b, c] (ghost particles, free nodes)");
  valid->set("Ghost Overlap End", 0.0, "c in m (>= b): beyond c the continuum is alone (B-bar^h)");
  return valid;
}

OverlapRegions::OverlapRegions(Teuchos::ParameterList& regions, ContinuumSide side) : side_(side) {
  validateAndSetDefaults(regions, *getValidParameters());
  a_ = regions.get<double>("Prescribed Overlap Start");
  b_ = regions.get<double>("Ghost Overlap Start");
  c_ = regions.get<double>("Ghost Overlap End");
  const double big = std::numeric_limits<double>::max();
  requireInRange(regions, "Prescribed Overlap Start", a_, -big, big, true);
  if (side_.side() == ContinuumSide::Side::Right) {
    requireInRange(regions, "Ghost Overlap Start", b_, a_, big, true);
    requireInRange(regions, "Ghost Overlap End", c_, b_, big, true);
    return;
  }
  // The mirror image: a >= b >= c (s = -x increases toward the continuum).
  try {
    requireInRange(regions, "Ghost Overlap Start", b_, -big, a_, true);
    requireInRange(regions, "Ghost Overlap End", c_, -big, b_, true);
  } catch (const InputError& e) {
    throw InputError(std::string(e.what()) + " (with Coupling->Continuum Side = Left the regions run "
                                             "right to left: a >= b >= c)");
  }
}

OverlapRegions::Roles OverlapRegions::classify(const std::vector<double>& particles,
                                               const std::vector<double>& nodes) const {
  if (particles.empty() || nodes.size() < 2)
    throw InputError("a coupled scene needs particles and at least one finite element");
  const double length = std::max(particles.back(), nodes.back()) - std::min(particles.front(), nodes.front());
  const double tol = kRelativeTolerance * std::max(length, std::abs(c_));
  auto same = [&](double x, double y) { return std::abs(x - y) <= tol; };
  auto fail = [](const std::string& what, long long i, double x, const std::string& why) {
    std::ostringstream os;
    os << what << " " << i << " at x = " << x << " " << why;
    throw InputError(os.str());
  };
  // Everything below compares s = sign x (ContinuumSide): the regions of Fig. 4 in increasing s.
  const ContinuumSide& S = side_;
  const bool right = S.side() == ContinuumSide::Side::Right;
  const double sa = S.s(a_), sb = S.s(b_), sc = S.s(c_);
  const long long np = static_cast<long long>(particles.size()), nn = static_cast<long long>(nodes.size());
  // The node that starts the mesh in s (its first node on the Right, its last on the Left), and
  // the particle that ends the chain in s.
  const long long meshStart = S.inSOrder(0, nn), meshEnd = S.inSOrder(nn - 1, nn);
  const long long chainEnd = S.inSOrder(np - 1, np);
  const bool hatEmpty = same(a_, b_);
  for (long long n = 0; n < nn; ++n)
    if (S.s(nodes[n]) < sa - tol)
      fail("node", n, nodes[n], std::string("lies in the pure particle region (") + (right ? "x < a" : "x > a") +
                                    " = Coupling->Regions->Prescribed Overlap Start)");
  if (!same(nodes[meshStart], a_) && S.s(nodes[meshStart]) > sa)
    fail("node", meshStart, nodes[meshStart],
         std::string(right ? "starts" : "ends") + " the mesh " + S.towardContinuum() + " of the overlap start a = " +
             std::to_string(a_) + ": the mesh must " + (right ? "start" : "end") + " at a");
  auto isNode = [&](double x) {
    return std::any_of(nodes.begin(), nodes.end(), [&](double n) { return same(n, x); });
  };
  if (!hatEmpty && (!isNode(a_) || !isNode(b_))) {
    std::ostringstream os;
    os << "Coupling->Regions: the prescribed overlap [a, b] = [Prescribed Overlap Start, Ghost Overlap "
          "Start] = [" << a_ << ", " << b_
       << "] must start and end on FE nodes, so that it is made of whole elements";
    throw InputError(os.str());
  }
  if (sc > S.s(nodes[meshEnd]) + tol) {
    std::ostringstream os;
    os << "Coupling->Regions->Ghost Overlap End: the ghost overlap ends at c = " << c_ << ", "
       << S.towardContinuum() << " of the " << S.continuumEnd() << " node at x = " << nodes[meshEnd]
       << " (allowed: c " << (right ? "<=" : ">=") << " the " << (right ? "end" : "start") << " of the mesh)";
    throw InputError(os.str());
  }

  // Between the last particle and c the DE weight of the energy partition would be positive on
  // a region without particles: energy of the overlap lost (the tip rotation of the seed's
  // transverse scene moved by 1.2 %, issue 17).
  if (sc > S.s(particles[chainEnd]) + tol) {
    std::ostringstream os;
    os << "Coupling->Regions->Ghost Overlap End: the ghost overlap ends at c = " << c_ << ", "
       << S.towardContinuum() << " of the " << S.continuumEnd() << " particle at x = " << particles[chainEnd]
       << " (allowed: " << (right ? "b <= c <= the last" : "b >= c >= the first")
       << " particle; the overlap must be covered by particles)";
    throw InputError(os.str());
  }
  Roles r;
  for (long long i = 0; i < np; ++i) {
    const double x = particles[i], s = S.s(x);
    if (s <= sb + tol) {
      r.freeParticles.push_back(i);
      if (!hatEmpty && s >= sa - tol) r.projectionParticles.push_back(i);
    } else if (s <= sc + tol) {
      r.ghostParticles.push_back(i);
    } else {
      fail("particle", i, x, std::string("lies in the pure continuum region (") + (right ? "x > c" : "x < c") +
                                 " = " + std::to_string(c_) +
                                 ", Coupling->Regions->Ghost Overlap End): the chain must " +
                                 (right ? "end" : "start") + " inside the overlap");
    }
  }
  for (long long a = 0; a < nn; ++a) {
    if (!hatEmpty && S.s(nodes[a]) <= sb + tol)
      r.prescribedNodes.push_back(a);
    else
      r.freeNodes.push_back(a);
  }
  return r;
}

}  // namespace grainbridge::coupling
