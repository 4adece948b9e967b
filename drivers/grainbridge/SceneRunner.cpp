#include "SceneRunner.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <vector>

#include <Teuchos_Array.hpp>

#include <Teuchos_XMLParameterListHelpers.hpp>
#include <Tpetra_Core.hpp>

#include "grainbridge/core/BoundaryConditions.hpp"
#include "grainbridge/core/Errors.hpp"
#include "grainbridge/core/ParameterChecks.hpp"
#include "grainbridge/core/RankZero.hpp"
#include "grainbridge/core/StrictXmlSceneReader.hpp"
#include "grainbridge/coupling/CoupledModelEvaluator.hpp"
#include "grainbridge/dem/ParticleChainModel.hpp"
#include "grainbridge/micropolar/MicropolarBeamModel.hpp"
#include "grainbridge/io/ChainOutputObserver.hpp"
#include "grainbridge/io/CoupledOutputObserver.hpp"
#include "grainbridge/io/DisplacementPlot.hpp"
#include "grainbridge/io/EnergyPlot.hpp"
#include "grainbridge/io/Gnuplot.hpp"
#include "grainbridge/io/ProgressObserver.hpp"
#include "grainbridge/io/RunSummary.hpp"
#include "grainbridge/solvers/PartitionedSolver.hpp"
#include "grainbridge/solvers/PiroStyleSolver.hpp"
#include "grainbridge/solvers/SolverFactory.hpp"

