#include "SceneRunner.hpp"
#include "RunCheckpoint.hpp"
#include "RunSizeEstimate.hpp"
#include "WindowAdaptation.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <new>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

#include <Teuchos_Array.hpp>

#include <Teuchos_XMLParameterListHelpers.hpp>
#include <Tpetra_Core.hpp>

#include "grainbridge/core/BoundaryConditions.hpp"
#include "grainbridge/core/Errors.hpp"
#include "grainbridge/core/ModuleRegistry.hpp"
#include "grainbridge/core/ParameterChecks.hpp"
#include "grainbridge/core/RankZero.hpp"
#include "grainbridge/core/StopRequest.hpp"
#include "grainbridge/core/StrictXmlSceneReader.hpp"
#include "grainbridge/core/UsedParameters.hpp"
#include "grainbridge/coupling/AdaptiveWindow.hpp"
#include "grainbridge/coupling/ContinuumCalibration.hpp"
#include "grainbridge/coupling/CoupledModelEvaluator.hpp"
#include "grainbridge/coupling/CouplingStrategyRegistry.hpp"
#include "grainbridge/coupling/LongWaveSpeeds.hpp"
#include "grainbridge/io/BodyPlot.hpp"
#include "grainbridge/io/BodyTable.hpp"
#include "grainbridge/io/ChainOutputObserver.hpp"
#include "grainbridge/io/CoupledOutputObserver.hpp"
#include "grainbridge/io/DisplacementPlot.hpp"
#include "grainbridge/io/EnergyPlot.hpp"
#include "grainbridge/io/Gnuplot.hpp"
#include "grainbridge/io/OutputDirectory.hpp"
#include "grainbridge/io/ProgressObserver.hpp"
#include "grainbridge/io/RealizedTable.hpp"
#include "grainbridge/io/RunSummary.hpp"
#include "grainbridge/solvers/PiroStyleSolver.hpp"
#include "grainbridge/solvers/SolverFactory.hpp"
#include "grainbridge/solvers/StepperRegistry.hpp"

