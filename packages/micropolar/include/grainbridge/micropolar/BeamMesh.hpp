#pragma once
/// \file BeamMesh.hpp
/// \brief The 1D finite-element mesh of the beam axis: node coordinates x along x1.

#include <vector>

#include <Teuchos_ParameterList.hpp>

namespace grainbridge::micropolar {

/// \brief Nodes x_0 < x_1 < ... < x_N on the beam axis; element e joins nodes e and e+1
/// (the ChainTopology cell e).
///
/// Scene sublist "Mesh":
///  - default: Start, End, Number of Elements N; with Grading r != 1 the element lengths grow
///    geometrically from the first to the last, h_{N-1} / h_0 = r (r < 1 refines toward End);
///  - Node Coordinates: an explicit, strictly increasing array (overrides the rest).
/// A zero- or negative-length element is an InputError naming the element and the parameter.
class BeamMesh {
 public:
  /// Mesh with the given node coordinates (InputError unless strictly increasing, >= 2 nodes).
  explicit BeamMesh(std::vector<double> nodes);
  /// Uniform mesh of \p numElements elements on [start, end].
  static BeamMesh uniform(double start, double end, int numElements);
  /// Builds the mesh from a validated "Mesh" list.
  explicit BeamMesh(const Teuchos::ParameterList& meshList);
  static Teuchos::RCP<const Teuchos::ParameterList> getValidParameters();

  long long numNodes() const { return static_cast<long long>(x_.size()); }
  long long numElements() const { return numNodes() - 1; }
  double node(long long i) const { return x_[static_cast<size_t>(i)]; }
  double elementLength(long long e) const { return x_[e + 1] - x_[e]; }
  double length() const { return x_.back() - x_.front(); }
  const std::vector<double>& nodes() const { return x_; }

 private:
  /// Throws InputError naming \p path if any element has length <= 0.
  void check(const std::string& path) const;
  std::vector<double> x_;
};

}  // namespace grainbridge::micropolar
