#include "grainbridge/io/VtkPointSetWriter.hpp"

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "grainbridge/core/Checkpoint.hpp"
#include "grainbridge/core/Errors.hpp"
#include "grainbridge/core/Types.hpp"
#include "grainbridge/io/OutputFile.hpp"

namespace grainbridge::io {
namespace fs = std::filesystem;

namespace {

/// A point-data array of \p components per point, from kDofsPerPoint-strided values: the x and
/// y components of \p values (3 components: z = 0) or its rotation component (1 component).
void writeDofArray(std::ostream& os, const char* name, Teuchos::ArrayView<const double> values,
                   long long points, bool vector) {
  os << "        <DataArray type=\"Float64\" Name=\"" << name << "\" NumberOfComponents=\""
     << (vector ? 3 : 1) << "\" format=\"ascii\">\n";
  for (long long p = 0; p < points; ++p) {
    const double* v = values.getRawPtr() + p * kDofsPerPoint;
    os << "          ";
    if (vector)
      os << v[0] << ' ' << v[1] << " 0\n";
    else
      os << v[2] << '\n';
  }
  os << "        </DataArray>\n";
}

}  // namespace

VtkPointSetWriter::VtkPointSetWriter(std::string directory, PointSet points)
    : directory_(std::move(directory)),
      points_(std::move(points)),
      series_(directory_ + "/" + points_.name + ".pvd") {}

std::string VtkPointSetWriter::stepFile(const std::string& name, long long step) {
  std::ostringstream os;
  os << "vtk/" << name << '_' << std::setw(6) << std::setfill('0') << step << ".vtu";
  return os.str();
}

int VtkPointSetWriter::roleCode(const std::string& role) {
  if (role == "free") return 0;
  if (role == "prescribed") return 1;
  if (role == "ghost") return 2;
  if (role == "striker") return 3;  // the DE striker (Discrete Elements -> Striker)
  throw std::invalid_argument("VtkPointSetWriter: unknown point role \"" + role + "\"");
}

void VtkPointSetWriter::prepareDirectory() const {
  const fs::path vtk = fs::path(directory_) / "vtk";
  std::error_code error;
  fs::create_directories(vtk, error);
  if (error) throw RunError("cannot create directory " + vtk.string() + ": " + error.message());
  fs::remove(series_.path(), error);
  const std::string prefix = points_.name + "_";
  for (const auto& entry : fs::directory_iterator(vtk)) {
    const std::string file = entry.path().filename().string();
    if (file.rfind(prefix, 0) == 0 && entry.path().extension() == ".vtu") fs::remove(entry.path(), error);
  }
}

namespace {

/// \p count cells of one kind: VTK_VERTEX p (point p) or VTK_LINE c (points c and c + 1), for
/// p, c = 0 .. count - 1.
struct CellBlock {
  long long count;
  bool lines;
};

void writeCells(std::ostream& os, const std::vector<CellBlock>& blocks) {
  os << "      <Cells>\n"
        "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const CellBlock& b : blocks)
    for (long long c = 0; c < b.count; ++c) os << "          " << c << (b.lines ? " " + std::to_string(c + 1) : "") << '\n';
  os << "        </DataArray>\n"
        "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  long long offset = 0;
  for (const CellBlock& b : blocks)
    for (long long c = 0; c < b.count; ++c) os << "          " << (offset += b.lines ? 2 : 1) << '\n';
  os << "        </DataArray>\n"
        "        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (const CellBlock& b : blocks)
    for (long long c = 0; c < b.count; ++c)
      os << "          " << (b.lines ? VtkPointSetWriter::kVtkLine : VtkPointSetWriter::kVtkVertex) << '\n';
  os << "        </DataArray>\n"
        "      </Cells>\n";
}

/// Cell data `<cell word>_failure`: -1 for each of \p vertices particle cells, then the code of
/// every two-point cell.
void writeFailures(std::ostream& os, const PointSet& points, long long vertices, Teuchos::ArrayView<const int> codes) {
  os << "      <CellData Scalars=\"" << points.cellWord << "_failure\">\n"
        "        <DataArray type=\"Int32\" Name=\"" << points.cellWord << "_failure\" format=\"ascii\">\n";
  for (long long p = 0; p < vertices; ++p) os << "          -1\n";
  for (int code : codes) os << "          " << code << '\n';
  os << "        </DataArray>\n"
        "      </CellData>\n";
}

/// The comment naming the codes of the integer arrays.
std::string codeComment(const PointSet& points, long long step) {
  std::string comment = "grainbridge " + points.name + ", step " + std::to_string(step) +
                        "; role: 0 free, 1 prescribed, 2 ghost, 3 striker";
  if (points.cellsCanFail()) {
    comment += "; " + points.cellWord + "_failure: " +
               (points.cells == PointSet::Cells::Vertices ? "-1 particle, " : "") + "0 intact";
    for (size_t k = 0; k < points.failureModes.size(); ++k)
      comment += ", " + std::to_string(k + 1) + " " + points.failureModes[k];
  }
  return comment;
}

}  // namespace

void VtkPointSetWriter::writePointData(std::ostream& os, Teuchos::ArrayView<const double> q,
                                       Teuchos::ArrayView<const double> f) const {
  const long long n = points_.numPoints();
  os << "      <PointData Scalars=\"rotation\" Vectors=\"displacement\">\n";
  writeDofArray(os, "displacement", q, n, true);
  writeDofArray(os, "rotation", q, n, false);
  writeDofArray(os, "force", f, n, true);
  writeDofArray(os, "moment", f, n, false);
  os << "        <DataArray type=\"Int32\" Name=\"role\" format=\"ascii\">\n";
  for (long long p = 0; p < n; ++p) os << "          " << roleCode(points_.roles[static_cast<size_t>(p)]) << '\n';
  os << "        </DataArray>\n";
  if (!points_.radii.empty()) {
    os << "        <DataArray type=\"Float64\" Name=\"radius\" format=\"ascii\">\n";
    for (double r : points_.radii) os << "          " << r << '\n';
    os << "        </DataArray>\n";
  }
  os << "      </PointData>\n";
}

void VtkPointSetWriter::write(long long step, double time, Teuchos::ArrayView<const double> q,
                              Teuchos::ArrayView<const double> f, Teuchos::ArrayView<const int> cellFailures) {
  const long long n = points_.numPoints();
  const bool fail = points_.cellsCanFail();
  if (static_cast<long long>(cellFailures.size()) != (fail ? std::max(0LL, n - 1) : 0))
    throw std::logic_error("VtkPointSetWriter: " + std::to_string(cellFailures.size()) + " cell failure codes for " +
                           std::to_string(n) + " " + points_.name);
  if (!started_) {
    prepareDirectory();
    started_ = true;
  }
  // Particles are vertices, joined by their bonds' lines when bonds can fail; nodes are joined by
  // the elements' lines.
  std::vector<CellBlock> blocks;
  const bool lines = points_.cells == PointSet::Cells::Lines;
  if (!lines) blocks.push_back({n, false});
  if (lines || fail) blocks.push_back({std::max(0LL, n - 1), true});
  long long cells = 0;
  for (const CellBlock& b : blocks) cells += b.count;
  const std::string file = stepFile(points_.name, step);
  std::ostringstream os;  // the whole file, then one checked write
  os << std::setprecision(17);
  os << "<?xml version=\"1.0\"?>\n"
        "<!-- " << codeComment(points_, step) << " -->\n"
        "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        "  <UnstructuredGrid>\n"
        "    <FieldData>\n"
        "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">"
     << time << "</DataArray>\n"
        "      <DataArray type=\"Int64\" Name=\"step\" NumberOfTuples=\"1\" format=\"ascii\">"
     << step << "</DataArray>\n"
        "    </FieldData>\n"
        "    <Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << cells << "\">\n";
  writePointData(os, q, f);
  if (fail) writeFailures(os, points_, lines ? 0 : n, cellFailures);
  os << "      <Points>\n"
        "        <DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (double x : points_.x0) os << "          " << x << " 0 0\n";
  os << "        </DataArray>\n"
        "      </Points>\n";
  writeCells(os, blocks);
  os << "    </Piece>\n"
        "  </UnstructuredGrid>\n"
        "</VTKFile>\n";
  OutputFile out(directory_ + "/" + file);
  out.write(os.str());
  out.close();
  series_.add(time, file);
}

void VtkPointSetWriter::finish(const std::string& stopMessage) {
  if (!series_.steps().empty()) series_.write(stopMessage);
}

namespace {
/// The step of `<prefix>NNNNNN.vtu`, or -1 for another file.
long long stepOfFile(const std::string& file, const std::string& prefix) {
  if (file.rfind(prefix, 0) != 0 || file.size() <= prefix.size() + 4 || file.compare(file.size() - 4, 4, ".vtu") != 0)
    return -1;
  const std::string digits = file.substr(prefix.size(), file.size() - prefix.size() - 4);
  if (digits.empty() || digits.size() > 18 || digits.find_first_not_of("0123456789") != std::string::npos) return -1;
  return std::stoll(digits);
}
}  // namespace

void VtkPointSetWriter::save(Checkpoint& checkpoint, const std::string& name) const {
  std::vector<double> times;
  std::vector<long long> steps;
  for (const auto& [t, file] : series_.steps()) {
    times.push_back(t);
    steps.push_back(stepOfFile(fs::path(file).filename().string(), points_.name + "_"));
  }
  checkpoint.setReals(name + ".times", std::move(times));
  checkpoint.setIntegers(name + ".steps", std::move(steps));
}

void VtkPointSetWriter::resume(const Checkpoint& checkpoint, const std::string& name, long long lastWritten) {
  const auto& times = checkpoint.reals(name + ".times");
  const auto& steps = checkpoint.integers(name + ".steps");
  if (times.size() != steps.size())
    throw InputError("checkpoint " + checkpoint.source() + ": record " + name + ".times and .steps differ in length");
  series_.clear();
  for (size_t i = 0; i < steps.size(); ++i)
    if (steps[i] <= lastWritten) series_.add(times[i], stepFile(points_.name, steps[i]));
  const fs::path vtk = fs::path(directory_) / "vtk";
  std::error_code error;
  fs::create_directories(vtk, error);
  if (error) throw RunError("cannot create directory " + vtk.string() + ": " + error.message());
  for (const auto& entry : fs::directory_iterator(vtk))
    if (stepOfFile(entry.path().filename().string(), points_.name + "_") > lastWritten) fs::remove(entry.path(), error);
  started_ = true;
}

}  // namespace grainbridge::io