namespace grainbridge::app {
namespace fs = std::filesystem;

namespace {
/// The name under which the valid parameters document sublists the scene names freely
/// (BoundaryConditionSet::documented()).
const std::string kAnyName = "<any name>";
/// The longest Title accepted: a line, not a document (a 50 MB title once kept gnuplot busy for
/// minutes).
constexpr size_t kMaxTitleBytes = 1000;
}  // namespace

std::string SceneRunner::usage() {
  return "usage: grainbridge SCENE.xml [--output DIR] [--set PATH=VALUE]... [--quiet | --verbose] [--allow-large]\n"
         "       grainbridge SCENE.xml --restart DIR [--set PATH=VALUE]...   (continue a run)\n"
         "       grainbridge --help\n"
         "       grainbridge --print-parameters   (the scene reference, docs/input-reference.md)\n\n"
         "Runs the scene SCENE.xml (a Teuchos XML ParameterList, see input/ and docs/scenes.md).\n"
         "Outputs go to DIR, else to the scene's Output -> Directory, else to out/<scene name>:\n"
         "  particles.csv  step,time,id,x0,qx,qy,omega,fx,fy,moment,role   (Discrete Elements)\n"
         "  nodes.csv      step,time,id,x0,u,v,theta,fu,fv,ftheta,role     (Micropolar Continuum)\n"
         "  energy.csv     step,time,kinetic,potential,external_work,total  (coupled: and the\n"
         "                 DE, FE, overlap and constraint parts and damping_work)\n"
         "  displacement.png  u, v, theta against x, particles and nodes (Output -> Plot)\n"
         "  energy.png     T, U, W_ext and their balance against time (Output -> Energy Plot)\n"
         "  striker.csv    step,time,displacement,velocity,force,overlap  (Discrete Elements -> Striker)\n"
         "  striker.png    its force against time and displacement (Output -> Plot)\n"
         "  particles.pvd, nodes.pvd, vtk/*.vtu  the same steps for ParaView (Output -> VTK)\n"
         "  summary.json   scene, solver, dofs, steps, Newton iterations, wall time, status\n"
         "--set PATH=VALUE overrides one scene parameter, e.g.\n"
         "  --set \"Discrete Elements/Bond/Initial Overlap=1e-6\" --set \"Piro/Load Stepping/Number of Steps=10\"\n"
         "  (PATH from the top of the scene with '/' between sublists; the value is parsed with the\n"
         "  parameter's type and validated like the file).\n"
         "--quiet: no progress and no summary (errors are still reported); --verbose: also the\n"
         "  Newton residuals of every solve. On a terminal a progress line shows step, time and the\n"
         "  estimated time left; otherwise one log line per 10 % of the run.\n"
         "--allow-large: run a scene whose estimated memory (more than the smaller of 8 GiB and the\n"
         "  machine's memory) or step count (more than 1e9) is refused otherwise (docs/performance.md).\n"
         "Exit codes: 0 done, 2 bad input (message names the parameter), 3 run stopped,\n"
         "  130 / 143 interrupted by SIGINT / SIGTERM at the end of a step (summary.json status\n"
         "  \"interrupted\"; a second signal ends the process at once).\n"
         "--restart DIR continues the run of DIR from its newest checkpoint (DIR/checkpoint/, written\n"
         "  every Output -> Checkpoint -> Interval steps and when a run is interrupted) with the same\n"
         "  scene and --set values (Final Time may grow); its tables continue where the checkpoint is.\n"
         "DIR is locked for the run (a second run into it is refused) and the outputs an earlier\n"
         "run left there (the files above) are removed first; other files are left alone.\n"
         "Run in parallel with: mpirun -np N grainbridge SCENE.xml\n";
}

Teuchos::RCP<const Teuchos::ParameterList> SceneRunner::getValidParameters() {
  auto valid = Teuchos::rcp(new Teuchos::ParameterList("grainbridge"));
  valid->set("Title", "", "One line saying what the scene models (at most " + std::to_string(kMaxTitleBytes) +
                             " bytes: it heads the plots and summary.json)");
  // One sublist per module (ModuleRegistry); each module validates its own.
  const ModuleRegistry& modules = moduleRegistry();
  for (const auto& name : modules.names())
    valid->sublist(name, false, modules.at(name, name).description).disableRecursiveValidation();
  valid->sublist("Coupling", false, "Couples the two modules (see CoupledModelEvaluator)")
      .disableRecursiveValidation();
  valid->sublist("Piro", false, "The solver (see SolverFactory)").disableRecursiveValidation();
  Teuchos::ParameterList& out = valid->sublist("Output", false, "Where and how often to write");
  out.set("Directory", "", "Output directory; empty: out/<scene file name>");
  out.set("Interval", 1, "Write every this many steps (>= 1); the last step is always written");
  out.set("Plot", true, "Write displacement.png at the end (needs gnuplot; skipped with a note if absent)");
  out.set("Energy Plot", false,
          "Write energy.png, the energy history of energy.csv, at the end (needs gnuplot; skipped with a "
          "note if absent)");
  out.set("VTK", false,
          "Also write VTK XML files for ParaView at the steps of the tables: particles.pvd and/or "
          "nodes.pvd, time series of vtk/particles_NNNNNN.vtu, vtk/nodes_NNNNNN.vtu (NNNNNN = step; "
          "see docs/user-guide.md)");
  RunCheckpoint::addValidParameters(out);
  return valid;
}

Teuchos::RCP<const Teuchos::ParameterList> SceneRunner::getAllValidParameters() {
  auto all = Teuchos::rcp(new Teuchos::ParameterList(*getValidParameters()));
  const ModuleRegistry& modules = moduleRegistry();
  for (const auto& name : modules.names())
    all->sublist(name).setParameters(*modules.at(name, name).validParameters());
  Teuchos::ParameterList& coupling = all->sublist("Coupling");
  coupling.setParameters(*coupling::CoupledModelEvaluator::getValidParameters());
  coupling.sublist(coupling::AdaptiveWindow::listName()).setParameters(*coupling::WindowGrowthRule::getValidParameters());
  all->sublist("Piro").setParameters(*solvers::SolverFactory::getValidParameters());
  return all;
}

namespace {

void printList(std::ostream& os, const Teuchos::ParameterList& list, const std::string& path) {
  bool header = false;
  for (auto it = list.begin(); it != list.end(); ++it) {
    const std::string& name = list.name(it);
    if (list.isSublist(name)) continue;
    const Teuchos::ParameterEntry& e = list.entry(it);
    if (!header) {
      os << "\n## `" << path << "`\n\n| parameter | type | default | meaning |\n|---|---|---|---|\n";
      header = true;
    }
    std::ostringstream def;
    def << e.getAny(false);
    std::string doc = e.docString();
    auto v = e.validator();
    if (nonnull(v) && nonnull(v->validStringValues())) {
      doc += " (one of:";
      for (const auto& sv : *v->validStringValues()) doc += " `" + sv + "`";
      doc += ")";
    }
    for (char& c : doc)
      if (c == '|' || c == '\n') c = ' ';
    os << "| `" << name << "` | " << e.getAny(false).typeName() << " | `" << def.str() << "` | "
       << doc << " |\n";
  }
  for (auto it = list.begin(); it != list.end(); ++it) {
    const std::string& name = list.name(it);
    if (!list.isSublist(name)) continue;
    const Teuchos::ParameterList& sub = list.sublist(name);
    if (sub.numParams() == 0) {
      os << "\n## `" << path << "->" << name << "`\n\n" << list.entry(it).docString() << "\n";
      continue;
    }
    printList(os, sub, path + "->" + name);
  }
}

}  // namespace

void SceneRunner::printReference(std::ostream& os) {
  os << "# Scene parameter reference\n\n"
        "Generated by `build/bin/grainbridge --print-parameters` from the validators of every module "
        "(`getValidParameters()`); the test `input_reference_is_current` fails when this file is "
        "stale. The build writes it to `build/docs/input-reference.md`; copy it here with "
        "`cmake --build build --target update_input_reference`. "
        "How to write a scene: `docs/scenes.md`. Sublists named `<any name>` may appear any number of "
        "times under any name.\n";
  printList(os, *getAllValidParameters(), "grainbridge");
}

namespace {

/// Names every sublist by its full path from "grainbridge", so that messages say
/// "grainbridge->Discrete Elements->Radius" (the XML reader names them "ANONYMOUS->...").
void nameByPath(Teuchos::ParameterList& list, const std::string& path) {
  list.setName(path);
  for (auto it = list.begin(); it != list.end(); ++it)
    if (list.isSublist(list.name(it)))
      nameByPath(list.sublist(list.name(it)), path + "->" + list.name(it));
}

/// Makes every relative "File" of a "... Distribution" sublist (a heterogeneous chain's CSV
/// file, dem::HeterogeneousProperty) relative to the scene file's directory \p sceneDir rather
/// than to the working directory.
void resolveDataFiles(Teuchos::ParameterList& list, const fs::path& sceneDir) {
  const std::string suffix = " Distribution";
  for (auto it = list.begin(); it != list.end(); ++it) {
    const std::string& name = list.name(it);
    if (!list.isSublist(name)) continue;
    Teuchos::ParameterList& sub = list.sublist(name);
    if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0 &&
        sub.isType<std::string>("File")) {
      const fs::path file = Teuchos::any_cast<std::string>(sub.getEntryPtr("File")->getAny(false));  // not "used"
      if (!file.empty() && file.is_relative() && !sceneDir.empty()) sub.set("File", (sceneDir / file).string());
    }
    resolveDataFiles(sub, sceneDir);
  }
}

struct Arguments {
  std::string scene, output, restart;
  std::vector<std::string> overrides;  ///< PATH=VALUE of every --set
  bool help = false, quiet = false, verbose = false;
  bool allowLarge = false;  ///< --allow-large: no refusal by RunSizeEstimate
};

/// The valid sublist \p name of \p valid (null if \p valid is): the one of that name, else the
/// one documented as "<any name>" (a boundary condition's sublist, whatever the scene calls it),
/// else null.
const Teuchos::ParameterList* validSublist(const Teuchos::ParameterList* valid, const std::string& name) {
  if (!valid) return nullptr;
  if (valid->isSublist(name)) return &valid->sublist(name);
  return valid->isSublist(kAnyName) ? &valid->sublist(kAnyName) : nullptr;
}

/// Applies one --set PATH=VALUE to the scene. The value is parsed with the type of the entry the
/// scene already has, else of the valid parameter at that path, as strictly as the file's values;
/// validation happens afterwards, as for the file.
void applyOverride(Teuchos::ParameterList& scene, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set expects PATH=VALUE, got \"" + assignment + "\"");
  const std::string path = assignment.substr(0, eq), value = assignment.substr(eq + 1);
  std::vector<std::string> parts;
  for (size_t start = 0;;) {
    const size_t slash = path.find('/', start);
    parts.push_back(path.substr(start, slash == std::string::npos ? std::string::npos : slash - start));
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  Teuchos::ParameterList* list = &scene;
  const auto allValid = SceneRunner::getAllValidParameters();  // keeps the tree alive
  const Teuchos::ParameterList* valid = allValid.get();
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    if (list->isParameter(parts[i]) && !list->isSublist(parts[i]))
      throw InputError("--set " + path + ": \"" + parts[i] + "\" is a parameter, not a sublist");
    list = &list->sublist(parts[i]);
    valid = validSublist(valid, parts[i]);
  }
  const std::string& name = parts.back();
  const Teuchos::ParameterEntry* typed =
      list->isParameter(name) ? list->getEntryPtr(name)
      : (valid && valid->isParameter(name) ? valid->getEntryPtr(name) : nullptr);
  if (!typed || typed->isList())
    throw InputError("--set " + path + ": no parameter of that name in the scene or in the valid "
                     "parameters (see grainbridge --print-parameters)");
  // Checked and converted as a <Parameter> of the file is (StrictXmlSceneReader).
  std::string fullPath = "grainbridge";
  for (const auto& part : parts) fullPath += "->" + part;
  try {
    list->setEntry(name, StrictXmlSceneReader::parseValue(fullPath, typed->getAny(false).typeName(), value));
  } catch (const InputError& e) {
    throw InputError("--set " + assignment + ": " + e.what());
  }
}

