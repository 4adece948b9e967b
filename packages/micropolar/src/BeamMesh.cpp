#include "grainbridge/micropolar/BeamMesh.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include <Teuchos_Array.hpp>

#include "grainbridge/core/Errors.hpp"
#include "grainbridge/core/ParameterChecks.hpp"

namespace grainbridge::micropolar {

Teuchos::RCP<const Teuchos::ParameterList> BeamMesh::getValidParameters() {
  auto valid = Teuchos::rcp(new Teuchos::ParameterList("Mesh"));
  valid->set("Start", 0.0, "x1 of the first node, in m");
  valid->set("End", 1.0, "x1 of the last node, in m (> Start)");
  valid->set("Number of Elements", 10, "Two-node elements N (>= 1)");
  valid->set("Grading", 1.0,
             "Ratio of the last to the first element length (> 0); 1: uniform, "
             "lengths grow geometrically in between");
  valid->set("Node Coordinates", Teuchos::Array<double>(),
             "Explicit node coordinates in m, strictly increasing (>= 2 entries); overrides "
             "Start, End, Number of Elements and Grading");
  return valid;
}

BeamMesh::BeamMesh(std::vector<double> nodes) : x_(std::move(nodes)) { check("Mesh->Node Coordinates"); }

BeamMesh BeamMesh::uniform(double start, double end, int n) {
  std::vector<double> x(static_cast<size_t>(n) + 1);
  for (int i = 0; i <= n; ++i) x[i] = start + (end - start) * static_cast<double>(i) / n;
  x[n] = end;
  return BeamMesh(std::move(x));
}

BeamMesh::BeamMesh(const Teuchos::ParameterList& m) {
  const auto coords = m.get<Teuchos::Array<double>>("Node Coordinates");
  if (!coords.empty()) {
    x_.assign(coords.begin(), coords.end());
    check(parameterPath(m, "Node Coordinates"));
    return;
  }
  const int n = getIntInRange(m, "Number of Elements", 1, std::numeric_limits<int>::max() - 1);
  const double a = m.get<double>("Start"), b = m.get<double>("End");
  if (!std::isfinite(a)) requireInRange(m, "Start", a, -1e300, 1e300);
  requireInRange(m, "End", b, a, std::numeric_limits<double>::infinity());
  const double r = getPositive(m, "Grading");
  x_.resize(static_cast<size_t>(n) + 1);
  if (r == 1.0 || n == 1) {
    for (int i = 0; i <= n; ++i) x_[i] = a + (b - a) * static_cast<double>(i) / n;
  } else {
    // h_i = h_0 q^i with q^(n-1) = r and sum h_i = b - a.
    const double q = std::pow(r, 1.0 / (n - 1));
    const double h0 = (b - a) * (q - 1.0) / (std::pow(q, n) - 1.0);
    x_[0] = a;
    double h = h0;
    for (int i = 0; i < n; ++i, h *= q) x_[i + 1] = x_[i] + h;
  }
  x_[n] = b;
  check(parameterPath(m, n == 1 || r == 1.0 ? "Number of Elements" : "Grading"));
}

void BeamMesh::check(const std::string& path) const {
  if (x_.size() < 2) {
    std::ostringstream os;
    os << "\"" << path << "\" gives " << x_.size() << " node(s): a mesh needs at least 2 nodes";
    throw InputError(os.str());
  }
  for (size_t e = 0; e + 1 < x_.size(); ++e) {
    const double h = x_[e + 1] - x_[e];
    if (!(std::isfinite(x_[e]) && std::isfinite(x_[e + 1]) && h > 0.0)) {
      std::ostringstream os;
      os << "\"" << path << "\": element " << e << " between nodes " << e << " (x = " << x_[e]
         << ") and " << e + 1 << " (x = " << x_[e + 1] << ") has length " << h
         << "; element lengths must be > 0 (node coordinates strictly increasing)";
      throw InputError(os.str());
    }
  }
}

}  // namespace grainbridge::micropolar