namespace grainbridge::app {
namespace fs = std::filesystem;

std::string SceneRunner::usage() {
  return "usage: grainbridge SCENE.xml [--output DIR] [--set PATH=VALUE]... [--quiet | --verbose]\n"
         "       grainbridge --help\n"
         "       grainbridge --print-parameters   (the scene reference, docs/input-reference.md)\n\n"
         "Runs the scene SCENE.xml (a Teuchos XML ParameterList, see input/ and docs/scenes.md).\n"
         "Outputs go to DIR, else to the scene's Output -> Directory, else to out/<scene name>:\n"
         "  particles.csv  step,time,id,x0,qx,qy,omega,fx,fy,moment,role   (Discrete Elements)\n"
         "  nodes.csv      step,time,id,x0,u,v,theta,fu,fv,ftheta,role     (Micropolar Continuum)\n"
         "  energy.csv     step,time,kinetic,potential,external_work,total  (coupled: and the\n"
         "                 DE, FE, overlap and constraint parts)\n"
         "  displacement.png  u, v, theta against x, particles and nodes (Output -> Plot)\n"
         "  energy.png     T, U, W_ext and their balance against time (Output -> Energy Plot)\n"
         "  particles.pvd, nodes.pvd, vtk/*.vtu  the same steps for ParaView (Output -> VTK)\n"
         "  summary.json   scene, solver, dofs, steps, Newton iterations, wall time, status\n"
         "--set PATH=VALUE overrides one scene parameter, e.g.\n"
         "  --set \"Discrete Elements/Bond/Initial Overlap=1e-6\" --set \"Piro/Load Stepping/Number of Steps=10\"\n"
         "  (PATH from the top of the scene with '/' between sublists; the value is parsed with the\n"
         "  parameter's type and validated like the file).\n"
         "--quiet: no progress and no summary (errors are still reported); --verbose: also the\n"
         "  Newton residuals of every solve. On a terminal a progress line shows step, time and the\n"
         "  estimated time left; otherwise one log line per 10 % of the run.\n"
         "Exit codes: 0 done, 2 bad input (message names the parameter), 3 run stopped.\n"
         "Run in parallel with: mpirun -np N grainbridge SCENE.xml\n";
}

Teuchos::RCP<const Teuchos::ParameterList> SceneRunner::getValidParameters() {
  auto valid = Teuchos::rcp(new Teuchos::ParameterList("grainbridge"));
  valid->set("Title", "", "One line saying what the scene models");
  valid->sublist("Discrete Elements", false, "The DE chain module (see ParticleChain)")
      .disableRecursiveValidation();
  valid->sublist("Micropolar Continuum", false, "The micropolar FE module (see MicropolarBeamModel)")
      .disableRecursiveValidation();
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
  return valid;
}

Teuchos::RCP<const Teuchos::ParameterList> SceneRunner::getAllValidParameters() {
  auto all = Teuchos::rcp(new Teuchos::ParameterList(*getValidParameters()));
  Teuchos::ParameterList& de = all->sublist("Discrete Elements");
  de.setParameters(*dem::ParticleChain::getValidParameters());
  de.sublist("Boundary Conditions").sublist("<any name>").setParameters(
      *BoundaryConditionSet::getValidConditionParameters("Particles"));
  Teuchos::ParameterList& fe = all->sublist("Micropolar Continuum");
  fe.setParameters(*micropolar::MicropolarBeamModel::getValidParameters());
  fe.sublist("Boundary Conditions").sublist("<any name>").setParameters(
      *BoundaryConditionSet::getValidConditionParameters("Nodes"));
  Teuchos::ParameterList& coupling = all->sublist("Coupling");
  coupling.setParameters(*coupling::CoupledModelEvaluator::getValidParameters());
  coupling.sublist("Partitioned").setParameters(*solvers::PartitionedSolver::getValidParameters());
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

struct Arguments {
  std::string scene, output;
  std::vector<std::string> overrides;  ///< PATH=VALUE of every --set
  bool help = false, quiet = false, verbose = false;
};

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
    valid = valid && valid->isSublist(parts[i]) ? &valid->sublist(parts[i]) : nullptr;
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

/// Makes \p dir the output directory (on one rank): creates it if it does not exist and says
/// whether it did. Bad input (InputError naming \p dir) if it, or a path above it, is not a
/// directory, or it cannot be created or written into.
bool prepareOutputDirectory(const std::string& dir) {
  const fs::path path(dir);
  std::error_code error;
  if (fs::exists(path, error)) {
    if (!fs::is_directory(path, error)) throw InputError("output directory " + dir + " is not a directory");
    if (::access(dir.c_str(), W_OK | X_OK) != 0) throw InputError("output directory " + dir + " is not writable");
    return false;
  }
  for (fs::path above = path.parent_path(); !above.empty(); above = above.parent_path()) {
    if (fs::exists(above, error)) {
      if (!fs::is_directory(above, error))
        throw InputError("output directory " + dir + " cannot be created: " + above.string() +
                         " is not a directory");
      break;
    }
    if (above == above.parent_path()) break;
  }
  fs::create_directories(path, error);
  if (error) throw InputError("output directory " + dir + " cannot be created: " + error.message());
  return true;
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
    } else if (s == "--set") {
      if (i + 1 >= argc) throw InputError("--set needs PATH=VALUE");
      a.overrides.push_back(argv[++i]);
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
  return a;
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

  // ---- Input: everything is validated before anything is written.
  Teuchos::RCP<Teuchos::ParameterList> scene;
  Teuchos::RCP<MechanicsModelEvaluator> model;                 // one module
  Teuchos::RCP<coupling::CoupledModelEvaluator> coupled;       // both, coupled
  std::string pointsKey = "particles", tables;
  Teuchos::RCP<io::ChainOutputObserver> observer;
  Teuchos::RCP<io::CoupledOutputObserver> coupledObserver;
  Teuchos::RCP<io::ProgressObserver> progress;
  std::ostringstream nullStream;  // the progress of ranks > 0 goes nowhere
  Teuchos::RCP<Thyra::ResponseOnlyModelEvaluatorBase<double>> solver;
  std::string outDir, solution = "Monolithic", solverType;
  bool createdOutDir = false, plot = true, energyPlot = false, vtk = false;
  try {
    if (!fs::exists(args.scene)) throw InputError("scene file " + args.scene + " does not exist");
    scene = StrictXmlSceneReader().readFile(args.scene);  // whole values, no name twice
    for (const auto& o : args.overrides) applyOverride(*scene, o);
    nameByPath(*scene, "grainbridge");
    validateAndSetDefaults(*scene, *getValidParameters());
    const int interval = getIntInRange(scene->sublist("Output"), "Interval", 1, 1 << 30);
    plot = scene->sublist("Output").get<bool>("Plot");
    energyPlot = scene->sublist("Output").get<bool>("Energy Plot");
    vtk = scene->sublist("Output").get<bool>("VTK");
    auto present = [&](const char* name) {
      return scene->isSublist(name) && scene->sublist(name).numParams() > 0;
    };
    const bool de = present("Discrete Elements"), fe = present("Micropolar Continuum"),
               couple = present("Coupling");
    if (!de && !fe)
      throw InputError("the scene has no module: add a \"Discrete Elements\" or a "
                       "\"Micropolar Continuum\" sublist");
    if (de && fe && !couple)
      throw InputError("the scene has both \"Discrete Elements\" and \"Micropolar Continuum\" but no "
                       "\"Coupling\" sublist saying how to couple them (see docs/scenes.md)");
    if (couple && !(de && fe))
      throw InputError("the scene has a \"Coupling\" sublist but only one module: coupling needs both "
                       "\"Discrete Elements\" and \"Micropolar Continuum\"");
    outDir = !args.output.empty() ? args.output : scene->sublist("Output").get<std::string>("Directory");
    if (outDir.empty()) outDir = "out/" + fs::path(args.scene).stem().string();
    auto piro = Teuchos::sublist(scene, "Piro");
    // As the solvers read it (the partitioned solver does not fill in the default).
    solverType = piro->isParameter("Solver Type") ? piro->get<std::string>("Solver Type") : "NOX";
    const std::string& type = solverType;
    const bool explicitSolver = type == "Central Difference" || type == "Velocity Verlet";
    if (args.verbose && !explicitSolver) piro->sublist("Newton").set("Print Iterations", true);
    // The run's observer, wrapped in a progress line (rank 0 prints) unless --quiet. Under
    // mpirun stdout is a forwarded pseudo-terminal even when the output is piped: plain lines.
    const bool interactive = isatty(STDOUT_FILENO) && !std::getenv("OMPI_COMM_WORLD_SIZE") &&
                             !std::getenv("PMI_SIZE");
    // Its end time is the solver's, read once the solver has validated its parameters (and filled
    // in their defaults): nothing but a validator writes a default into the scene.
    auto withProgress = [&](const Teuchos::RCP<Piro::ObserverBase<double>>& inner) -> Teuchos::RCP<Piro::ObserverBase<double>> {
      if (args.quiet) return inner;
      progress = Teuchos::rcp(new io::ProgressObserver(inner, 1.0, root ? std::cout : nullStream,
                                                       root && interactive));
      return progress;
    };
    if (couple) {
      coupled = Teuchos::rcp(new coupling::CoupledModelEvaluator(
          scene->sublist("Discrete Elements"), scene->sublist("Micropolar Continuum"),
          scene->sublist("Coupling"), comm));
      coupledObserver = Teuchos::rcp(new io::CoupledOutputObserver(coupled, outDir, interval, vtk));
      solution = scene->sublist("Coupling").get<std::string>("Solution");
      if (solution == "Partitioned") {
          if (type != "NOX")
          throw InputError("grainbridge->Coupling->Solution = Partitioned solves static problems: it "
                           "needs grainbridge->Piro->Solver Type = NOX, not \"" + type + "\"");
        solver = Teuchos::rcp(new solvers::PartitionedSolver(
            piro, Teuchos::sublist(Teuchos::sublist(scene, "Coupling"), "Partitioned"), coupled,
            coupled->blocks(), withProgress(coupledObserver)));
      } else {
        solver = solvers::SolverFactory().createSolver(piro, coupled, withProgress(coupledObserver));
      }
      tables = vtk ? "particles.csv, nodes.csv, particles.pvd, nodes.pvd, vtk/" : "particles.csv, nodes.csv";
    } else {
      io::PointTableLayout layout;
      if (de) {
        model = Teuchos::rcp(new dem::ParticleChainModel(scene->sublist("Discrete Elements"), comm));
        layout = {"particles.csv", {"qx", "qy", "omega"}, {"fx", "fy", "moment"}};
      } else {
        model = Teuchos::rcp(new micropolar::MicropolarBeamModel(scene->sublist("Micropolar Continuum"), comm));
        layout = {"nodes.csv", {"u", "v", "theta"}, {"fu", "fv", "ftheta"}};
        pointsKey = "nodes";
      }
      tables = layout.fileName;
      if (vtk) tables += ", " + pointsKey + ".pvd, vtk/";
      observer = Teuchos::rcp(new io::ChainOutputObserver(model, outDir, layout, interval, vtk));
      solver = solvers::SolverFactory().createSolver(piro, model, withProgress(observer));
    }
    if (nonnull(progress)) progress->setFinalTime(validatedFinalTime(*piro, type));
    // Rank 0 makes the directory; every rank learns whether it could (a refusal is every rank's).
    onRankZero(*comm, [&] { createdOutDir = prepareOutputDirectory(outDir); });
  } catch (const std::exception& e) {
    if (root) std::cerr << "grainbridge: input error: " << e.what() << "\n";
    return kExitInputError;
  }

  // ---- Run.
  const auto* own = dynamic_cast<const solvers::PiroStyleSolver*>(solver.get());
  io::RunSummary summary;
  summary.set("scene", args.scene);
  summary.set("title", scene->get<std::string>("Title"));
  summary.set("solver", solverType);
  summary.set("solver_origin", own ? own->statistics().origin : std::string("Piro"));
  summary.set("ranks", static_cast<long long>(comm->getSize()));
  std::ostringstream modules;  // the console line(s) saying what was built
  if (coupled) {
    const auto& P = coupled->particleModule();
    const auto& N = coupled->continuumModule();
    summary.set("module", std::string("Coupled"));
    summary.set("modules", std::string(P.moduleName() + " + " + N.moduleName()));
    summary.set("strategy", coupled->strategyName());
    summary.set("continuum_calibration", scene->sublist("Coupling").get<std::string>("Continuum Calibration"));
    summary.set("solution", solution);
    summary.set("particles", P.topology().numPoints());
    summary.set("nodes", N.topology().numPoints());
    summary.set("dofs", static_cast<long long>((P.topology().numPoints() + N.topology().numPoints()) * kDofsPerPoint));
    summary.set("free_particle_dofs", coupled->numFreeParticleDofs());
    summary.set("free_node_dofs", coupled->numFreeNodeDofs());
    summary.set("multipliers", coupled->numMultipliers());
    summary.set("free_dofs", coupled->numFreeParticleDofs() + coupled->numFreeNodeDofs() + coupled->numMultipliers());
    modules << "  coupled " << coupled->strategyName() << ": " << P.topology().numPoints() << " particles ("
            << coupled->numFreeParticleDofs() << " free dofs), " << N.topology().numPoints() << " nodes ("
            << coupled->numFreeNodeDofs() << " free dofs)";
    if (coupled->numMultipliers()) modules << ", " << coupled->numMultipliers() << " multipliers";
    modules << ", " << comm->getSize() << " rank(s)\n";
  } else {
    summary.set("module", model->moduleName());
    summary.set(pointsKey, model->topology().numPoints());
    summary.set("dofs", static_cast<long long>(model->topology().numPoints() * kDofsPerPoint));
    summary.set("free_dofs", static_cast<long long>(model->dofSplit().numGlobalFree()));
    summary.set("prescribed_dofs", static_cast<long long>(model->dofSplit().numGlobalPrescribed()));
    modules << "  module  " << model->moduleName() << ": " << model->topology().numPoints() << " "
            << pointsKey << ", " << model->dofSplit().numGlobalFree() << " free and "
            << model->dofSplit().numGlobalPrescribed() << " prescribed dofs, " << comm->getSize()
            << " rank(s)\n";
  }
  int code = kExitSuccess;
  std::string message;
  try {
    auto in = solver->createInArgs();
    auto out = solver->createOutArgs();
    solver->evalModel(in, out);
  } catch (const InputError& e) {
    code = kExitInputError;
    message = e.what();
  } catch (const std::exception& e) {
    code = kExitRunError;
    // Name the step that failed: the solver's statistics count the completed ones.
    message = own ? "in step " + std::to_string(own->statistics().steps + 1) + ": " + e.what()
                  : std::string(e.what());
  }
  int worst = 0;
  Teuchos::reduceAll<int, int>(*comm, Teuchos::REDUCE_MAX, code, Teuchos::outArg(worst));
  code = worst;
  if (code == kExitInputError) {
    // Refused before the first step (e.g. an unstable time step): leave nothing behind.
    if (root) {
      std::cerr << "grainbridge: input error: " << (message.empty() ? "(see other ranks)" : message) << "\n";
      std::error_code error;
      if (createdOutDir && fs::is_empty(outDir, error)) fs::remove(outDir, error);
    }
    return code;
  }
  if (nonnull(progress)) progress->finish();
  double T = 0, U = 0, W = 0, energyError = 0;
  // A stopped run's series say so (the .pvd files; the tables are the same either way).
  const std::string stopMessage =
      code == kExitSuccess ? std::string() : (message.empty() ? std::string("(see other ranks)") : message);
  // A file that cannot be written at the end stops the run too (on every rank: finish() is
  // collective).
  const auto stopWith = [&](const std::exception& e) {
    message = code == kExitSuccess ? std::string(e.what()) : message + "; then: " + e.what();
    code = kExitRunError;
  };
  try {
    if (coupled)
      coupledObserver->finish(stopMessage);
    else
      observer->finish(stopMessage);
  } catch (const std::exception& e) {
    stopWith(e);
  }
  if (coupled) {
    T = coupledObserver->kineticEnergy();
    U = coupledObserver->potentialEnergy();
    W = coupledObserver->externalWork();
    energyError = coupledObserver->maxRelativeEnergyError();
  } else {
    T = observer->lastEnergies().kinetic;
    U = observer->lastEnergies().potential;
    W = observer->externalWork();
    energyError = observer->maxRelativeEnergyError();
  }
  if (own) {
    const auto& st = own->statistics();
    summary.set("steps", st.steps);
    summary.set("newton_iterations", st.newtonIterations);
    summary.set("max_newton_iterations_per_step", st.maxNewtonIterations);
    if (st.partitionedIterations) {
      summary.set("partitioned_iterations", st.partitionedIterations);
      summary.set("max_partitioned_iterations_per_step", st.maxPartitionedIterations);
    }
    if (st.timeStep > 0) summary.set("time_step", st.timeStep);
    if (st.criticalTimeStep > 0) summary.set("critical_time_step", st.criticalTimeStep);
    if (!st.criticalStepMethod.empty()) summary.set("critical_step_method", st.criticalStepMethod);
    summary.set("final_time", st.finalTime);
    if (!st.lastResidualHistory.empty()) summary.set("last_residual_history", st.lastResidualHistory);
  }
  summary.set("kinetic_energy", T);
  summary.set("potential_energy", U);
  summary.set("external_work", W);
  summary.set("max_relative_energy_error", energyError);
  // The plots, from the tables just written (rank 0; a missing gnuplot is a note, not a failure).
  const auto drawPlot = [&](bool wanted, const char* key, const char* image, const auto& draw) {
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
  };
  const std::string title = scene->get<std::string>("Title");
  const std::string plotNote = drawPlot(plot, "plot", io::DisplacementPlot::kImageFile,
                                        [&] { io::DisplacementPlot(outDir, title).write(); });
  const std::string energyPlotNote = drawPlot(energyPlot, "energy_plot", io::EnergyPlot::kImageFile,
                                              [&] { io::EnergyPlot(outDir, title).write(); });
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  summary.set("wall_time_s", wall);
  {
    // Peak resident memory of the run (getrusage: KiB on Linux), the largest rank and all ranks.
    struct rusage usage {};
    ::getrusage(RUSAGE_SELF, &usage);
    const double mib = static_cast<double>(usage.ru_maxrss) / 1024.0;
    double maxMib = 0.0, sumMib = 0.0;
    Teuchos::reduceAll<int, double>(*comm, Teuchos::REDUCE_MAX, mib, Teuchos::outArg(maxMib));
    Teuchos::reduceAll<int, double>(*comm, Teuchos::REDUCE_SUM, mib, Teuchos::outArg(sumMib));
    summary.set("peak_memory_mib", maxMib);
    summary.set("peak_memory_mib_all_ranks", sumMib);
  }
  summary.set("status", code == kExitSuccess ? "completed" : "stopped");
  if (code != kExitSuccess) summary.set("message", message);
  try {
    onRankZero(*comm, [&] { summary.write(outDir + "/summary.json"); });
  } catch (const std::exception& e) {
    stopWith(e);
  }
  if (root && !(args.quiet && code == kExitSuccess)) {
    std::ostream& os = code == kExitSuccess ? std::cout : std::cerr;
    os << "grainbridge: " << scene->get<std::string>("Title") << "\n"
       << modules.str()
       << "  solver  " << solverType << " (" << (own ? own->statistics().origin : "Piro") << ")";
    if (coupled) os << ", " << solution;
    if (own) {
      const auto& st = own->statistics();
      os << ", " << st.steps << " steps";
      if (st.newtonIterations) os << ", " << st.newtonIterations << " Newton iterations";
      if (st.partitionedIterations) os << ", " << st.partitionedIterations << " block iterations";
      if (st.criticalTimeStep > 0)
        os << "\n  critical time step " << std::setprecision(6) << st.criticalTimeStep << " s ("
           << st.criticalStepMethod << "), time step " << st.timeStep << " s";
    }
    os << "\n  energy  |T + U - W_ext - E_0| / max(T + U) = " << std::setprecision(3) << energyError << "\n"
       << "  outputs " << outDir << "/{" << tables << ", energy.csv, summary.json}\n";
    if (plot) os << "  plot    " << plotNote << "\n";
    if (energyPlot) os << "  energy plot " << energyPlotNote << "\n";
    if (code != kExitSuccess) os << "grainbridge: run stopped: " << message << "\n";
  }
  return code;
}

}  // namespace grainbridge::app