/// The end time of the run as the solver of \p type has validated it in \p piro ("Load Stepping"
/// for NOX, the solver's own sublist otherwise; Piro's solvers put their defaults there too);
/// 1 if the list has none. Reads only: no default is written into the scene here.
double validatedFinalTime(const Teuchos::ParameterList& piro, const std::string& type) {
  const std::string name = type == "NOX" ? "Load Stepping" : type;
  if (!piro.isSublist(name)) return 1.0;
  const Teuchos::ParameterList& list = piro.sublist(name);
  return list.isType<double>("Final Time") ? list.get<double>("Final Time") : 1.0;
}

Arguments parse(int argc, char** argv) {
  Arguments a;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    if (s == "--help" || s == "-h") {
      a.help = true;
    } else if (s == "--quiet" || s == "-q") {
      a.quiet = true;
    } else if (s == "--verbose" || s == "-v") {
      a.verbose = true;
    } else if (s == "--allow-large") {
      a.allowLarge = true;
    } else if (s == "--set") {
      if (i + 1 >= argc) throw InputError("--set needs PATH=VALUE");
      a.overrides.push_back(argv[++i]);
    } else if (s == "--restart") {
      if (i + 1 >= argc) throw InputError("--restart needs the output directory of the run to continue");
      a.restart = argv[++i];
      if (a.restart.empty()) throw InputError("--restart needs the output directory of the run to continue");
    } else if (s == "--output" || s == "-o") {
      if (i + 1 >= argc) throw InputError("--output needs a directory");
      a.output = argv[++i];
    } else if (!s.empty() && s[0] == '-') {
      throw InputError("unknown option " + s);
    } else if (a.scene.empty()) {
      a.scene = s;
    } else {
      throw InputError("more than one scene given: " + a.scene + " and " + s);
    }
  }
  if (!a.help && a.scene.empty()) throw InputError("no scene given");
  if (a.quiet && a.verbose) throw InputError("--quiet and --verbose exclude each other");
  if (!a.restart.empty() && !a.output.empty() && fs::path(a.restart).lexically_normal() != fs::path(a.output).lexically_normal())
    throw InputError("--restart " + a.restart + " continues the run in that directory; --output " + a.output +
                     " names another (give one of them)");
  return a;
}


// ---- Build: the scene read and validated, then the model(s), observers and solver it asks for.

/// A scene read from its file with the --set overrides, validated at the top level: which modules
/// it has, which solver, where and how often the outputs go. The modules and solvers validate
/// their own sublists when they are built.
struct Scene {
  std::string file;                           ///< as given on the command line
  Teuchos::RCP<Teuchos::ParameterList> list;  ///< the scene, sublists named by their path
  std::vector<std::string> modules;           ///< the module sublists it has (ModuleRegistry order)
  bool couple = false;
  std::string solverType;  ///< "Piro -> Solver Type" as the solvers read it: given, else NOX
  std::string outDir;
  int interval = 1;
  bool plot = true, energyPlot = false, vtk = false;
  double estimatedMemoryBytes = 0.0;  ///< RunSizeEstimate, before anything was built
  std::vector<std::string> given;     ///< paths of the parameters the scene (and --set) gave

  Teuchos::ParameterList& sublist(const std::string& name) const { return list->sublist(name); }
  std::string title() const { return list->get<std::string>("Title"); }
};

/// "\"A\" and \"B\"" (or "\"A\", \"B\" or \"C\"" with \p last = "or").
std::string quotedList(const std::vector<std::string>& names, const std::string& last) {
  std::string out;
  for (size_t i = 0; i < names.size(); ++i)
    out += (i == 0 ? "" : i + 1 == names.size() ? " " + last + " " : ", ") + ("\"" + names[i] + "\"");
  return out;
}

/// Which module sublists (ModuleRegistry names) \p s has, refusing a scene with none, or two
/// without a coupling, or a coupling without the two modules it joins.
void findModules(Scene& s) {
  auto present = [&](const std::string& name) { return s.list->isSublist(name) && s.sublist(name).numParams() > 0; };
  const std::vector<std::string>& known = moduleRegistry().names();
  for (const auto& name : known)
    if (present(name)) s.modules.push_back(name);
  s.couple = present("Coupling");
  if (s.modules.empty())
    throw InputError("the scene has no module: add a " + quotedList(known, "or") + " sublist");
  if (s.modules.size() > 1 && !s.couple)
    throw InputError("the scene has " + quotedList(s.modules, "and") + " but no \"Coupling\" sublist saying "
                     "how to couple them (see docs/scenes.md)");
  const std::vector<std::string> coupled = {coupling::CoupledModelEvaluator::particleModuleName(),
                                            coupling::CoupledModelEvaluator::continuumModuleName()};
  if (s.couple && s.modules != coupled)
    throw InputError("the scene has a \"Coupling\" sublist but " +
                     (s.modules.size() == 1 ? std::string("only one module") : quotedList(s.modules, "and")) +
                     ": coupling needs both " + quotedList(coupled, "and"));
}

/// Reads the scene of \p args, applies the --set overrides and --verbose, validates the top
/// level (InputError otherwise). Nothing is written.
Scene readScene(const Arguments& args) {
  if (!fs::exists(args.scene)) throw InputError("scene file " + args.scene + " does not exist");
  Scene s;
  s.file = args.scene;
  s.list = StrictXmlSceneReader().readFile(args.scene);  // whole values, no name twice
  for (const auto& o : args.overrides) applyOverride(*s.list, o);
  nameByPath(*s.list, "grainbridge");
  resolveDataFiles(*s.list, fs::path(args.scene).parent_path());
  s.given = parameterPaths(*s.list);
  validateAndSetDefaults(*s.list, *SceneRunner::getValidParameters());
  if (const size_t bytes = s.title().size(); bytes > kMaxTitleBytes)
    throw InputError("parameter \"grainbridge->Title\" is " + std::to_string(bytes) + " bytes long: allowed at most " +
                     std::to_string(kMaxTitleBytes) + " (one line saying what the scene models)");
  Teuchos::ParameterList& output = s.sublist("Output");
  s.interval = getIntInRange(output, "Interval", 1, 1 << 30);
  s.plot = output.get<bool>("Plot");
  s.energyPlot = output.get<bool>("Energy Plot");
  s.vtk = output.get<bool>("VTK");
  findModules(s);
  s.outDir = !args.restart.empty() ? args.restart : !args.output.empty() ? args.output : output.get<std::string>("Directory");
  if (!args.restart.empty() && !fs::is_directory(args.restart))
    throw InputError("--restart " + args.restart + ": not a directory (give the output directory of the run to continue)");
  if (s.outDir.empty()) s.outDir = "out/" + fs::path(args.scene).stem().string();
  auto piro = Teuchos::sublist(s.list, "Piro");
  // As the solvers read it (the partitioned solver does not fill in the default).
  s.solverType = piro->isParameter("Solver Type") ? piro->get<std::string>("Solver Type") : "NOX";
  // Every Newton solve prints (an explicit run has none, so the switch changes nothing there).
  if (args.verbose) piro->sublist("Newton").set("Print Iterations", true);
  // --quiet wins over the scene's Print Iterations (without a Newton sublist nothing prints).
  if (args.quiet && piro->isSublist("Newton")) piro->sublist("Newton").set("Print Iterations", false);
  return s;
}

