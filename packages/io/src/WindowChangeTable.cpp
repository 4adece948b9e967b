#include "grainbridge/io/WindowChangeTable.hpp"

#include <iomanip>
#include <sstream>
#include <utility>

#include "grainbridge/core/RankZero.hpp"

namespace grainbridge::io {

WindowChangeTable::WindowChangeTable(const std::string& directory, Teuchos::RCP<const Teuchos::Comm<int>> comm)
    : path_(directory + "/" + kFileName), comm_(std::move(comm)) {}

void WindowChangeTable::write(const Row& r) {
  onRankZero(*comm_, [&] {
    std::ostringstream row;  // one write per row: whole rows only (OutputFile)
    if (!file_.isOpen()) {
      file_ = OutputFile(path_);
      row << "step,time,elements,particles_before,particles_after,nodes_before,nodes_after,front,"
             "window_end_before,window_end_after,energy_before,energy_after\n";
    }
    row << std::setprecision(17) << r.step << ',' << r.time << ',' << r.elements << ',' << r.particlesBefore << ','
        << r.particlesAfter << ',' << r.nodesBefore << ',' << r.nodesAfter << ',' << r.front << ','
        << r.windowEndBefore << ',' << r.windowEndAfter << ',' << r.energyBefore << ',' << r.energyAfter << '\n';
    file_.write(row.str());
  });
}

void WindowChangeTable::finish() {
  onRankZero(*comm_, [&] { file_.close(); });
}

}  // namespace grainbridge::io
