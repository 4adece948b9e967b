#include "WindowAdaptation.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <utility>

namespace grainbridge::app {

WindowAdaptation::WindowAdaptation(std::unique_ptr<coupling::AdaptiveWindow> window,
                                   Teuchos::RCP<coupling::CoupledModelEvaluator> model,
                                   Teuchos::RCP<io::CoupledOutputObserver> observer, const std::string& directory,
                                   std::ostream* console)
    : window_(std::move(window)),
      model_(std::move(model)),
      observer_(std::move(observer)),
      table_(directory, model_->particleModule().topology().comm()),
      console_(console) {
  observer_->setWindowMoves(true);
}

void WindowAdaptation::install(solvers::PiroStyleSolver& solver) {
  solver.setLayoutChange([this](const solvers::SolutionState& s) { return change(s); });
}

std::optional<solvers::LayoutChange> WindowAdaptation::change(const solvers::SolutionState& s) {
  auto growth = window_->plan(*model_, s.step, *s.x, *s.v, s.t);
  if (!window_->saturation().empty() && !saturationSaid_) {
    saturationSaid_ = true;
    if (console_) *console_ << "  window  cannot grow as its criterion asks: " << window_->saturation() << "\n";
  }
  if (!growth) return std::nullopt;
  io::WindowChangeTable::Row row;
  row.step = s.step;
  row.time = s.t;
  row.elements = growth->refinement->elements();
  row.front = growth->front;
  row.particlesBefore = model_->particleModule().numPoints();
  row.nodesBefore = model_->continuumModule().numPoints();
  row.windowEndBefore = coupling::AdaptiveWindow::windowEnd(*model_);
  row.energyBefore = observer_->leaveModel(*s.x, *s.v, *s.a, s.t);
  const auto moved = window_->apply(*growth, *model_, *s.x, *s.v, *s.a, s.t);
  solvers::LayoutChange next;
  next.model = growth->model;
  next.state = solvers::SolutionState{moved.x, moved.xDot, moved.xDotDot, s.t, s.step};
  auto model = growth->model;
  next.started = [this, model, row](const solvers::SolutionState& n) mutable {
    // The stepper has restarted on the grown model (its x'' from the new equations).
    row.energyAfter = observer_->enterModel(model, *n.x, *n.v, *n.a, n.t);
    model_ = model;
    row.particlesAfter = model_->particleModule().numPoints();
    row.nodesAfter = model_->continuumModule().numPoints();
    row.windowEndAfter = coupling::AdaptiveWindow::windowEnd(*model_);
    table_.write(row);
    ++changes_;
    const double jump = row.energyAfter - row.energyBefore;
    const double scale = std::abs(row.energyBefore);
    largestJump_ = std::max(largestJump_, std::abs(jump));
    if (scale > 0.0) largestRelativeJump_ = std::max(largestRelativeJump_, std::abs(jump) / scale);
    if (console_) {
      std::ostringstream line;
      line << std::setprecision(6) << "  window  step " << row.step << " (t = " << row.time << " s): grown by "
           << row.elements << " element(s), the front at x = " << row.front << " m: " << row.particlesBefore << " -> "
           << row.particlesAfter << " particles, " << row.nodesBefore << " -> " << row.nodesAfter
           << " nodes; T + U + D " << row.energyBefore << " -> " << row.energyAfter << " J\n";
      *console_ << line.str();
    }
  };
  return next;
}

void WindowAdaptation::summarize(io::RunSummary& summary) const {
  summary.set("window_changes", static_cast<long long>(changes_));
  summary.set("window_elements_grown", static_cast<long long>(window_->elementsGrown()));
  summary.set("largest_window_energy_jump", largestJump_);
  summary.set("largest_relative_window_energy_jump", largestRelativeJump_);
  summary.set("final_" + model_->particleModule().points().setName, model_->particleModule().numPoints());
  summary.set("final_" + model_->continuumModule().points().setName, model_->continuumModule().numPoints());
  if (!window_->saturation().empty()) summary.set("window_saturated", window_->saturation());
}

std::string WindowAdaptation::describe() const {
  std::ostringstream os;
  os << std::setprecision(3) << "  window  " << changes_ << " change(s), " << window_->elementsGrown()
     << " element(s) grown: " << model_->particleModule().numPoints() << " particles, "
     << model_->continuumModule().numPoints() << " nodes at the end; largest jump of T + U + D "
     << largestRelativeJump_ << " relative (" << io::WindowChangeTable::kFileName << ")\n";
  return os.str();
}

}  // namespace grainbridge::app
