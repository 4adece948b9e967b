#pragma once
/// \file CoupledScenes.hpp
/// \brief Parameter lists of coupled scenes for the coupling tests: the seed's layout (Fig. 4:
/// 11 particles, 4 elements of two particle spacings) and its variants.

#include <functional>
#include <sstream>
#include <string>

#include <Teuchos_ParameterList.hpp>
#include <Thyra_VectorBase.hpp>

#include "ModelTesting.hpp"
#include "grainbridge/coupling/CoupledModelEvaluator.hpp"

namespace grainbridge::test {

/// What to build.
struct CoupledSceneSpec {
  std::string strategy = "Bridging Scale";  ///< or "Arlequin", "Interface"
  std::string enforcement = "Lagrange Multipliers";
  std::string law = "Linear";       ///< or "Hertz-Mindlin"
  std::string ramp = "Linear";      ///< Energy Partition ramp
  std::string calibration = "None";
  int particles = 11;
  int elements = 4;
  int elementSpacings = 2;          ///< element length in particle spacings
  int meshStartParticle = 4;        ///< the mesh starts at this particle (not for Interface)
  int ghostStartParticle = 6;       ///< b (Bridging Scale)
  double radius = 5.0e-4;
  double overlap = 0.0;             ///< Initial Overlap (Hertz needs > 0)
  double kn = 1.0e7, kt = 4.0e6, kb = 1.0;  ///< Linear bond stiffnesses
  double sectionRadius = 0.0;       ///< > 0: Circular section of this radius, else 1 mm x 1 mm
  double kappa = 1.16e9;            ///< micropolar Kappa (Mu = 1.16e10)
  std::string deConditions;         ///< extra XML inside DE Boundary Conditions
  std::string feConditions;         ///< extra XML inside FE Boundary Conditions
  /// The mirror image x -> -x (Coupling -> Continuum Side = Left): the chain from -(N-1) d to 0,
  /// the mesh and the regions negated; the conditions are the caller's (their indices and signs).
  bool mirrored = false;
};

/// The seed's layout made longer (the window refinement tests): 21 particles, 10 elements of 2
/// spacings from particle 14 on, ghosts from particle 16; \p mirrored as in the spec.
inline CoupledSceneSpec longBar(bool mirrored) {
  CoupledSceneSpec s;
  s.particles = 21;
  s.elements = 10;
  s.meshStartParticle = 14;
  s.ghostStartParticle = 16;
  s.mirrored = mirrored;
  return s;
}

/// Particle spacing of a spec.
inline double spacingOf(const CoupledSceneSpec& s) { return 2.0 * s.radius - s.overlap; }

/// The whole scene (Discrete Elements, Micropolar Continuum, Coupling) as a parameter list.
inline Teuchos::RCP<Teuchos::ParameterList> coupledScene(const CoupledSceneSpec& s) {
  const double d = spacingOf(s);
  const bool interface = s.strategy == "Interface";
  const int meshStartParticle = interface ? s.particles - 1 : s.meshStartParticle;
  const double x0 = meshStartParticle * d, x1 = x0 + s.elements * s.elementSpacings * d;
  double a = x0, b = s.ghostStartParticle * d, c = (s.particles - 1) * d;
  // The mirror image: every position negated (the chain's origin at -(N-1) d, the mesh from -x1).
  const double m = s.mirrored ? -1.0 : 1.0;
  const double origin = s.mirrored ? -((s.particles - 1) * d) : 0.0;
  const double meshStart = s.mirrored ? -x1 : x0, meshEnd = s.mirrored ? -x0 : x1;
  a *= m;
  b *= m;
  c *= m;
  std::ostringstream originXml;
  originXml.precision(17);
  if (s.mirrored) originXml << "<Parameter name=\"Origin\" type=\"double\" value=\"" << origin << "\"/>";
  std::ostringstream xml;
  xml.precision(17);
  xml << "<ParameterList name=\"grainbridge\">"
      << "<ParameterList name=\"Discrete Elements\">"
      << "<Parameter name=\"Number of Particles\" type=\"int\" value=\"" << s.particles << "\"/>"
      << originXml.str()
      << "<Parameter name=\"Radius\" type=\"double\" value=\"" << s.radius << "\"/>"
      << "<Parameter name=\"Density\" type=\"double\" value=\"2650.0\"/>"
      << "<Parameter name=\"Young's Modulus\" type=\"double\" value=\"2.9e10\"/>"
      << "<Parameter name=\"Poisson's Ratio\" type=\"double\" value=\"0.25\"/>"
      << "<ParameterList name=\"Bond\"><Parameter name=\"Law\" type=\"string\" value=\"" << s.law
      << "\"/><Parameter name=\"Initial Overlap\" type=\"double\" value=\"" << s.overlap << "\"/>"
      << "<Parameter name=\"Normal Stiffness\" type=\"double\" value=\"" << s.kn << "\"/>"
      << "<Parameter name=\"Tangential Stiffness\" type=\"double\" value=\"" << s.kt << "\"/>"
      << "<Parameter name=\"Bending Stiffness\" type=\"double\" value=\"" << s.kb << "\"/>"
      << "</ParameterList>"
      << "<ParameterList name=\"Boundary Conditions\">" << s.deConditions << "</ParameterList>"
      << "</ParameterList>"
      << "<ParameterList name=\"Micropolar Continuum\">"
      << "<Parameter name=\"Shear Formulation\" type=\"string\" value=\"Reduced Integration\"/>"
      << "<ParameterList name=\"Material\">"
      << "<Parameter name=\"Elastic Constants\" type=\"string\" value=\"Lame\"/>"
      << "<Parameter name=\"Lambda\" type=\"double\" value=\"1.16e10\"/>"
      << "<Parameter name=\"Mu\" type=\"double\" value=\"1.16e10\"/>"
      << "<Parameter name=\"Kappa\" type=\"double\" value=\"" << s.kappa << "\"/>"
      << "<Parameter name=\"Gamma\" type=\"double\" value=\"2900.0\"/>"
      << "<Parameter name=\"Density\" type=\"double\" value=\"2650.0\"/>"
      << "<Parameter name=\"Micro-Inertia\" type=\"double\" value=\"1.0e-7\"/>"
      << "</ParameterList>"
      << "<ParameterList name=\"Cross Section\">";
  if (s.sectionRadius > 0.0)
    xml << "<Parameter name=\"Shape\" type=\"string\" value=\"Circular\"/>"
        << "<Parameter name=\"Radius\" type=\"double\" value=\"" << s.sectionRadius << "\"/>";
  else
    xml << "<Parameter name=\"Shape\" type=\"string\" value=\"Rectangular\"/>"
        << "<Parameter name=\"Width\" type=\"double\" value=\"1.0e-3\"/>"
        << "<Parameter name=\"Height\" type=\"double\" value=\"1.0e-3\"/>";
  xml << "</ParameterList>"
      << "<ParameterList name=\"Mesh\">"
      << "<Parameter name=\"Start\" type=\"double\" value=\"" << meshStart << "\"/>"
      << "<Parameter name=\"End\" type=\"double\" value=\"" << meshEnd << "\"/>"
      << "<Parameter name=\"Number of Elements\" type=\"int\" value=\"" << s.elements << "\"/>"
      << "</ParameterList>"
      << "<ParameterList name=\"Boundary Conditions\">" << s.feConditions << "</ParameterList>"
      << "</ParameterList>"
      << "<ParameterList name=\"Coupling\">"
      << "<Parameter name=\"Strategy\" type=\"string\" value=\"" << s.strategy << "\"/>"
      << "<Parameter name=\"Continuum Calibration\" type=\"string\" value=\"" << s.calibration << "\"/>";
  if (s.mirrored) xml << "<Parameter name=\"Continuum Side\" type=\"string\" value=\"Left\"/>";
  if (s.strategy == "Bridging Scale")
    xml << "<ParameterList name=\"Regions\">"
        << "<Parameter name=\"Prescribed Overlap Start\" type=\"double\" value=\"" << a << "\"/>"
        << "<Parameter name=\"Ghost Overlap Start\" type=\"double\" value=\"" << b << "\"/>"
        << "<Parameter name=\"Ghost Overlap End\" type=\"double\" value=\"" << c << "\"/>"
        << "</ParameterList>";
  if (s.strategy == "Arlequin")
    xml << "<ParameterList name=\"Arlequin\">"
        << "<Parameter name=\"Overlap Start\" type=\"double\" value=\"" << a << "\"/>"
        << "<Parameter name=\"Overlap End\" type=\"double\" value=\"" << c << "\"/>"
        << "<Parameter name=\"Enforcement\" type=\"string\" value=\"" << s.enforcement << "\"/>"
        << "</ParameterList>";
  if (!interface)
    xml << "<ParameterList name=\"Energy Partition\"><Parameter name=\"Ramp\" type=\"string\" value=\""
        << s.ramp << "\"/></ParameterList>";
  xml << "</ParameterList></ParameterList>";
  return parseXml(xml.str());
}

/// A Displacement condition on all three dofs of one point (a clamp when no function).
inline std::string clamp(const std::string& key, int point) {
  std::ostringstream os;
  os << "<ParameterList name=\"Clamp " << point << "\"><Parameter name=\"Type\" type=\"string\" "
     << "value=\"Displacement\"/><Parameter name=\"" << key << "\" type=\"Array(int)\" value=\"{"
     << point << "}\"/><Parameter name=\"Components\" type=\"Array(string)\" value=\"{x, y, rotation}\"/>"
     << "</ParameterList>";
  return os.str();
}

/// A constant Force or Displacement on one component of one point.
inline std::string condition(const std::string& name, const std::string& type, const std::string& key,
                             int point, const std::string& component, double value) {
  std::ostringstream os;
  os.precision(17);
  os << "<ParameterList name=\"" << name << "\"><Parameter name=\"Type\" type=\"string\" value=\""
     << type << "\"/><Parameter name=\"" << key << "\" type=\"Array(int)\" value=\"{" << point
     << "}\"/><Parameter name=\"Components\" type=\"Array(string)\" value=\"{" << component
     << "}\"/><ParameterList name=\"Function\"><Parameter name=\"Type\" type=\"string\" "
     << "value=\"Constant\"/><Parameter name=\"Value\" type=\"double\" value=\"" << value
     << "\"/></ParameterList></ParameterList>";
  return os.str();
}

/// x of the coupled \p model whose every point has the axial displacement u(X) (other dofs 0): the
/// states the refinement tests make for a criterion's closed-form front.
inline RCP<Thyra::VectorBase<double>> axialState(const coupling::CoupledModelEvaluator& model,
                                                 const std::function<double(double)>& u) {
  const auto sample = [&](const MechanicsModelEvaluator& module) {
    auto v = rcp(new Vector(module.topology().ownedDofMap()));
    auto view = v->getLocalViewHost(Tpetra::Access::OverwriteAll);
    const auto& map = *module.topology().ownedDofMap();
    for (size_t i = 0; i < view.extent(0); ++i) {
      const GO dof = map.getGlobalElement(static_cast<LO>(i));
      double x[3] = {0, 0, 0};
      module.referencePosition(dof / 3, x);
      view(i, 0) = dof % 3 == 0 ? u(x[0]) : 0.0;
    }
    return v;
  };
  auto x = Thyra::createMember(model.get_x_space());
  model.restrictToUnknowns(*sample(model.particleModule()), *sample(model.continuumModule()), *x);
  return x;
}

}  // namespace grainbridge::test