/// What a run is made of: one module or both coupled, the observer that writes their outputs, the
/// progress line around it (none with --quiet) and the solver.
struct Run {
  Teuchos::RCP<PhysicsModule> model;                              ///< one module ...
  Teuchos::RCP<coupling::CoupledModelEvaluator> coupled;          ///< ... or both, coupled
  Teuchos::RCP<io::ChainOutputObserver> observer;                 ///< the outputs of model
  Teuchos::RCP<io::CoupledOutputObserver> coupledObserver;        ///< the outputs of coupled
  Teuchos::RCP<io::ProgressObserver> progress;
  Teuchos::RCP<Thyra::ResponseOnlyModelEvaluatorBase<double>> solver;
  std::string pointsKey = "particles";  ///< the single module's points: particles or nodes
  std::string tables;                   ///< the point outputs, as the console lists them
  std::string solution = "Monolithic";  ///< coupled: Monolithic or Partitioned
  std::shared_ptr<io::OutputDirectory> outDir;  ///< rank 0: the output directory, locked for the run
  std::shared_ptr<RunCheckpoint> checkpoint;     ///< checkpoints and the restart (Output -> Checkpoint)
  std::shared_ptr<WindowAdaptation> window;      ///< coupled, with Coupling -> Refinement: the moving window
  long long restartedFrom = -1;                  ///< --restart: the step continued from

  /// The solver if it is one of grainbridge's, else null (Piro's).
  solvers::PiroStyleSolver* ownMutable() const { return dynamic_cast<solvers::PiroStyleSolver*>(solver.get()); }
  /// What a checkpoint saves of the outputs.
  io::ResumableOutput& outputs() const {
    return coupled ? static_cast<io::ResumableOutput&>(*coupledObserver) : static_cast<io::ResumableOutput&>(*observer);
  }

  /// The points of the particle module (the single module, or the coupled particle module).
  const PointDescription& particlePoints() const {
    return coupled ? coupled->particleModule().points() : model->points();
  }

  /// The solver if it is one of grainbridge's (with statistics), else null (Piro's).
  const solvers::PiroStyleSolver* own() const {
    return dynamic_cast<const solvers::PiroStyleSolver*>(solver.get());
  }
};

/// Where the progress of ranks > 0 goes: nowhere.
std::ostream& nullStream() {
  static std::ostream discard(nullptr);
  return discard;
}

/// The run's observer \p inner, wrapped in a progress line (rank 0 prints) unless --quiet. Under
/// mpirun stdout is a forwarded pseudo-terminal even when the output is piped: plain lines. Its
/// end time is the solver's, set by buildRun() once the solver has validated its parameters.
Teuchos::RCP<Piro::ObserverBase<double>> withProgress(Run& run, const Arguments& args, bool root,
                                                      const Teuchos::RCP<Piro::ObserverBase<double>>& inner) {
  if (args.quiet) return inner;
  const bool interactive = isatty(STDOUT_FILENO) && !std::getenv("OMPI_COMM_WORLD_SIZE") &&
                           !std::getenv("PMI_SIZE");
  run.progress = Teuchos::rcp(new io::ProgressObserver(inner, 1.0, root ? std::cout : nullStream(),
                                                       root && interactive));
  return run.progress;
}

/// The point outputs of \p modules as the console lists them: the tables, then the VTK series.
std::string tableList(const std::vector<const PhysicsModule*>& modules, bool vtk) {
  std::string tables, series;
  for (const auto* m : modules) {
    tables += (tables.empty() ? "" : ", ") + m->points().setName + ".csv";
    series += ", " + m->points().setName + ".pvd";
  }
  return vtk ? tables + series + ", vtk/" : tables;
}

/// The output observer's schedule (io::OutputSchedule) from the scene's solver.
template <class Observer>
void scheduleOutputs(const Scene& scene, Observer& observer) {
  // A transient solver of grainbridge's ends at its Final Time (validated by now): the observer
  // evaluates the last step as it sees it (a stop by signal is announced by RunCheckpoint; a run
  // that fails within a step writes the state the observer kept).
  const Teuchos::ParameterList& piroList = scene.sublist("Piro");
  if (solvers::stepperRegistry().contains(scene.solverType))
    observer.setFinalTime(validatedFinalTime(piroList, scene.solverType));
  // A scene that allows an unstable step expects a blow-up: every step's energy is checked, so the
  // run stops at the first non-finite one (issue 16: otherwise at the next written step).
  if (piroList.isSublist(scene.solverType)) {
    const Teuchos::ParameterList& stepper = piroList.sublist(scene.solverType);
    observer.setEvaluateEveryStep(stepper.isType<bool>("Allow Unstable Time Step") &&
                                  stepper.get<bool>("Allow Unstable Time Step"));
  }
}

