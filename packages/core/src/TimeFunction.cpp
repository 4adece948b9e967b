#include "grainbridge/core/TimeFunction.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include <Teuchos_Array.hpp>

#include <Teuchos_StandardParameterEntryValidators.hpp>

#include "grainbridge/core/Errors.hpp"
#include "grainbridge/core/ParameterChecks.hpp"
#include "grainbridge/core/Types.hpp"

namespace grainbridge {
namespace {


class ConstantFunction final : public TimeFunction {
 public:
  explicit ConstantFunction(double v) : v_(v) {}
  double value(double) const override { return v_; }
  double rate(double) const override { return 0.0; }
  double acceleration(double) const override { return 0.0; }

 private:
  double v_;
};

class RampFunction final : public TimeFunction {
 public:
  RampFunction(double v, double tr) : v_(v), tr_(tr) {}
  double value(double t) const override { return t <= 0 ? 0.0 : v_ * std::min(t / tr_, 1.0); }
  double rate(double t) const override { return (t >= 0 && t < tr_) ? v_ / tr_ : 0.0; }
  double acceleration(double) const override { return 0.0; }

 private:
  double v_, tr_;
};

class SmoothRampFunction final : public TimeFunction {
 public:
  SmoothRampFunction(double v, double tr) : v_(v), tr_(tr) {}
  double value(double t) const override {
    const double s = clamp(t);
    return v_ * s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
  }
  double rate(double t) const override {
    const double s = clamp(t);
    return v_ / tr_ * 30.0 * s * s * (1.0 - s) * (1.0 - s);
  }
  double acceleration(double t) const override {
    const double s = clamp(t);
    return v_ / (tr_ * tr_) * 60.0 * s * (1.0 - s) * (1.0 - 2.0 * s);
  }

 private:
  double clamp(double t) const { return std::min(std::max(t / tr_, 0.0), 1.0); }
  double v_, tr_;
};

class SineFunction final : public TimeFunction {
 public:
  SineFunction(double v, double f, double phase) : v_(v), w_(2.0 * kPi * f), phase_(phase) {}
  double value(double t) const override { return v_ * std::sin(w_ * t + phase_); }
  double rate(double t) const override { return v_ * w_ * std::cos(w_ * t + phase_); }
  double acceleration(double t) const override { return -v_ * w_ * w_ * std::sin(w_ * t + phase_); }

 private:
  double v_, w_, phase_;
};

class HalfSinePulse final : public TimeFunction {
 public:
  HalfSinePulse(double v, double duration) : v_(v), w_(kPi / duration), d_(duration) {}
  double value(double t) const override { return inside(t) ? v_ * std::sin(w_ * t) : 0.0; }
  double rate(double t) const override { return inside(t) ? v_ * w_ * std::cos(w_ * t) : 0.0; }
  double acceleration(double t) const override {
    return inside(t) ? -v_ * w_ * w_ * std::sin(w_ * t) : 0.0;
  }

 private:
  bool inside(double t) const { return t >= 0.0 && t < d_; }
  double v_, w_, d_;
};

/// Piecewise-linear interpolation of (t_i, g_i), held constant before t_0 and after t_n: the
/// load history of a measured or hand-made table. Its acceleration is zero (the kinks are not
/// resolved as impulses).
class TableFunction final : public TimeFunction {
 public:
  TableFunction(std::vector<double> t, std::vector<double> g) : t_(std::move(t)), g_(std::move(g)) {}
  double value(double t) const override {
    if (t <= t_.front()) return g_.front();
    if (t >= t_.back()) return g_.back();
    const size_t i = segment(t);
    const double s = (t - t_[i]) / (t_[i + 1] - t_[i]);
    return (1.0 - s) * g_[i] + s * g_[i + 1];
  }
  double rate(double t) const override {
    if (t < t_.front() || t >= t_.back()) return 0.0;
    const size_t i = segment(t);
    return (g_[i + 1] - g_[i]) / (t_[i + 1] - t_[i]);
  }
  double acceleration(double) const override { return 0.0; }

