#include "grainbridge/core/ParameterChecks.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include <Teuchos_Exceptions.hpp>

#include "grainbridge/core/Errors.hpp"

namespace grainbridge {

void validateAndSetDefaults(Teuchos::ParameterList& list, const Teuchos::ParameterList& valid) {
  try {
    list.validateParametersAndSetDefaults(valid);
  } catch (const Teuchos::Exceptions::InvalidParameter& e) {
    std::ostringstream os;
    os << "invalid scene parameter in \"" << list.name() << "\":\n" << e.what();
    throw InputError(os.str());
  } catch (const std::exception& e) {
    std::ostringstream os;
    os << "invalid scene parameter in \"" << list.name() << "\": " << e.what();
    throw InputError(os.str());
  }
}

std::string parameterPath(const Teuchos::ParameterList& list, const std::string& name) {
  return list.name() + "->" + name;
}

void requireInRange(const Teuchos::ParameterList& list, const std::string& name, double value,
                    double lo, double hi, bool closedBelow) {
  const bool below = closedBelow ? !(value >= lo) : !(value > lo);
  if (below || !(value <= hi) || !std::isfinite(value)) {
    std::ostringstream os;
    os << "parameter \"" << parameterPath(list, name) << "\" = " << value
       << " is out of range: allowed " << (closedBelow ? "[" : "(") << lo << ", " << hi
       << (std::isinf(hi) ? ")" : "]");
    throw InputError(os.str());
  }
}

double getPositive(const Teuchos::ParameterList& list, const std::string& name) {
  const double v = list.get<double>(name);
  requireInRange(list, name, v, 0.0, std::numeric_limits<double>::infinity());
  return v;
}

double getNonNegative(const Teuchos::ParameterList& list, const std::string& name) {
  const double v = list.get<double>(name);
  requireInRange(list, name, v, 0.0, std::numeric_limits<double>::infinity(), true);
  return v;
}

int getIntInRange(const Teuchos::ParameterList& list, const std::string& name, int lo, int hi) {
  const int v = list.get<int>(name);
  if (v < lo || v > hi) {
    std::ostringstream os;
    os << "parameter \"" << parameterPath(list, name) << "\" = " << v
       << " is out of range: allowed [" << lo << ", " << hi << "]";
    throw InputError(os.str());
  }
  return v;
}

}  // namespace grainbridge