/// Both modules (built by the ModuleRegistry), coupled, and their solver (SolverFactory:
/// monolithic or, with Piro -> Solution = Partitioned, block-iterative).
void buildCoupled(const Scene& scene, const Arguments& args, const Teuchos::RCP<const Comm>& comm, Run& run) {
  using coupling::CoupledModelEvaluator;
  Teuchos::ParameterList& couplingList = scene.sublist("Coupling");
  // The partitioned settings moved to the solver's list (issue 12): the old place is refused.
  for (const char* moved : {"Solution", "Partitioned"})
    if (couplingList.isParameter(moved))
      throw InputError("\"" + parameterPath(couplingList, moved) + "\" has moved to \"" +
                       parameterPath(scene.sublist("Piro"), moved) + "\" (with the other solver settings; "
                       "docs/solvers.md, \"Partitioned solution\")");
  const bool strategyGiven = couplingList.isParameter("Strategy");  // before the validator fills it in
  try {
    run.coupled = Teuchos::rcp(new CoupledModelEvaluator(
        CoupledModelEvaluator::buildModules(scene.sublist(CoupledModelEvaluator::particleModuleName()),
                                            scene.sublist(CoupledModelEvaluator::continuumModuleName()),
                                            couplingList, comm),
        couplingList));
  } catch (const InputError& e) {
    if (strategyGiven) throw;
    // The regions were written for another strategy than the default: say which one applied.
    throw InputError(std::string(e.what()) + "\n(\"" + parameterPath(couplingList, "Strategy") +
                     "\" is not given, so the default \"" +
                     CoupledModelEvaluator::getValidParameters()->get<std::string>("Strategy") +
                     "\" applied: give the strategy the regions are meant for, one of " +
                     quotedList(coupling::couplingStrategyRegistry().names(), "or") + ")");
  }
  run.coupledObserver =
      Teuchos::rcp(new io::CoupledOutputObserver(run.coupled, scene.outDir, scene.interval, scene.vtk));
  const auto piro = Teuchos::sublist(scene.list, "Piro");
  run.solver = solvers::SolverFactory().createSolver(
      piro, run.coupled, withProgress(run, args, comm->getRank() == 0, run.coupledObserver));

  run.solution = piro->get<std::string>("Solution");
  run.tables = tableList({&run.coupled->particleModule(), &run.coupled->continuumModule()}, scene.vtk);
  // The DE striker (a point of B^DE with Coupling -> Continuum Side = Left) writes its record too.
  for (const auto& body : run.particlePoints().bodies) run.tables += ", " + io::BodyTable::fileName(body);
  scheduleOutputs(scene, *run.coupledObserver);
  if (coupling::AdaptiveWindow::requested(couplingList)) {
    // The lists the model was built from (validated; the continuum's as the scene gives it, the
    // calibration being made on a copy), from which the window's growths are rewritten.
    coupling::WindowRefinement::Scene lists{scene.sublist(CoupledModelEvaluator::particleModuleName()),
                                            scene.sublist(CoupledModelEvaluator::continuumModuleName()), couplingList};
    Teuchos::ParameterList& refinement = couplingList.sublist(coupling::AdaptiveWindow::listName());
    // First whether the solver can continue on a grown window at all, then whether this window can grow.
    auto* solver = run.ownMutable();
    if (!solver)
      throw InputError(refinement.name() + ": Piro's solver \"" + scene.solverType +
                       "\" cannot continue on a grown window; use one of grainbridge's transient steppers");
    if (const std::string why = solver->layoutChangeLimitation(); !why.empty())
      throw InputError(refinement.name() + ": " + why);
    auto window = std::make_unique<coupling::AdaptiveWindow>(std::move(lists), refinement, *run.coupled);
    const bool announce = comm->getRank() == 0 && !args.quiet;
    run.window = std::make_shared<WindowAdaptation>(std::move(window), run.coupled, run.coupledObserver, scene.outDir,
                                                    announce ? &std::cout : nullptr);
    run.tables += std::string(", ") + io::WindowChangeTable::kFileName;
    run.window->install(*solver);
  }
}

/// The scene's one module, built by the ModuleRegistry from its sublist, and its solver
/// (SolverFactory).
void buildSingle(const Scene& scene, const Arguments& args, const Teuchos::RCP<const Comm>& comm, Run& run) {
  const std::string& name = scene.modules.front();
  run.model = moduleRegistry().create(name, parameterPath(*scene.list, name), scene.sublist(name), comm);
  run.pointsKey = run.model->points().setName;
  run.tables = tableList({run.model.get()}, scene.vtk);
  for (const auto& body : run.model->points().bodies) run.tables += ", " + io::BodyTable::fileName(body);
  run.observer = Teuchos::rcp(new io::ChainOutputObserver(run.model, scene.outDir, scene.interval, scene.vtk));
  run.solver = solvers::SolverFactory().createSolver(Teuchos::sublist(scene.list, "Piro"), run.model,
                                                     withProgress(run, args, comm->getRank() == 0, run.observer));
  scheduleOutputs(scene, *run.observer);
}

/// Builds everything \p scene asks for, then prepares the output directory: every input error
/// (InputError, or a library's exception) comes before anything is written.
Run buildRun(const Scene& scene, const Arguments& args, const Teuchos::RCP<const Comm>& comm) {
  Run run;
  if (scene.couple)
    buildCoupled(scene, args, comm, run);
  else
    buildSingle(scene, args, comm, run);
  if (nonnull(run.progress)) run.progress->setFinalTime(validatedFinalTime(scene.sublist("Piro"), scene.solverType));
  run.checkpoint = std::make_shared<RunCheckpoint>(scene.sublist("Output"), *scene.list, scene.outDir, comm);
  if (auto* solver = run.ownMutable()) {
    // A checkpoint holds one layout: the window's changes would be lost (docs/adaptivity.md).
    run.checkpoint->install(*solver, run.outputs(),
                            run.window ? "a run whose DE window moves (Coupling->Refinement) cannot be checkpointed yet"
                                       : std::string());
    solvers::connectLastGood(*solver, run.outputs());
  }
  // A restart reads and checks its checkpoint before the directory is touched.
  std::optional<Checkpoint> resume;
  if (!args.restart.empty()) {
    if (!run.ownMutable()) throw InputError("--restart: Piro's solver \"" + scene.solverType + "\" cannot continue from a checkpoint");
    if (run.window) throw InputError("--restart: a run whose DE window moves (Coupling->Refinement) cannot continue from a checkpoint yet");
    resume = run.checkpoint->readLatest();
  }
  // Rank 0 makes, locks and clears the directory (a restart keeps the tables to continue them);
  // every rank learns whether it could (a refusal is every rank's).
  onRankZero(*comm, [&] { run.outDir = std::make_shared<io::OutputDirectory>(scene.outDir, resume.has_value()); });
  if (resume) {
    const auto dir = run.outDir;  // rank 0's
    run.checkpoint->restart(*run.ownMutable(), run.outputs(), *resume, [dir, comm] {
      onRankZero(*comm, [&] { dir->removeEndOfRunOutputs(); });
    });
    run.restartedFrom = run.checkpoint->resumedStep();
  }
  return run;
}

// ---- Execute: the solve, its failures turned into an exit code and a message.

/// How a run ended: the exit code (the same on every rank) and, unless it completed, why.
struct Outcome {
  int code = kExitSuccess;
  std::string message;

  /// A failure after the solve (an output that cannot be written) stops the run too; its message
  /// follows that of an earlier stop.
  void stop(const std::exception& e) {
    message = code == kExitSuccess ? std::string(e.what()) : message + "; then: " + e.what();
    code = kExitRunError;
  }
};

