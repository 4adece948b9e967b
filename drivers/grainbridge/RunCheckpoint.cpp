#include "RunCheckpoint.hpp"

#include <iomanip>
#include <limits>
#include <sstream>
#include <utility>

#include <Teuchos_CommHelpers.hpp>

#include "grainbridge/core/Errors.hpp"
#include "grainbridge/core/ParameterChecks.hpp"
#include "grainbridge/core/RankZero.hpp"
#include "grainbridge/io/CheckpointFiles.hpp"
#include "grainbridge/solvers/StepCheckpoint.hpp"

#ifndef GRAINBRIDGE_VERSION
#error "GRAINBRIDGE_VERSION must be defined (drivers/grainbridge/CMakeLists.txt)"
#endif

namespace grainbridge::app {

namespace {

/// The first line where \p a and \p b differ, as "line N: A / B".
std::string firstDifference(const std::string& a, const std::string& b) {
  std::istringstream sa(a), sb(b);
  std::string la, lb;
  for (int line = 1;; ++line) {
    const bool ga = static_cast<bool>(std::getline(sa, la)), gb = static_cast<bool>(std::getline(sb, lb));
    if (!ga && !gb) return "none";
    if (!ga || !gb || la != lb) {
      const auto trim = [](std::string s) {
        const auto b = s.find_first_not_of(' ');
        return b == std::string::npos ? std::string("(end)") : s.substr(b);
      };
      return "line " + std::to_string(line) + " of the canonical scene: checkpoint " + (ga ? trim(la) : "(end)") +
             ", this scene " + (gb ? trim(lb) : "(end)");
    }
  }
}

HistoryDependentModel* historyOf(const solvers::PiroStyleSolver& solver) {
  return dynamic_cast<HistoryDependentModel*>(solver.model().get());
}

}  // namespace

void RunCheckpoint::addValidParameters(Teuchos::ParameterList& output) {
  Teuchos::ParameterList& c = output.sublist(
      "Checkpoint", false,
      "Checkpoints of a transient run, to continue it with --restart DIR (docs/checkpoint.md); an interrupted run "
      "(SIGINT, SIGTERM) writes one whatever this says");
  c.set("Interval", 0, "Write a checkpoint every this many steps (>= 0; 0: no checkpoint by step count)");
  c.set("Wall Time Interval", 0.0,
        "Write a checkpoint when this many seconds of wall time have passed since the last (>= 0; 0: none by time)");
}

std::string RunCheckpoint::canonicalScene(const Teuchos::ParameterList& scene) {
  Teuchos::ParameterList list(scene);
  Teuchos::ParameterList& output = list.sublist("Output");
  for (const char* name : {"Directory", "Plot", "Energy Plot", "Checkpoint"}) output.remove(name, false);
  Teuchos::ParameterList& piro = list.sublist("Piro");
  for (auto it = piro.begin(); it != piro.end(); ++it)
    if (piro.isSublist(piro.name(it)))
      for (const char* name : {"Final Time", "Maximum Steps"}) piro.sublist(piro.name(it)).remove(name, false);
  // Printed, not written as XML (the XML writer also writes the validators, which have no XML
  // form); doubles to 17 digits, so that two scenes that differ in any digit differ here.
  std::ostringstream os;
  os << std::setprecision(17);
  list.print(os, Teuchos::ParameterList::PrintOptions().showTypes(true).showFlags(false).showDoc(false));
  return os.str();
}

RunCheckpoint::RunCheckpoint(const Teuchos::ParameterList& output, const Teuchos::ParameterList& scene,
                             std::string directory, Teuchos::RCP<const Teuchos::Comm<int>> comm)
    : directory_(std::move(directory)), scene_(canonicalScene(scene)), comm_(std::move(comm)),
      lastWrite_(std::chrono::steady_clock::now()) {
  const Teuchos::ParameterList& c = output.sublist("Checkpoint");
  interval_ = getIntInRange(c, "Interval", 0, std::numeric_limits<int>::max());
  wallInterval_ = getNonNegative(c, "Wall Time Interval");
}

void RunCheckpoint::install(solvers::PiroStyleSolver& solver, io::ResumableOutput& outputs, const std::string& refusal) {
  const bool resumable = solver.acceptsResume() && refusal.empty();
  if (!resumable && (interval_ > 0 || wallInterval_ > 0.0))
    throw InputError("Output->Checkpoint: " + (refusal.empty() ? solver.resumeLimitation() : refusal) +
                     " (docs/checkpoint.md); set Interval and Wall Time Interval to 0");
  solver.setStepEndHook([this, resumable, &solver, &outputs](const solvers::StepEnd& end) {
    // A stop: the outputs evaluate the last state (they may evaluate only the written steps).
    if (end.stopping) outputs.prepareStop(end.x, end.v, end.a, end.t);
    if (resumable && due(end)) write(end, solver, outputs);
  });
}

bool RunCheckpoint::due(const solvers::StepEnd& end) {
  if (end.stopping) return true;
  const long long step = end.stats.steps;
  if (step > 0 && interval_ > 0 && step % interval_ == 0) return true;
  if (wallInterval_ <= 0.0 || step == 0) return false;
  // Rank 0's clock decides, so that every rank writes its part of the same checkpoint.
  int late = std::chrono::duration<double>(std::chrono::steady_clock::now() - lastWrite_).count() >= wallInterval_;
  Teuchos::broadcast<int, int>(*comm_, 0, 1, &late);
  return late != 0;
}

void RunCheckpoint::write(const solvers::StepEnd& end, const solvers::PiroStyleSolver& solver,
                          const io::ResumableOutput& outputs) {
  Checkpoint c;
  c.setText("header.version", GRAINBRIDGE_VERSION);
  c.setText("header.scene", scene_);
  c.setInteger("header.ranks", comm_->getSize());
  solvers::saveStepEnd(c, end);
  solver.saveSolverState(c);
  if (auto* history = historyOf(solver)) history->saveHistory(c, "model");
  outputs.saveCheckpoint(c);
  onRankZero(*comm_, [&] { io::CheckpointFiles(directory_).write(end.stats.steps, c.serialize()); });
  lastWrite_ = std::chrono::steady_clock::now();
}

Checkpoint RunCheckpoint::read() const {
  std::string bytes, path;
  onRankZero(*comm_, [&] {
    path = io::CheckpointFiles(directory_).latest();
    bytes = io::CheckpointFiles::read(path);
  });
  // Every rank parses the same bytes (each picks its own dofs and cells by global id).
  long long size = static_cast<long long>(bytes.size());
  Teuchos::broadcast<int, long long>(*comm_, 0, 1, &size);
  bytes.resize(static_cast<std::size_t>(size));
  constexpr long long chunk = 1LL << 30;
  for (long long at = 0; at < size; at += chunk)
    Teuchos::broadcast<int, char>(*comm_, 0, static_cast<int>(std::min(chunk, size - at)), bytes.data() + at);
  long long pathSize = static_cast<long long>(path.size());
  Teuchos::broadcast<int, long long>(*comm_, 0, 1, &pathSize);
  path.resize(static_cast<std::size_t>(pathSize));
  if (pathSize > 0) Teuchos::broadcast<int, char>(*comm_, 0, static_cast<int>(pathSize), path.data());
  return Checkpoint::parse(bytes, path);
}

void RunCheckpoint::check(const Checkpoint& c) const {
  const std::string& version = c.text("header.version");
  if (version != GRAINBRIDGE_VERSION)
    throw InputError("checkpoint " + c.source() + " was written by grainbridge " + version + "; this is " +
                     GRAINBRIDGE_VERSION + ", which does not continue it");
  if (c.text("header.scene") != scene_)
    throw InputError("checkpoint " + c.source() + " was written for another scene (or other --set values): " +
                     firstDifference(c.text("header.scene"), scene_));
}

Checkpoint RunCheckpoint::readLatest() const {
  Checkpoint c = read();
  check(c);
  return c;
}

void RunCheckpoint::restart(solvers::PiroStyleSolver& solver, io::ResumableOutput& outputs, const Checkpoint& c,
                            std::function<void()> beforeOutputs) {
  if (!solver.acceptsResume()) throw InputError("--restart: " + solver.resumeLimitation());
  solvers::ResumePoint point = solvers::loadResumePoint(c, *solver.model());
  if (auto* history = historyOf(solver)) history->loadHistory(c, "model");
  resumedStep_ = point.state.step;
  // The files are touched only once the integrator has accepted the point.
  const solvers::SolutionState s = point.state;
  const auto checkpoint = point.checkpoint;
  point.accepted = [&outputs, s, checkpoint, beforeOutputs = std::move(beforeOutputs)] {
    if (beforeOutputs) beforeOutputs();
    outputs.resume(*checkpoint, *s.x, *s.v, *s.a, s.t);
  };
  solver.setResume(std::move(point));
}

}  // namespace grainbridge::app