 private:
  /// i with t_i <= t < t_{i+1}, for t_0 <= t < t_n.
  size_t segment(double t) const {
    return static_cast<size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
  }
  std::vector<double> t_, g_;
};

/// The Times and Values of a Table function, checked: as many of each (>= 1), finite, the times
/// strictly increasing (InputError naming the parameter and the rule).
std::shared_ptr<const TimeFunction> makeTable(const Teuchos::ParameterList& pl) {
  const auto times = pl.get<Teuchos::Array<double>>("Times");
  const auto values = pl.get<Teuchos::Array<double>>("Values");
  if (times.empty())
    throw InputError("parameter \"" + parameterPath(pl, "Times") +
                     "\" is empty: a Table needs at least one (time, value) point");
  if (values.size() != times.size())
    throw InputError("parameters \"" + parameterPath(pl, "Times") + "\" and \"" + parameterPath(pl, "Values") +
                     "\" have " + std::to_string(times.size()) + " and " + std::to_string(values.size()) +
                     " entries: a Table needs one value per time");
  for (Teuchos::Array<double>::size_type i = 0; i < times.size(); ++i) {
    if (!std::isfinite(times[i]) || !std::isfinite(values[i]))
      throw InputError("parameter \"" + parameterPath(pl, std::isfinite(times[i]) ? "Values" : "Times") +
                       "\" entry " + std::to_string(i) + " is not finite");
    if (i > 0 && !(times[i] > times[i - 1]))
      throw InputError("parameter \"" + parameterPath(pl, "Times") + "\" is not strictly increasing: entry " +
                       std::to_string(i) + " (" + std::to_string(times[i]) + ") <= entry " +
                       std::to_string(i - 1) + " (" + std::to_string(times[i - 1]) + ")");
  }
  return std::make_shared<TableFunction>(std::vector<double>(times.begin(), times.end()),
                                         std::vector<double>(values.begin(), values.end()));
}

}  // namespace

Teuchos::RCP<const Teuchos::ParameterList> TimeFunction::getValidParameters() {
  static Teuchos::RCP<Teuchos::ParameterList> valid;
  if (valid.is_null()) {
    valid = Teuchos::rcp(new Teuchos::ParameterList("Function"));
    Teuchos::setStringToIntegralParameter<int>(
        "Type", "Constant", "Shape of g(t)",
        Teuchos::tuple<std::string>("Constant", "Ramp", "Smooth Ramp", "Sine", "Half Sine Pulse", "Table"),
        valid.get());
    valid->set("Value", 0.0, "Amplitude (final value of a ramp), in the dof's units");
    valid->set("Ramp Time", 1.0, "Ramp duration (> 0) for Ramp and Smooth Ramp");
    valid->set("Frequency", 1.0, "Frequency in Hz (> 0) for Sine");
    valid->set("Phase", 0.0, "Phase in radians for Sine");
    valid->set("Duration", 1.0, "Pulse duration (> 0) for Half Sine Pulse");
    valid->set("Times", Teuchos::Array<double>(),
               "Table: times t_i, strictly increasing (g is held at its first value before t_0 and "
               "at its last after t_n)");
    valid->set("Values", Teuchos::Array<double>(),
               "Table: g(t_i), one per time, linearly interpolated between them (Value is not used)");
  }
  return valid;
}

std::shared_ptr<const TimeFunction> TimeFunction::create(Teuchos::ParameterList& pl) {
  validateAndSetDefaults(pl, *getValidParameters());
  const std::string type = pl.get<std::string>("Type");
  const double v = pl.get<double>("Value");
  requireInRange(pl, "Value", v, -std::numeric_limits<double>::max(),
                 std::numeric_limits<double>::max(), true);
  if (type == "Constant") return std::make_shared<ConstantFunction>(v);
  if (type == "Ramp") return std::make_shared<RampFunction>(v, getPositive(pl, "Ramp Time"));
  if (type == "Smooth Ramp")
    return std::make_shared<SmoothRampFunction>(v, getPositive(pl, "Ramp Time"));
  if (type == "Sine")
    return std::make_shared<SineFunction>(v, getPositive(pl, "Frequency"), pl.get<double>("Phase"));
  if (type == "Half Sine Pulse")
    return std::make_shared<HalfSinePulse>(v, getPositive(pl, "Duration"));
  if (type == "Table") return makeTable(pl);
  throw InputError("unknown function type \"" + type + "\" in " + pl.name());
}

}  // namespace grainbridge
