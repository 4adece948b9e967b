#include "grainbridge/micropolar/BeamCrossSection.hpp"

#include <cmath>
#include <sstream>

#include <Teuchos_StandardParameterEntryValidators.hpp>

#include "grainbridge/core/Errors.hpp"
#include "grainbridge/core/Types.hpp"
#include "grainbridge/core/ParameterChecks.hpp"

namespace grainbridge::micropolar {
namespace {


/// A size must be given (> 0) for the chosen shape; 0 is the "not given" default.
double requireSize(const std::string& path, double v, const std::string& shape) {
  if (std::isfinite(v) && v > 0.0) return v;
  std::ostringstream os;
  os << "parameter \"" << path << "\" = " << v << " is out of range: a " << shape
     << " cross-section needs it, allowed (0, inf)";
  throw InputError(os.str());
}

}  // namespace

Teuchos::RCP<const Teuchos::ParameterList> BeamCrossSection::getValidParameters() {
  auto valid = Teuchos::rcp(new Teuchos::ParameterList("Cross Section"));
  Teuchos::setStringToIntegralParameter<int>(
      "Shape", "Rectangular", "Circular (Radius) or Rectangular (Width, Height)",
      Teuchos::tuple<std::string>("Circular", "Rectangular"), valid.get());
  valid->set("Radius", 0.0, "Circular: radius R in m (required, > 0)");
  valid->set("Width", 0.0, "Rectangular: width b in m along x3 (required, > 0)");
  valid->set("Height", 0.0, "Rectangular: height h in m along x2, the bending direction (required, > 0)");
  return valid;
}

BeamCrossSection BeamCrossSection::circular(double radius) {
  const double R = requireSize("Cross Section->Radius", radius, "Circular");
  return BeamCrossSection(Shape::Circular, kPi * R * R, 0.25 * kPi * R * R * R * R, 2.0 * R);
}

BeamCrossSection BeamCrossSection::rectangular(double width, double height) {
  const double b = requireSize("Cross Section->Width", width, "Rectangular");
  const double h = requireSize("Cross Section->Height", height, "Rectangular");
  return BeamCrossSection(Shape::Rectangular, b * h, b * h * h * h / 12.0, h);
}

BeamCrossSection::BeamCrossSection(const Teuchos::ParameterList& s) {
  if (s.get<std::string>("Shape") == "Circular") {
    const double R = requireSize(parameterPath(s, "Radius"), s.get<double>("Radius"), "Circular");
    *this = circular(R);
  } else {
    const double b = requireSize(parameterPath(s, "Width"), s.get<double>("Width"), "Rectangular");
    const double h = requireSize(parameterPath(s, "Height"), s.get<double>("Height"), "Rectangular");
    *this = rectangular(b, h);
  }
}

}  // namespace grainbridge::micropolar
