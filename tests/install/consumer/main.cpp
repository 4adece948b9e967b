// A small DE chain built through an installed grainbridge (find_package(grainbridge),
// grainbridge::dem): N glued Hertz-Mindlin quartz spheres with particle 0 clamped in x, y and
// rotation. Evaluates the residual at the nominal state (the reference configuration, at rest,
// no load) and prints the number of free dofs; exit 0 if it is 3 (N - 1) and the residual is
// zero, 1 otherwise.
#include <cmath>
#include <iostream>

#include <Teuchos_Array.hpp>
#include <Teuchos_ParameterList.hpp>
#include <Thyra_VectorBase.hpp>
#include <Thyra_VectorStdOps.hpp>
#include <Tpetra_Core.hpp>

#include "grainbridge/dem/ParticleChainModel.hpp"

int main(int argc, char** argv) {
  Tpetra::ScopeGuard mpi(&argc, &argv);
  const auto comm = Tpetra::getDefaultComm();
  const int n = 8;

  Teuchos::ParameterList de("Discrete Elements");
  de.set("Number of Particles", n);
  de.set("Radius", 5.0e-4);
  de.set("Density", 2650.0);
  de.set("Young's Modulus", 2.9e10);
  de.set("Poisson's Ratio", 0.25);
  de.sublist("Bond").set("Law", "Hertz-Mindlin");
  de.sublist("Bond").set("Initial Overlap", 5.0e-7);
  Teuchos::ParameterList& clamp = de.sublist("Boundary Conditions").sublist("Clamp particle 0");
  clamp.set("Type", "Displacement");
  clamp.set("Particles", Teuchos::Array<int>(1, 0));
  Teuchos::Array<std::string> components;
  for (const char* c : {"x", "y", "rotation"}) components.push_back(c);
  clamp.set("Components", components);

  grainbridge::dem::ParticleChainModel model(de, comm);

  auto in = model.getNominalValues();
  auto f = Thyra::createMember(model.get_f_space());
  auto out = model.createOutArgs();
  out.set_f(f);
  model.evalModel(in, out);
  const double residual = Thyra::norm_2(*f);

  const auto freeDofs = model.get_x_space()->dim();
  const auto expected = static_cast<decltype(freeDofs)>(grainbridge::kDofsPerPoint * (n - 1));
  const bool ok = freeDofs == expected && std::isfinite(residual) && residual == 0.0;
  if (comm->getRank() == 0) {
    std::cout << "grainbridge_consumer: " << n << " particles, " << freeDofs << " free dofs (expected "
              << expected << "), |f(nominal)| = " << residual << (ok ? ": ok" : ": WRONG") << "\n";
  }
  return ok ? 0 : 1;
}
