#include "grainbridge/io/VtkCollection.hpp"

#include <filesystem>
#include <fstream>
#include <iomanip>

#include "grainbridge/core/Errors.hpp"

namespace grainbridge::io {

std::string VtkCollection::commentText(const std::string& text) {
  std::string safe;
  for (char c : text) {
    if (c == '-' && !safe.empty() && safe.back() == '-') safe += ' ';
    safe += c;
  }
  if (!safe.empty() && safe.back() == '-') safe += ' ';
  return safe;
}

void VtkCollection::write(const std::string& stopMessage) const {
  const std::string partial = path_ + ".part";
  {
    std::ofstream os(partial);
    if (!os) throw RunError("cannot write " + path_);
    os << std::setprecision(17) << "<?xml version=\"1.0\"?>\n";
    if (!stopMessage.empty())
      os << "<!-- run stopped: " << commentText(stopMessage)
         << "; the series ends at the last good state (summary.json) -->\n";
    os << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
          "  <Collection>\n";
    for (const auto& [time, file] : steps_)
      os << "    <DataSet timestep=\"" << time << "\" group=\"\" part=\"0\" file=\"" << file << "\"/>\n";
    os << "  </Collection>\n</VTKFile>\n";
    os.close();
    if (!os) throw RunError("cannot write " + path_);
  }
  std::error_code error;
  std::filesystem::rename(partial, path_, error);
  if (error) throw RunError("cannot write " + path_ + ": " + error.message());
}

}  // namespace grainbridge::io