/// Runs the solver; an InputError (a refusal before the first step) is exit code 2, any other
/// failure 3 with the step that failed. The worst code of any rank is every rank's.
Outcome execute(const Run& run, const Comm& comm) {
  Outcome outcome;
  const auto* own = run.own();
  try {
    auto in = run.solver->createInArgs();
    auto out = run.solver->createOutArgs();
    run.solver->evalModel(in, out);
  } catch (const InputError& e) {
    outcome.code = kExitInputError;
    outcome.message = e.what();
  } catch (const Interrupted& e) {  // at the end of a step, on every rank (StopRequest)
    outcome.code = kExitInterruptedBase + e.signal();
    outcome.message = e.what();
  } catch (const std::bad_alloc&) {
    outcome.code = kExitRunError;
    outcome.message = (own ? "in step " + std::to_string(own->statistics().steps + 1) + ": " : std::string()) +
                      "ran out of memory (std::bad_alloc): fewer particles, elements or steps, or more memory / ranks";
  } catch (const std::exception& e) {
    outcome.code = kExitRunError;
    // Name the step that failed: the solver's statistics count the completed ones.
    outcome.message = own ? "in step " + std::to_string(own->statistics().steps + 1) + ": " + e.what()
                          : std::string(e.what());
  }
  int worst = 0;
  Teuchos::reduceAll<int, int>(comm, Teuchos::REDUCE_MAX, outcome.code, Teuchos::outArg(worst));
  outcome.code = worst;
  return outcome;
}

/// A run refused before its first step (e.g. an unstable time step): says so and leaves nothing
/// behind.
int refuse(const Outcome& outcome, const Run& run, bool root) {
  if (root) {
    std::cerr << "grainbridge: input error: " << (outcome.message.empty() ? "(see other ranks)" : outcome.message)
              << "\n";
  }
  if (run.outDir) run.outDir->abandon();
  return outcome.code;
}

// ---- Report: summary.json and the console lines.

/// Relative difference of the long-wave speeds above which a dynamic coupled run warns: beyond
/// it the overlap reflects even waves the mesh resolves (docs/theory/dispersion.md).
constexpr double kWaveSpeedMismatch = 0.01;

/// The chain's and the (calibrated) continuum's long-wave speeds in the summary; a console
/// warning for a transient run when they differ by more than kWaveSpeedMismatch.
void describeWaveSpeeds(const Scene& scene, io::RunSummary& summary, std::ostream& console) {
  const auto& coupling = scene.sublist("Coupling");
  const std::string mode = coupling.get<std::string>(coupling::ContinuumCalibration::parameterName());
  const auto& deList = scene.sublist(coupling::CoupledModelEvaluator::particleModuleName());
  const auto chain = coupling::LongWaveSpeeds::ofChain(deList);
  const auto continuum = coupling::LongWaveSpeeds::ofContinuum(
      coupling::ContinuumCalibration::calibrate(mode, deList, scene.sublist(coupling::CoupledModelEvaluator::continuumModuleName())));
  const auto& names = coupling::LongWaveSpeeds::names();
  const auto a = chain.values(), b = continuum.values();
  for (size_t i = 0; i < names.size(); ++i) {
    summary.set("wave_speed_" + names[i] + "_chain", a[i]);
    summary.set("wave_speed_" + names[i] + "_continuum", b[i]);
  }
  std::string worst;
  const double mismatch = continuum.largestRelativeDifference(chain, &worst);
  summary.set("wave_speed_mismatch", mismatch);
  if (mismatch > kWaveSpeedMismatch && solvers::stepperRegistry().contains(scene.solverType))
    console << "  warning: the continuum's long-wave " << worst << " speed differs from the chain's by "
            << 100.0 * mismatch << " % (more than " << 100.0 * kWaveSpeedMismatch
            << " %): waves reflect at the overlap; \"Coupling -> Continuum Calibration\" = "
            << "\"Homogenized\" matches stiffness and inertia (docs/theory/calibration.md)\n";
}

/// The summary's entries that say what was built for the coupled modules, and the console line.
void describeCoupled(const Scene& scene, const Run& run, const Comm& comm, io::RunSummary& summary,
                     std::ostream& modules) {
  const auto& c = *run.coupled;
  const auto& P = c.particleModule();
  const auto& N = c.continuumModule();
  summary.set("module", std::string("Coupled"));
  summary.set("modules", std::string(P.moduleName() + " + " + N.moduleName()));
  summary.set("strategy", c.strategyName());
  summary.set("continuum_calibration", scene.sublist("Coupling").get<std::string>("Continuum Calibration"));
  summary.set("solution", run.solution);
  summary.set(P.points().setName, P.numPoints());
  summary.set(N.points().setName, N.numPoints());
  summary.set("dofs", P.numPoints() * P.dofsPerPoint() + N.numPoints() * N.dofsPerPoint());
  summary.set("free_particle_dofs", c.numFreeParticleDofs());
  summary.set("free_node_dofs", c.numFreeNodeDofs());
  summary.set("multipliers", c.numMultipliers());
  summary.set("free_dofs", c.numFreeParticleDofs() + c.numFreeNodeDofs() + c.numMultipliers());
  describeWaveSpeeds(scene, summary, modules);
  modules << "  coupled " << c.strategyName() << ": " << P.topology().numPoints() << " particles ("
          << c.numFreeParticleDofs() << " free dofs), " << N.topology().numPoints() << " nodes ("
          << c.numFreeNodeDofs() << " free dofs)";
  if (c.numMultipliers()) modules << ", " << c.numMultipliers() << " multipliers";
  modules << ", " << comm.getSize() << " rank(s)\n";
}

/// The same for a single module.
void describeSingle(const Run& run, const Comm& comm, io::RunSummary& summary, std::ostream& modules) {
  const auto& m = *run.model;
  summary.set("module", m.moduleName());
  summary.set(run.pointsKey, m.topology().numPoints());
  summary.set("dofs", m.numPoints() * m.dofsPerPoint());
  summary.set("free_dofs", static_cast<long long>(m.dofSplit().numGlobalFree()));
  summary.set("prescribed_dofs", static_cast<long long>(m.dofSplit().numGlobalPrescribed()));
  modules << "  module  " << m.moduleName() << ": " << m.topology().numPoints() << " " << run.pointsKey
          << ", " << m.dofSplit().numGlobalFree() << " free and " << m.dofSplit().numGlobalPrescribed()
          << " prescribed dofs, " << comm.getSize() << " rank(s)\n";
}

/// The summary's first entries (what is run), before the run; \p modules gets the console
/// line(s) saying what was built.
io::RunSummary describeRun(const Scene& scene, const Run& run, const Comm& comm, std::ostream& modules) {
  io::RunSummary summary;
  summary.set("scene", scene.file);
  summary.set("title", scene.title());
  summary.set("solver", scene.solverType);
  summary.set("solver_origin", run.own() ? run.own()->statistics().origin : std::string("Piro"));
  summary.set("ranks", static_cast<long long>(comm.getSize()));
  summary.set("estimated_memory_mib", scene.estimatedMemoryBytes / (1024.0 * 1024.0));
  if (run.restartedFrom >= 0) summary.set("restarted_from_step", run.restartedFrom);
  if (run.coupled)
    describeCoupled(scene, run, comm, summary, modules);
  else
    describeSingle(run, comm, summary, modules);
  io::RealizedTable::summarize(run.particlePoints(), summary);  // a heterogeneous chain's seed and ranges
  return summary;
}

