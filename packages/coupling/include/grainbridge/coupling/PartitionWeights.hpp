#pragma once
/// \file PartitionWeights.hpp
/// \brief The discrete energy partition: weights of bonds, particles, elements and nodes from a
/// partition of unity w_DE(x) + w_FE(x) = 1 (seed eqs. 28-29).

#include <vector>

#include "grainbridge/coupling/EnergyPartition.hpp"

namespace grainbridge::coupling {

/// \brief Cell and point weights of both modules, consistent with each other.
///
/// The partition is discretised on the FE mesh: element e gets w_FE,e = w_FE(midpoint of e),
/// which defines an element-wise constant field W_FE(x) (0 outside the mesh). The DE weights
/// follow from it, so that w_DE + w_FE = 1 holds exactly wherever both exist:
///  - bond c between particles i, i+1: w_DE,c = 1 - (1/d) int_{x_i}^{x_i+1} W_FE(x) dx,
///  - particle p (its mass): 1 - W_FE(x_p) (the mean of both sides at a node),
///  - node a (lumped mass): the length-weighted mean of w_FE,e over the elements at a.
/// docs/theory/coupling.md explains why the FE mesh, not the particles, carries the partition.
struct PartitionWeights {
  std::vector<double> bonds, particles, elements, nodes;

  static PartitionWeights compute(const EnergyPartition& partition,
                                  const std::vector<double>& particleX,
                                  const std::vector<double>& nodeX);
  /// Weight 1 for every cell and point of both modules (no overlap energy to share).
  static PartitionWeights unweighted(size_t numParticles, size_t numNodes);
};

}  // namespace grainbridge::coupling
