#include "grainbridge/core/ParameterChecks.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <vector>
#include <limits>
#include <sstream>

#include <Teuchos_Exceptions.hpp>

#include "grainbridge/core/Errors.hpp"
#include "grainbridge/core/UsedParameters.hpp"

namespace grainbridge {

namespace {

/// Levenshtein distance, case-insensitive.
size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (same ? 0 : 1)});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

/// Throws InputError for the first entry of \p list (recursively, where \p valid describes the
/// sublist) that \p valid does not know, suggesting the closest valid name.
void rejectUnknownNames(const Teuchos::ParameterList& list, const Teuchos::ParameterList& valid) {
  for (auto it = list.begin(); it != list.end(); ++it) {
    const std::string& name = list.name(it);
    if (!valid.isParameter(name)) {
      std::string best;
      size_t bestDistance = std::string::npos;
      std::vector<std::string> names;
      for (auto v = valid.begin(); v != valid.end(); ++v) {
        names.push_back(valid.name(v));
        const size_t d = editDistance(name, valid.name(v));
        if (d < bestDistance) bestDistance = d, best = valid.name(v);
      }
      std::ostringstream os;
      os << "unknown parameter \"" << parameterPath(list, name) << "\"";
      if (!best.empty() && bestDistance <= std::max<size_t>(2, name.size() / 3))
        os << ": did you mean \"" << best << "\"?";
      os << "\nvalid entries of \"" << list.name() << "\":";
      for (const auto& n : names) os << " \"" << n << "\"";
      throw InputError(os.str());
    }
    if (list.isSublist(name) && valid.isSublist(name) && valid.sublist(name).numParams() > 0)
      rejectUnknownNames(list.sublist(name), valid.sublist(name));
  }
}

}  // namespace

void validateAndSetDefaults(Teuchos::ParameterList& list, const Teuchos::ParameterList& valid) {
  rejectUnknownNames(list, valid);
  try {
    keepUsedFlags(list, [&] { list.validateParametersAndSetDefaults(valid); });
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

double getGivenPositive(const Teuchos::ParameterList& list, const std::string& name) {
  if (list.getEntry(name).isDefault())
    throw InputError("parameter \"" + parameterPath(list, name) + "\" is not given: it has no default, give a value > 0");
  return getPositive(list, name);
}

double getNonNegative(const Teuchos::ParameterList& list, const std::string& name) {
  const double v = list.get<double>(name);
  requireInRange(list, name, v, 0.0, std::numeric_limits<double>::infinity(), true);
  return v;
}

double getFinite(const Teuchos::ParameterList& list, const std::string& name) {
  const double v = list.get<double>(name);
  if (!std::isfinite(v)) {
    std::ostringstream os;
    os << "parameter \"" << parameterPath(list, name) << "\" = " << v << " is out of range: allowed finite values";
    throw InputError(os.str());
  }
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