/// Ends the progress line and lets the observer write its last step and close its files (for a
/// stopped run the VTK series say why); a file that cannot be written stops the run.
void finishOutputs(const Run& run, Outcome& outcome) {
  if (nonnull(run.progress)) run.progress->finish();
  // A stopped run's series say so (the .pvd files; the tables are the same either way).
  const std::string stopMessage =
      outcome.code == kExitSuccess ? std::string()
                                   : (outcome.message.empty() ? std::string("(see other ranks)") : outcome.message);
  try {  // collective: a failure on rank 0 is every rank's
    if (run.window) run.window->finish();
    if (run.coupled)
      run.coupledObserver->finish(stopMessage);
    else
      run.observer->finish(stopMessage);
  } catch (const std::exception& e) {
    outcome.stop(e);
  }
}

/// The solver's statistics and the final energies into the summary; returns the energy error.
double addResults(const Run& run, io::RunSummary& summary) {
  if (const auto* own = run.own()) {
    const auto& st = own->statistics();
    summary.set("steps", st.steps);
    summary.set("newton_iterations", st.newtonIterations);
    summary.set("max_newton_iterations_per_step", st.maxNewtonIterations);
    if (st.partitionedIterations) {
      summary.set("partitioned_iterations", st.partitionedIterations);
      summary.set("max_partitioned_iterations_per_step", st.maxPartitionedIterations);
    }
    std::string blocks;  // what each block's model evaluates
    for (size_t b = 0; b < st.partitionedBlocks.size(); ++b)
      blocks += (b ? "; block " : "block ") + std::to_string(b) + ": " + st.partitionedBlocks[b];
    if (!blocks.empty()) summary.set("partitioned_blocks", blocks);
    if (st.timeStep > 0) summary.set("time_step", st.timeStep);
    if (st.retries > 0) summary.set("retried_steps", st.retries);
    if (st.criticalTimeStep > 0) summary.set("critical_time_step", st.criticalTimeStep);
    if (!st.criticalStepMethod.empty()) summary.set("critical_step_method", st.criticalStepMethod);
    summary.set("final_time", st.finalTime);
    if (!st.lastResidualHistory.empty()) summary.set("last_residual_history", st.lastResidualHistory);
  }
  const auto& c = run.coupledObserver;
  const auto& o = run.observer;
  summary.set("kinetic_energy", run.coupled ? c->kineticEnergy() : o->lastEnergies().kinetic);
  summary.set("potential_energy", run.coupled ? c->potentialEnergy() : o->lastEnergies().potential);
  summary.set("external_work", run.coupled ? c->externalWork() : o->externalWork());
  if (run.coupled && run.coupled->handshakeDamping())  // energy.csv's damping_work at the end
    summary.set("damping_work", c->dampingWork());
  if (!run.coupled && run.model->hasHistory()) {  // breakable bonds: what broke, what was dissipated
    const CellKernel& k = run.model->kernel();
    if (!k.dissipationVariables().empty()) summary.set("dissipated_energy", o->lastEnergies().totalDissipated());
    if (k.failureVariable() >= 0)
      summary.set("failed_" + k.cellWord() + "s", o->lastEnergies().failedCells);
  }
  if (run.coupled) {  // the same for the coupled modules' cells (breakable bonds of the DE window)
    if (c->cellsDissipate()) summary.set("dissipated_energy", c->cellDissipation());
    const std::pair<const PhysicsModule*, const ChainEnergies*> modules[] = {
        {&run.coupled->particleModule(), &c->particleEnergies()}, {&run.coupled->continuumModule(), &c->nodeEnergies()}};
    for (const auto& [module, energies] : modules)
      if (module->kernel().failureVariable() >= 0)
        summary.set("failed_" + module->kernel().cellWord() + "s", energies->failedCells);
  }
  if (run.window) {
    run.window->summarize(summary);
    summary.set("window_energy", c->windowEnergy());
  }
  const double energyError = run.coupled ? c->maxRelativeEnergyError() : o->maxRelativeEnergyError();
  summary.set("max_relative_energy_error", energyError);
  return energyError;
}

/// What became of the plots: the image, or why there is none.
struct PlotNotes {
  std::string plot, energyPlot;
  std::vector<std::string> bodies;  ///< per striking body (PointDescription::bodies): its plot
};

/// Draws one plot from the tables just written (rank 0; a missing gnuplot or a failed drawing is
/// a note, not a failure) and records the note in the summary under \p key.
template <class Draw>
std::string drawPlot(bool wanted, bool root, const char* key, const char* image, const Draw& draw,
                     io::RunSummary& summary) {
  std::string note;
  if (!root || !wanted) return note;
  if (!io::Gnuplot::available()) {
    note = "skipped: gnuplot not found (./tools/dev install installs it)";
  } else {
    try {
      draw();
      note = image;
    } catch (const std::exception& e) {
      note = std::string("failed: ") + e.what();
    }
  }
  summary.set(key, note);
  return note;
}

PlotNotes drawPlots(const Scene& scene, const Run& run, bool root, io::RunSummary& summary) {
  const std::string title = scene.title();
  PlotNotes notes;
  notes.plot = drawPlot(scene.plot, root, "plot", io::DisplacementPlot::kImageFile,
                        [&] { io::DisplacementPlot(scene.outDir, title).write(); }, summary);
  notes.energyPlot = drawPlot(scene.energyPlot, root, "energy_plot", io::EnergyPlot::kImageFile,
                              [&] { io::EnergyPlot(scene.outDir, title).write(); }, summary);
  // A striking body's force-time and force-displacement record (the DE striker), with Plot.
  for (const auto& body : run.particlePoints().bodies) {
    const std::string image = io::BodyPlot::imageFile(body.name), key = body.name + "_plot";
    notes.bodies.push_back(drawPlot(scene.plot, root, key.c_str(), image.c_str(),
                                    [&] { io::BodyPlot(scene.outDir, title, body.name).write(); }, summary));
  }
  return notes;
}

