#pragma once
/// \file ChainFixtures.hpp
/// \brief Scene lists for DE chain tests.

#include <string>
#include <vector>

#include <Teuchos_Array.hpp>
#include <Teuchos_ParameterList.hpp>

namespace grainbridge::test {

/// A "Discrete Elements" list: n particles of radius R, quartz, with the given bond law.
/// Linear bonds get k_n = 1e6, k_t = 4e5, k_b = 0.05; Hertz bonds delta0 = 1e-3 R.
inline Teuchos::ParameterList chainList(int n, const std::string& law, double R = 5.0e-4) {
  Teuchos::ParameterList de("Discrete Elements");
  de.set("Number of Particles", n);
  de.set("Radius", R);
  de.set("Density", 2650.0);
  de.set("Young's Modulus", 2.9e10);
  de.set("Poisson's Ratio", 0.25);
  Teuchos::ParameterList& bond = de.sublist("Bond");
  bond.set("Law", law);
  if (law == "Linear") {
    bond.set("Initial Overlap", 0.0);
    bond.set("Normal Stiffness", 1.0e6);
    bond.set("Tangential Stiffness", 4.0e5);
    bond.set("Bending Stiffness", 0.05);
  } else {
    bond.set("Initial Overlap", 1.0e-3 * R);
  }
  de.sublist("Boundary Conditions");
  return de;
}

/// Adds a Displacement condition (held at 0 unless value/ramp given) on particles \p ids.
inline void prescribe(Teuchos::ParameterList& de, const std::string& name,
                      const std::vector<int>& ids, const std::vector<std::string>& comps,
                      double value = 0.0) {
  Teuchos::ParameterList& c = de.sublist("Boundary Conditions").sublist(name);
  c.set("Type", "Displacement");
  c.set("Particles", Teuchos::Array<int>(ids.begin(), ids.end()));
  c.set("Components", Teuchos::Array<std::string>(comps.begin(), comps.end()));
  if (value != 0.0) {
    c.sublist("Function").set("Type", "Ramp");
    c.sublist("Function").set("Value", value);
    c.sublist("Function").set("Ramp Time", 1.0);
  }
}

/// Adds a Force condition ramped from 0 at t = 0 to \p value at t = 1.
inline void load(Teuchos::ParameterList& de, const std::string& name, const std::vector<int>& ids,
                 const std::string& comp, double value) {
  Teuchos::ParameterList& c = de.sublist("Boundary Conditions").sublist(name);
  c.set("Type", "Force");
  c.set("Particles", Teuchos::Array<int>(ids.begin(), ids.end()));
  c.set("Components", Teuchos::Array<std::string>(1, comp));
  c.sublist("Function").set("Type", "Ramp");
  c.sublist("Function").set("Value", value);
  c.sublist("Function").set("Ramp Time", 1.0);
}

}  // namespace grainbridge::test
