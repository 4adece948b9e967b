#pragma once
/// \file ParameterChecks.hpp
/// \brief Validation of scene parameter lists with messages that name the parameter path.

#include <string>

#include <Teuchos_ParameterList.hpp>

namespace grainbridge {

/// Validates \p list against \p valid (recursively), fills in defaults, and turns any Teuchos
/// validation exception into an InputError whose message names the sublist path.
void validateAndSetDefaults(Teuchos::ParameterList& list, const Teuchos::ParameterList& valid);

/// The full name "a->b->c" of parameter \p name in \p list, for messages.
std::string parameterPath(const Teuchos::ParameterList& list, const std::string& name);

/// Throws InputError unless lo < value (or lo <= value when \p closedBelow) and value <= hi.
void requireInRange(const Teuchos::ParameterList& list, const std::string& name, double value,
                    double lo, double hi, bool closedBelow = false);

/// Reads the double parameter \p name and requires it to be strictly positive and finite.
double getPositive(const Teuchos::ParameterList& list, const std::string& name);
/// getPositive() of a parameter the scene must give (a threshold has no value that fits every
/// scene): InputError naming it if its value is the validator's default, filled in, not given.
double getGivenPositive(const Teuchos::ParameterList& list, const std::string& name);

/// Reads the double parameter \p name and requires it to be finite and >= 0.
double getNonNegative(const Teuchos::ParameterList& list, const std::string& name);

/// Reads the double parameter \p name and requires it to be finite.
double getFinite(const Teuchos::ParameterList& list, const std::string& name);

/// Reads the int parameter \p name and requires lo <= value <= hi.
int getIntInRange(const Teuchos::ParameterList& list, const std::string& name, int lo, int hi);

}  // namespace grainbridge
