#include "grainbridge/io/PointTableWriter.hpp"

#include <iomanip>

#include "grainbridge/core/Errors.hpp"
#include "grainbridge/core/Types.hpp"

namespace grainbridge::io {

PointTableWriter::PointTableWriter(std::string directory, PointTableLayout layout, PointSet points)
    : directory_(std::move(directory)), layout_(std::move(layout)), points_(std::move(points)) {}

void PointTableWriter::write(long long step, double t, const std::vector<double>& q,
                             const std::vector<double>& f) {
  const std::string path = directory_ + "/" + layout_.fileName;
  if (!file_.is_open()) {
    file_.open(path);
    if (!file_) throw RunError("cannot write " + path);
    file_ << "step,time,id,x0";
    for (const auto& c : layout_.displacementColumns) file_ << "," << c;
    for (const auto& c : layout_.forceColumns) file_ << "," << c;
    file_ << ",role\n" << std::setprecision(17);
  }
  for (long long p = 0; p < points_.numPoints(); ++p) {
    const auto i = static_cast<size_t>(p);
    file_ << step << ',' << t << ',' << p << ',' << points_.x0[i];
    for (int k = 0; k < kDofsPerPoint; ++k) file_ << ',' << q[i * kDofsPerPoint + k];
    for (int k = 0; k < kDofsPerPoint; ++k) file_ << ',' << f[i * kDofsPerPoint + k];
    file_ << ',' << points_.roles[i] << '\n';
  }
  if (!file_) throw RunError("cannot write " + path);
}

void PointTableWriter::finish(const std::string& /*stopMessage*/) {
  if (!file_.is_open()) return;
  file_.flush();
  if (!file_) throw RunError("cannot write " + directory_ + "/" + layout_.fileName);
}

}  // namespace grainbridge::io