/// What the run cost: the wall time since \p start and the peak resident memory (getrusage: KiB
/// on Linux) of the largest rank and of all ranks. Collective.
void addCost(std::chrono::steady_clock::time_point start, const Comm& comm, io::RunSummary& summary) {
  summary.set("wall_time_s", std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  struct rusage usage {};
  ::getrusage(RUSAGE_SELF, &usage);
  const double mib = static_cast<double>(usage.ru_maxrss) / 1024.0;
  double maxMib = 0.0, sumMib = 0.0;
  Teuchos::reduceAll<int, double>(comm, Teuchos::REDUCE_MAX, mib, Teuchos::outArg(maxMib));
  Teuchos::reduceAll<int, double>(comm, Teuchos::REDUCE_SUM, mib, Teuchos::outArg(sumMib));
  summary.set("peak_memory_mib", maxMib);
  summary.set("peak_memory_mib_all_ranks", sumMib);
}

/// How it ended into the summary, then summary.json written by rank 0 (a failure stops the run,
/// on every rank).
void writeSummary(io::RunSummary& summary, const Scene& scene, const Comm& comm, Outcome& outcome) {
  summary.set("status", outcome.code == kExitSuccess ? "completed"
                       : outcome.code > kExitInterruptedBase ? "interrupted" : "stopped");
  if (outcome.code != kExitSuccess) summary.set("message", outcome.message);
  try {
    onRankZero(comm, [&] { summary.write(scene.outDir + "/summary.json"); });
  } catch (const std::exception& e) {
    outcome.stop(e);
  }
}

/// Everything the report needs besides the scene, the run and how it ended.
struct ReportLines {
  std::string modules;  ///< what was built (describeRun())
  double energyError = 0.0;
  PlotNotes plots;
};

/// The console lines of a run (rank 0): on stdout if it completed, else on stderr with the reason.
void printReport(const Scene& scene, const Run& run, const Outcome& outcome, const ReportLines& lines) {
  std::ostream& os = outcome.code == kExitSuccess ? std::cout : std::cerr;
  const auto* own = run.own();
  os << "grainbridge: " << scene.title() << "\n"
     << lines.modules << "  solver  " << scene.solverType << " (" << (own ? own->statistics().origin : "Piro") << ")";
  if (run.coupled) os << ", " << run.solution;
  if (own) {
    const auto& st = own->statistics();
    os << ", " << st.steps << " steps";
    if (st.newtonIterations) os << ", " << st.newtonIterations << " Newton iterations";
    if (st.partitionedIterations) os << ", " << st.partitionedIterations << " block iterations";
    if (st.criticalTimeStep > 0)
      os << "\n  critical time step " << std::setprecision(6) << st.criticalTimeStep << " s ("
         << st.criticalStepMethod << "), time step " << st.timeStep << " s";
  }
  // Breakable bonds: the balance counts the dissipated energy D (friction, breaks).
  // The handshake damping: its work W_damp (FineScaleDamping).
  const bool dissipates = (!run.coupled && !run.model->kernel().dissipationVariables().empty()) ||
                          (run.coupled && (run.coupled->handshakeDamping() || run.coupledObserver->cellsDissipate()));
  os << "\n  energy  |T + U " << (dissipates ? "+ D " : "") << "- W_ext " << (run.window ? "- E_x " : "")
     << "- E_0| / max(T + U) = " << std::setprecision(3) << lines.energyError << "\n";
  if (run.window) os << run.window->describe();
  os << "  outputs " << scene.outDir << "/{" << run.tables << ", energy.csv, summary.json}\n";
  if (scene.plot) os << "  plot    " << lines.plots.plot << "\n";
  if (scene.energyPlot) os << "  energy plot " << lines.plots.energyPlot << "\n";
  for (const auto& note : lines.plots.bodies)
    if (scene.plot) os << "  body plot " << note << "\n";
  if (outcome.code != kExitSuccess)
    os << "grainbridge: run " << (outcome.code > kExitInterruptedBase ? "interrupted" : "stopped") << ": "
       << outcome.message << "\n";
}

/// The parameters the scene gave that the run never read (a solver's sublist the solver type does
/// not use, a Function's Frequency under another Type, ...): in summary.json, and a warning on
/// stderr unless --quiet (docs/scenes.md, "Unused parameters"). After the run, since solvers read
/// some settings only when they start.
void reportUnused(const Scene& scene, const Arguments& args, bool root, io::RunSummary& summary) {
  const std::vector<std::string> unused = unusedParameters(*scene.list, scene.given);
  summary.set("unused_parameters", unused);
  if (!root || args.quiet || unused.empty()) return;
  std::string text = "grainbridge: warning: " + std::to_string(unused.size()) +
                     " parameter(s) of the scene were not used by this run:";
  for (const auto& u : unused) text += "\n  " + u;
  std::cerr << text + "\n";  // one write: not interleaved with stdout's lines
}

/// After the solve: the last outputs, the plots, summary.json and the console lines; returns the
/// exit code (a failure to write the outputs turns 0 into 3).
int report(const Scene& scene, const Arguments& args, const Run& run, Outcome outcome, io::RunSummary summary,
           ReportLines lines, std::chrono::steady_clock::time_point start, const Comm& comm) {
  const bool root = comm.getRank() == 0;
  finishOutputs(run, outcome);
  try {  // a heterogeneous chain's realized values (a pure function of the scene: a restart writes the same)
    onRankZero(comm, [&] { io::RealizedTable::write(run.particlePoints(), scene.outDir); });
  } catch (const std::exception& e) {
    outcome.stop(e);
  }
  lines.energyError = addResults(run, summary);
  lines.plots = drawPlots(scene, run, root, summary);
  reportUnused(scene, args, root, summary);
  addCost(start, comm, summary);
  writeSummary(summary, scene, comm, outcome);
  if (root && !(args.quiet && outcome.code == kExitSuccess)) printReport(scene, run, outcome, lines);
  return outcome.code;
}

}  // namespace

int SceneRunner::main(int argc, char** argv) {
  auto comm = Tpetra::getDefaultComm();
  const bool root = comm->getRank() == 0;
  const auto start = std::chrono::steady_clock::now();
  Arguments args;
  try {
    args = parse(argc, argv);
  } catch (const InputError& e) {
    if (root) std::cerr << "grainbridge: " << e.what() << "\n\n" << usage();
    return kExitInputError;
  }
  if (args.help) {
    if (root) std::cout << usage();
    return kExitSuccess;
  }
  // Build: everything is validated before anything is written.
  Scene scene;
  Run run;
  try {
    scene = readScene(args);
    const RunSizeEstimate estimate(*scene.list, scene.solverType, comm->getSize());
    scene.estimatedMemoryBytes = estimate.memoryBytes();
    if (!args.allowLarge) estimate.check();
    run = buildRun(scene, args, comm);
  } catch (const std::bad_alloc&) {
    if (root)
      std::cerr << "grainbridge: input error: ran out of memory while building the run (estimated "
                << scene.estimatedMemoryBytes / (1024.0 * 1024.0 * 1024.0)
                << " GiB for the whole job, docs/performance.md section 6): fewer particles, elements or "
                   "steps, or more memory / ranks\n";
    return kExitInputError;
  } catch (const std::exception& e) {
    if (root) std::cerr << "grainbridge: input error: " << e.what() << "\n";
    return kExitInputError;
  }
  // Run, then report. Our solvers stop at a step end on SIGINT / SIGTERM; Piro's own ones do not
  // look, so for them the signals keep their default action.
  if (run.own()) StopRequest::install();
  std::ostringstream modules;
  io::RunSummary summary = describeRun(scene, run, *comm, modules);
  const Outcome outcome = execute(run, *comm);
  if (outcome.code == kExitInputError) return refuse(outcome, run, root);
  return report(scene, args, run, outcome, std::move(summary), {modules.str(), 0.0, {}}, start, *comm);
}

}  // namespace grainbridge::app
