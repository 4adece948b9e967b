// The module registry and the PhysicsModule interface: the registered names, the refusal of an
// unknown one, modules built by the registry against the concrete classes and closed forms, the
// point description the outputs read, and the coupled model built from handed modules against
// the one that builds its own.
#include <gtest/gtest.h>

#include <cmath>

#include <Tpetra_Core.hpp>

#include "CoupledScenes.hpp"
#include "InputErrorOf.hpp"
#include "ModelTesting.hpp"
#include "grainbridge/core/ModuleRegistry.hpp"
#include "grainbridge/coupling/CoupledModelEvaluator.hpp"
#include "grainbridge/dem/ParticleChainModel.hpp"
#include "grainbridge/io/PointSet.hpp"
#include "grainbridge/micropolar/MicropolarBeamModel.hpp"

using namespace grainbridge;
using namespace grainbridge::test;
using coupling::CoupledModelEvaluator;

namespace {


RCP<const Comm> comm() { return Tpetra::getDefaultComm(); }

/// The seed's layout (11 particles of radius 0.5 mm, 4 elements from particle 4), with a load on
/// the last particle and a clamped first node so that both modules have roles and forces.
CoupledSceneSpec spec() {
  CoupledSceneSpec s;
  s.deConditions =
      "<ParameterList name=\"Clamp\"><Parameter name=\"Particles\" type=\"Array(int)\" value=\"{0}\"/>"
      "<Parameter name=\"Components\" type=\"Array(string)\" value=\"{x, y, rotation}\"/></ParameterList>";
  return s;
}

/// f and W of \p model at a small deterministic state (x'' too, so the mass enters).
struct Evaluation {
  std::vector<double> f, W;
};

Evaluation evaluate(const Thyra::ModelEvaluator<double>& model) {
  State s;
  const auto n = model.get_x_space()->dim();
  for (Thyra::Ordinal i = 0; i < n; ++i) {
    const double r = std::sin(1.3 * static_cast<double>(i) + 0.2);
    s.x.push_back(i % 3 == 2 ? 1e-5 * r : 1e-8 * r);
    s.xDotDot.push_back(0.1 * r);
  }
  return {residual(model, s), denseW(model, s, 1.0, 2.5e9)};
}

TEST(ModuleRegistry, KnowsEveryModuleByItsSceneSublist) {
  const ModuleRegistry& r = moduleRegistry();
  EXPECT_EQ(r.kind(), "module");
  EXPECT_EQ(r.names(), (std::vector<std::string>{"Discrete Elements", "Micropolar Continuum"}));
  EXPECT_EQ(r.names().front(), CoupledModelEvaluator::particleModuleName());
  EXPECT_EQ(r.names().back(), CoupledModelEvaluator::continuumModuleName());
  // The docs list each module's own parameters and one condition of its Boundary Conditions.
  const auto de = r.at("Discrete Elements", "test").validParameters();
  EXPECT_TRUE(de->isParameter("Number of Particles"));
  EXPECT_TRUE(de->sublist("Boundary Conditions").sublist("<any name>").isParameter("Particles"));
  const auto fe = r.at("Micropolar Continuum", "test").validParameters();
  EXPECT_TRUE(fe->isParameter("Shear Formulation"));
  EXPECT_TRUE(fe->sublist("Boundary Conditions").sublist("<any name>").isParameter("Nodes"));
}

TEST(ModuleRegistry, UnknownNameIsAnInputErrorNamingTheParameterAndTheKnownModules) {
  Teuchos::ParameterList list;
  const std::string message = inputErrorOf(
      [&] { moduleRegistry().create("Granular Gas", "grainbridge->Granular Gas", list, comm()); });
  EXPECT_NE(message.find("\"grainbridge->Granular Gas\" = \"Granular Gas\" is not a known module"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("\"Discrete Elements\" \"Micropolar Continuum\""), std::string::npos) << message;
}

TEST(ModuleRegistry, FactoryValidatesTheSublist) {
  auto scene = coupledScene(spec());
  Teuchos::ParameterList& de = scene->sublist("Discrete Elements");
  de.set("Number of Particles", 0);
  const std::string message =
      inputErrorOf([&] { moduleRegistry().create("Discrete Elements", "Discrete Elements", de, comm()); });
  EXPECT_NE(message.find("Number of Particles"), std::string::npos) << message;
}

TEST(ModuleRegistry, ParticleChainFromTheRegistryIsTheConcreteModel) {
  auto scene = coupledScene(spec());
  Teuchos::ParameterList copy(scene->sublist("Discrete Elements"));
  const RCP<PhysicsModule> module =
      moduleRegistry().create("Discrete Elements", "Discrete Elements", scene->sublist("Discrete Elements"), comm());
  const dem::ParticleChainModel concrete(copy, comm());
  const dem::ParticleChain& chain = concrete.chain();

  EXPECT_EQ(module->moduleName(), concrete.moduleName());
  ASSERT_EQ(module->numPoints(), 11);
  EXPECT_EQ(module->spatialDimension(), 1);
  EXPECT_EQ(module->dofsPerPoint(), 3);
  EXPECT_EQ(module->dofSplit().numGlobalFree(), concrete.dofSplit().numGlobalFree());
  EXPECT_EQ(module->dofSplit().numGlobalFree(), 30u);  // particle 0 clamped
  // Closed forms: spheres of radius R and density rho, m = 4/3 pi R^3 rho, I = 2/5 m R^2,
  // glued at spacing 2R (no overlap).
  const double R = 5.0e-4, m = 4.0 / 3.0 * kPi * R * R * R * 2650.0;
  for (long long p = 0; p < module->numPoints(); ++p) {
    double x = -1.0, mass[3] = {0, 0, 0};
    module->referencePosition(p, &x);
    module->pointMass(p, mass);
    EXPECT_EQ(x, chain.position(p));
    EXPECT_NEAR(x, 2.0 * R * static_cast<double>(p), 1e-15);
    EXPECT_EQ(mass[0], chain.mass(p));
    EXPECT_EQ(mass[1], chain.mass(p));
    EXPECT_EQ(mass[2], chain.rotationalInertia(p));
    EXPECT_NEAR(mass[0], m, 1e-14 * m);
    EXPECT_NEAR(mass[2], 0.4 * m * R * R, 1e-14 * m * R * R);
  }
  const std::vector<std::string> roles = module->pointRoles();
  ASSERT_EQ(roles.size(), 11u);
  EXPECT_EQ(roles[0], "prescribed");
  for (size_t p = 1; p < roles.size(); ++p) EXPECT_EQ(roles[p], "free");

  const PointDescription& points = module->points();
  EXPECT_EQ(points.setName, "particles");
  EXPECT_EQ(points.displacementNames, (std::vector<std::string>{"qx", "qy", "omega"}));
  EXPECT_EQ(points.forceNames, (std::vector<std::string>{"fx", "fy", "moment"}));
  EXPECT_EQ(points.cells, PointDescription::Cells::Vertices);
  ASSERT_EQ(points.radii.size(), 11u);
  for (long long p = 0; p < 11; ++p) EXPECT_EQ(points.radii[static_cast<size_t>(p)], chain.radius(p));

  // Residual and W: the same model, to the bit.
  const Evaluation a = evaluate(*module), b = evaluate(concrete);
  EXPECT_EQ(a.f, b.f);
  EXPECT_EQ(a.W, b.W);
}

TEST(ModuleRegistry, MicropolarBeamFromTheRegistryIsTheConcreteModel) {
  auto scene = coupledScene(spec());
  Teuchos::ParameterList copy(scene->sublist("Micropolar Continuum")), lumped(copy);
  lumped.set("Mass", std::string("Lumped"));
  const RCP<PhysicsModule> module = moduleRegistry().create(
      "Micropolar Continuum", "Micropolar Continuum", scene->sublist("Micropolar Continuum"), comm());
  const micropolar::MicropolarBeamModel concrete(copy, comm()), lumpedModel(lumped, comm());

  EXPECT_EQ(module->moduleName(), concrete.moduleName());
  ASSERT_EQ(module->numPoints(), 5);
  EXPECT_EQ(module->dofsPerPoint(), 3);
  // Consistent mass (the default): per point the row sums of each component, which are the
  // element's row-sum lumping; together rho A L per translation (closed form, A = 1 mm^2,
  // L = 8 particle spacings = 8 mm).
  const double rhoAL = 2650.0 * 1.0e-6 * 8.0e-3;
  double total[3] = {0, 0, 0};
  for (long long a = 0; a < module->numPoints(); ++a) {
    double x = -1.0, mass[3] = {0, 0, 0}, lumpedMass[3] = {0, 0, 0};
    module->referencePosition(a, &x);
    EXPECT_EQ(x, concrete.mesh().node(a));
    module->pointMass(a, mass);
    lumpedModel.pointMass(a, lumpedMass);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(mass[k], lumpedMass[k], 1e-15 * std::abs(lumpedMass[k])) << "node " << a << " component " << k;
      total[k] += mass[k];
    }
  }
  EXPECT_NEAR(total[0], rhoAL, 1e-14 * rhoAL);
  EXPECT_NEAR(total[1], rhoAL, 1e-14 * rhoAL);

  const PointDescription& points = module->points();
  EXPECT_EQ(points.setName, "nodes");
  EXPECT_EQ(points.displacementNames, (std::vector<std::string>{"u", "v", "theta"}));
  EXPECT_EQ(points.forceNames, (std::vector<std::string>{"fu", "fv", "ftheta"}));
  EXPECT_EQ(points.cells, PointDescription::Cells::Lines);
  EXPECT_TRUE(points.radii.empty());

  const Evaluation a = evaluate(*module), b = evaluate(concrete);
  EXPECT_EQ(a.f, b.f);
  EXPECT_EQ(a.W, b.W);
}

TEST(ModuleRegistry, OutputsReadThePointsFromTheInterface) {
  // The coupled model's modules (weighted kernels) describe their points like the plain ones.
  auto scene = coupledScene(spec());
  const CoupledModelEvaluator model(scene->sublist("Discrete Elements"), scene->sublist("Micropolar Continuum"),
                                    scene->sublist("Coupling"), comm());
  const io::PointSet particles = io::PointSet::of(model.particleModule(), model.particleRoles());
  EXPECT_EQ(particles.name, "particles");
  EXPECT_EQ(particles.cells, io::PointSet::Cells::Vertices);
  ASSERT_EQ(particles.radii.size(), 11u);
  EXPECT_EQ(particles.radii[3], 5.0e-4);
  EXPECT_NEAR(particles.x0[10], 10.0e-3, 1e-17);  // ten spacings summed: round-off of 1e-3
  EXPECT_EQ(particles.roles[10], "ghost");
  const io::PointSet nodes = io::PointSet::of(model.continuumModule(), model.nodeRoles());
  EXPECT_EQ(nodes.name, "nodes");
  EXPECT_EQ(nodes.cells, io::PointSet::Cells::Lines);
  EXPECT_TRUE(nodes.radii.empty());
  ASSERT_EQ(nodes.x0.size(), 5u);
  EXPECT_NEAR(nodes.x0[0], 4.0e-3, 1e-18);
}

/// The coupled model handed two concrete modules equals the one built from the scene's lists
/// (through the registry), to the bit, for every strategy.
TEST(ModuleRegistry, CoupledModelOfHandedModulesEqualsTheRegistryBuiltOne) {
  for (const char* strategy : {"Bridging Scale", "Arlequin", "Interface"}) {
    SCOPED_TRACE(strategy);
    CoupledSceneSpec s = spec();
    s.strategy = strategy;
    auto scene = coupledScene(s);
    Teuchos::ParameterList de(scene->sublist("Discrete Elements")), fe(scene->sublist("Micropolar Continuum")),
        couplingCopy(scene->sublist("Coupling"));
    const CoupledModelEvaluator fromLists(scene->sublist("Discrete Elements"), scene->sublist("Micropolar Continuum"),
                                          scene->sublist("Coupling"), comm());
    CoupledModelEvaluator::Modules handed;
    handed.particles = rcp(new dem::ParticleChainModel(de, comm()));
    handed.continuum = rcp(new micropolar::MicropolarBeamModel(fe, comm()));
    const CoupledModelEvaluator fromModules(handed, couplingCopy);
    ASSERT_EQ(fromLists.get_x_space()->dim(), fromModules.get_x_space()->dim());
    const Evaluation a = evaluate(fromLists), b = evaluate(fromModules);
    EXPECT_EQ(a.f, b.f);
    EXPECT_EQ(a.W, b.W);
    EXPECT_GT(*std::max_element(a.f.begin(), a.f.end()), 0.0);  // a state that does something
  }
}

TEST(ModuleRegistry, CouplingRefusesAModuleOfAnotherDimension) {
  // A module whose points have two coordinates: the coupling strategies place points on a line.
  auto scene = coupledScene(spec());
  Teuchos::ParameterList de(scene->sublist("Discrete Elements"));
  const dem::ParticleChainModel chain(de, comm());
  PointDescription planar = chain.points();
  planar.spatialDimension = 2;
  CoupledModelEvaluator::Modules handed;
  handed.particles = rcp(new MechanicsModelEvaluator(chain.topologyPointer(), chain.kernelPointer(), chain.conditions(),
                                                     "planar packing", planar));
  handed.continuum = moduleRegistry().create("Micropolar Continuum", "Micropolar Continuum",
                                             scene->sublist("Micropolar Continuum"), comm());
  const std::string message = inputErrorOf([&] { CoupledModelEvaluator(handed, scene->sublist("Coupling")); });
  EXPECT_NE(message.find("planar packing has 2 coordinates"), std::string::npos) << message;
}

}  // namespace
