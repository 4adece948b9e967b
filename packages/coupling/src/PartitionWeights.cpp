#include "grainbridge/coupling/PartitionWeights.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace grainbridge::coupling {
namespace {

/// int_{x0}^{x1} W_FE(x) dx for the element-wise constant field W_FE.
double integrateContinuumWeight(const std::vector<double>& nodeX, const std::vector<double>& wFE,
                                double x0, double x1) {
  double sum = 0.0;
  for (size_t e = 0; e + 1 < nodeX.size(); ++e) {
    const double lo = std::max(x0, nodeX[e]), hi = std::min(x1, nodeX[e + 1]);
    if (hi > lo) sum += wFE[e] * (hi - lo);
  }
  return sum;
}

}  // namespace

PartitionWeights PartitionWeights::compute(const EnergyPartition& partition,
                                           const std::vector<double>& particleX,
                                           const std::vector<double>& nodeX) {
  PartitionWeights w;
  const size_t ne = nodeX.size() > 1 ? nodeX.size() - 1 : 0;
  w.elements.resize(ne);
  for (size_t e = 0; e < ne; ++e)
    w.elements[e] = partition.continuumWeight(0.5 * (nodeX[e] + nodeX[e + 1]));
  w.nodes.resize(nodeX.size());
  for (size_t a = 0; a < nodeX.size(); ++a) {
    double sum = 0.0, length = 0.0;
    for (size_t e : {a - 1, a})
      if (e < ne) {
        const double h = nodeX[e + 1] - nodeX[e];
        sum += w.elements[e] * h;
        length += h;
      }
    w.nodes[a] = length > 0.0 ? sum / length : 1.0;
  }
  const size_t np = particleX.size();
  w.bonds.resize(np > 1 ? np - 1 : 0);
  for (size_t c = 0; c + 1 < np; ++c) {
    const double d = particleX[c + 1] - particleX[c];
    w.bonds[c] = 1.0 - integrateContinuumWeight(nodeX, w.elements, particleX[c], particleX[c + 1]) / d;
  }
  w.particles.resize(np);
  for (size_t p = 0; p < np; ++p) {
    // W_FE at x_p: the mean of the element weights just left and right of x_p.
    const double x = particleX[p];
    double sum = 0.0;
    for (double side : {-1.0, 1.0}) {
      for (size_t e = 0; e < ne; ++e) {
        // Just left / right of x (a particle on a node, up to the round-off of its position,
        // sees both elements; that round-off grows with |x|: a few ulps of it).
        const double tol = 1e-12 * (nodeX[e + 1] - nodeX[e]) + 16.0 * std::numeric_limits<double>::epsilon() * std::abs(x);
        const double xs = x + side * 2.0 * tol;
        const bool inside = nodeX[e] <= xs && xs <= nodeX[e + 1];
        if (inside) {
          sum += w.elements[e];
          break;
        }
      }
    }
    w.particles[p] = 1.0 - 0.5 * sum;
  }
  for (auto* v : {&w.bonds, &w.particles, &w.elements, &w.nodes})
    for (double& x : *v) x = std::clamp(x, 0.0, 1.0);  // round-off of 1 - (1 - w)
  return w;
}

PartitionWeights PartitionWeights::unweighted(size_t numParticles, size_t numNodes) {
  PartitionWeights w;
  w.bonds.assign(numParticles > 1 ? numParticles - 1 : 0, 1.0);
  w.particles.assign(numParticles, 1.0);
  w.elements.assign(numNodes > 1 ? numNodes - 1 : 0, 1.0);
  w.nodes.assign(numNodes, 1.0);
  return w;
}

}  // namespace grainbridge::coupling
