#include "grainbridge/io/PointTableWriter.hpp"

#include <charconv>
#include <string>

#include "grainbridge/core/Types.hpp"

namespace grainbridge::io {

PointTableWriter::PointTableWriter(std::string directory, PointTableLayout layout, PointSet points)
    : directory_(std::move(directory)), layout_(std::move(layout)), points_(std::move(points)) {}

namespace {

/// Appends \p v as std::ostream with precision 17 writes it (printf's %.17g), by std::to_chars
/// (the same characters, several times faster: a written step of 1e5 points took 0.4 s through
/// ostream, docs/performance.md "Output cost").
void appendReal(std::string& s, double v) {
  char buffer[40];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::general, 17).ptr;
  s.append(buffer, end);
}

void appendInteger(std::string& s, long long v) {
  char buffer[24];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, v).ptr;
  s.append(buffer, end);
}

}  // namespace

void PointTableWriter::write(long long step, double t, Teuchos::ArrayView<const double> q,
                             Teuchos::ArrayView<const double> f, Teuchos::ArrayView<const int> /*cellFailures*/) {
  std::string rows;
  if (!file_.isOpen()) {
    file_ = OutputFile(directory_ + "/" + layout_.fileName);
    rows += "step,time,id,x0";
    for (const auto& c : layout_.displacementColumns) rows += "," + c;
    for (const auto& c : layout_.forceColumns) rows += "," + c;
    rows += ",role\n";
  }
  std::string stepTime;  // the same at the start of every row
  appendInteger(stepTime, step);
  stepTime += ',';
  appendReal(stepTime, t);
  stepTime += ',';
  // Whole rows go to the file in writes of about kChunk bytes: a buffer for the whole step (200 or
  // more bytes per point) was the largest transient of a 1e6-particle explicit run
  // (docs/performance.md, "The peer: LAMMPS"). A restart cuts the table after the checkpoint's
  // step, so a step whose later writes a kill prevented is cut as a torn row is.
  constexpr size_t kChunk = size_t{1} << 20;
  rows.reserve(kChunk + stepTime.size() + 8 * 25 + 64);
  for (long long p = 0; p < points_.numPoints(); ++p) {
    if (rows.size() >= kChunk) {
      file_.write(rows);
      rows.clear();
    }
    const auto i = static_cast<size_t>(p);
    rows += stepTime;
    appendInteger(rows, p);
    rows += ',';
    appendReal(rows, points_.x0[i]);
    for (int k = 0; k < kDofsPerPoint; ++k) {
      rows += ',';
      appendReal(rows, q[i * kDofsPerPoint + k]);
    }
    for (int k = 0; k < kDofsPerPoint; ++k) {
      rows += ',';
      appendReal(rows, f[i * kDofsPerPoint + k]);
    }
    rows += ',';
    rows += points_.roles[i];
    rows += '\n';
  }
  file_.write(rows);
}

void PointTableWriter::resume(const Checkpoint& /*checkpoint*/, const std::string& /*name*/, long long lastWritten) {
  file_ = OutputFile::resume(directory_ + "/" + layout_.fileName, [lastWritten](long long step) { return step <= lastWritten; });
}

void PointTableWriter::finish(const std::string& /*stopMessage*/) { file_.close(); }

}  // namespace grainbridge::io
