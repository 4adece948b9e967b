#include "grainbridge/io/DisplacementPlot.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#include "grainbridge/core/Errors.hpp"
#include "grainbridge/io/DisplacementPlotTemplate.hpp"  // generated from tools/displacement.gp

extern char** environ;

namespace grainbridge::io {

namespace fs = std::filesystem;

namespace {

constexpr const char* kParticleTable = "particles.csv";
constexpr const char* kNodeTable = "nodes.csv";
constexpr const char* kParticleHeader = "step,time,id,x0,qx,qy,omega,fx,fy,moment,role";
constexpr const char* kNodeHeader = "step,time,id,x0,u,v,theta,fu,fv,ftheta,role";

/// A gnuplot single-quoted string literal of \p s: ' doubled, line breaks as spaces.
std::string gnuplotQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'')
      out += "''";
    else if (c == '\n' || c == '\r')
      out += ' ';
    else
      out += c;
  }
  return out + "'";
}

/// True if \p dir/\p name exists; then checks that it is a point table of a run: the header
/// \p header and at least one row (InputError otherwise).
bool checkTable(const fs::path& dir, const char* name, const char* header) {
  const fs::path path = dir / name;
  std::error_code ec;
  if (!fs::exists(path, ec)) return false;
  std::ifstream in(path);
  if (!in) throw InputError("displacement plot: cannot read " + path.string());
  std::string first, row;
  std::getline(in, first);
  if (!first.empty() && first.back() == '\r') first.pop_back();
  if (first != header)
    throw InputError("displacement plot: " + path.string() + " is not a point table of a run: header '" +
                     first + "', expected '" + header + "'");
  while (std::getline(in, row))
    if (row.find_first_not_of(" \t\r") != std::string::npos) return true;
  throw InputError("displacement plot: " + path.string() + " has a header but no rows");
}

std::string readAll(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

/// The last \p maxLines non-empty lines of \p text.
std::string tail(const std::string& text, size_t maxLines) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (line.find_first_not_of(" \t\r") != std::string::npos) lines.push_back(line);
  std::string out;
  for (size_t i = lines.size() > maxLines ? lines.size() - maxLines : 0; i < lines.size(); ++i)
    out += (out.empty() ? "" : "\n") + lines[i];
  return out.empty() ? "(no output)" : out;
}

}  // namespace

DisplacementPlot::DisplacementPlot(std::string directory, std::string title)
    : directory_(std::move(directory)), title_(std::move(title)) {}

std::string DisplacementPlot::gnuplotPath() {
  const char* env = std::getenv("PATH");
  const std::string path = env ? env : "";
  size_t begin = 0;
  while (begin <= path.size()) {
    size_t end = path.find(':', begin);
    if (end == std::string::npos) end = path.size();
    const std::string dir = end > begin ? path.substr(begin, end - begin) : ".";  // "" means "."
    const std::string candidate = dir + "/gnuplot";
    struct stat st;
    if (::stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(candidate.c_str(), X_OK) == 0)
      return candidate;
    begin = end + 1;
  }
  return "";
}

bool DisplacementPlot::available() { return !gnuplotPath().empty(); }

std::string DisplacementPlot::script() const {
  const fs::path dir(directory_);
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InputError("displacement plot: output directory '" + directory_ + "' does not exist");
  const bool particles = checkTable(dir, kParticleTable, kParticleHeader);
  const bool nodes = checkTable(dir, kNodeTable, kNodeHeader);
  if (!particles && !nodes)
    throw InputError("displacement plot: '" + directory_ + "' has neither " + kParticleTable + " nor " +
                     kNodeTable + ", nothing to plot");

  std::ostringstream os;
  os << "# " << kScriptFile << ": written by grainbridge (grainbridge::io::DisplacementPlot) from the\n"
     << "# template tools/displacement.gp. Edit and re-run it in this directory: gnuplot " << kScriptFile
     << "\n"
     << "title = " << gnuplotQuote(title_) << "\n"
     << "particles = '" << (particles ? kParticleTable : "") << "'\n"
     << "nodes = '" << (nodes ? kNodeTable : "") << "'\n"
     << "output = '" << kImageFile << "'\n\n"
     << kDisplacementPlotTemplate;
  return os.str();
}

std::string DisplacementPlot::write() const {
  const std::string text = script();  // InputError before anything is written
  const std::string gnuplot = gnuplotPath();
  if (gnuplot.empty())
    throw RunError("displacement plot: gnuplot not found on PATH (Debian: apt-get install gnuplot-nox); "
                   "no " + std::string(kImageFile) + " written");

  const fs::path dir = fs::absolute(fs::path(directory_));
  const fs::path image = dir / kImageFile, log = dir / kLogFile, scriptPath = dir / kScriptFile;
  std::error_code ec;
  for (const char* stale : {kImageFile, kParticleData, kNodeData, kLogFile}) fs::remove(dir / stale, ec);
  {
    std::ofstream out(scriptPath);
    out << text;
    out.close();
    if (!out) throw RunError("displacement plot: cannot write " + scriptPath.string());
  }

  // gnuplot -e "cd '<dir>'" displacement.gp, stdin from /dev/null, stdout and stderr to the log.
  // posix_spawn rather than system(): no shell to quote for, and no fork() of an MPI process.
  const std::string cd = "cd " + gnuplotQuote(dir.string());
  std::vector<std::string> args = {gnuplot, "-e", cd, kScriptFile};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, gnuplot.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0)
    throw RunError("displacement plot: cannot start " + gnuplot + ": " + std::strerror(spawned));
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR)
      throw RunError("displacement plot: lost gnuplot (" + gnuplot + "): " + std::strerror(errno));
  }

  const std::string output = readAll(log);
  const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (!ok) {
    fs::remove(image, ec);  // a half-drawn page would look like a plot
    const std::string how = WIFEXITED(status) ? "exited with status " + std::to_string(WEXITSTATUS(status))
                                              : "was killed by signal " + std::to_string(WTERMSIG(status));
    throw RunError("displacement plot: gnuplot " + how + " on " + scriptPath.string() + " (output in " +
                   log.string() + "):\n" + tail(output, 12));
  }
  if (!fs::exists(image, ec) || fs::file_size(image, ec) == 0)
    throw RunError("displacement plot: gnuplot ran " + scriptPath.string() + " but wrote no " +
                   image.string() + ":\n" + tail(output, 12));
  fs::remove(log, ec);  // only warnings (e.g. a constant axis range) when it succeeded
  return image.string();
}

}  // namespace grainbridge::io
