#include "grainbridge/io/CellFailureTable.hpp"

#include <iomanip>
#include <sstream>

#include <Teuchos_CommHelpers.hpp>

#include "grainbridge/core/Errors.hpp"
#include "grainbridge/core/RankZero.hpp"

namespace grainbridge::io {

CellFailureTable::CellFailureTable(const PhysicsModule& model, const std::string& directory)
    : model_(&model), path_(directory + "/" + model.kernel().cellWord() + "_failures.csv") {
  recorded_.assign(static_cast<size_t>(model_->topology().numLocalCells()), 0);
}

void CellFailureTable::observe(long long step, double t) {
  const ChainTopology& topo = model_->topology();
  if (!opened_) {  // at the first observed step: the output directory exists by then
    opened_ = true;
    onRankZero(*topo.comm(), [&] {
      const CellKernel& k = model_->kernel();
      file_ = OutputFile(path_);  // checked writes, links not followed (issue 17)
      std::ostringstream header;
      header << "step,time," << k.cellWord() << ',' << k.pointWord() << "_a," << k.pointWord() << "_b,mode";
      const auto names = k.historyNames();
      for (int i : k.dissipationVariables()) header << ',' << names[static_cast<size_t>(i)];
      header << '\n';
      file_.write(header.str());
    });
  }
  const CellState& state = *model_->cellState();
  const CellKernel& k = model_->kernel();
  const int failure = k.failureVariable();
  const std::vector<int> dissipation = k.dissipationVariables();
  const size_t width = 1 + dissipation.size();  // mode, dissipation variables
  // New failures of owned cells: rare, so their count is agreed first and only then the rows of
  // all cells are summed onto every rank (each cell is owned by one rank).
  int fresh = 0;
  const long long first = topo.firstCell();
  for (long long c = first; c < first + topo.numLocalCells(); ++c)
    if (topo.ownsCell(c) && !recorded_[static_cast<size_t>(c - first)] && state.trial(c)[failure] > 0.0) ++fresh;
  int total = 0;
  Teuchos::reduceAll<int, int>(*topo.comm(), Teuchos::REDUCE_SUM, fresh, Teuchos::outArg(total));
  if (total == 0) return;
  const long long cells = topo.numPoints() - 1;
  std::vector<double> local(static_cast<size_t>(cells) * width, 0.0), rows(local.size(), 0.0);
  for (long long c = first; c < first + topo.numLocalCells(); ++c) {
    const double* h = state.trial(c);
    if (!topo.ownsCell(c) || recorded_[static_cast<size_t>(c - first)] || !(h[failure] > 0.0)) continue;
    recorded_[static_cast<size_t>(c - first)] = 1;
    double* row = local.data() + static_cast<size_t>(c) * width;
    row[0] = h[failure];
    for (size_t i = 0; i < dissipation.size(); ++i) row[1 + i] = h[dissipation[i]];
  }
  Teuchos::reduceAll<int, double>(*topo.comm(), Teuchos::REDUCE_SUM, static_cast<int>(local.size()), local.data(),
                                  rows.data());
  onRankZero(*topo.comm(), [&] {
    std::ostringstream out;  // one write per step: whole rows only (issue 17)
    out << std::setprecision(17);
    for (long long c = 0; c < cells; ++c) {
      const double* row = rows.data() + static_cast<size_t>(c) * width;
      if (row[0] == 0.0) continue;
      out << step << ',' << t << ',' << c << ',' << c << ',' << c + 1 << ','
          << k.failureModeName(static_cast<int>(row[0]));
      for (size_t i = 1; i < width; ++i) out << ',' << row[i];
      out << '\n';
    }
    file_.write(out.str());
  });
}

void CellFailureTable::recordFailed(const PhysicsModule& model) {
  model_ = &model;
  const ChainTopology& topo = model_->topology();
  const int failure = model_->kernel().failureVariable();
  const long long first = topo.firstCell();
  recorded_.assign(static_cast<size_t>(topo.numLocalCells()), 0);
  for (long long c = first; c < first + topo.numLocalCells(); ++c)
    recorded_[static_cast<size_t>(c - first)] = model_->cellState()->committed(c)[failure] > 0.0 ? 1 : 0;
}

void CellFailureTable::changeModule(const PhysicsModule& model) { recordFailed(model); }

void CellFailureTable::resume(long long step) {
  recordFailed(*model_);
  opened_ = true;
  onRankZero(*model_->topology().comm(), [&] { file_ = OutputFile::resume(path_, [step](long long s) { return s <= step; }); });
}

void CellFailureTable::finish() {
  onRankZero(*model_->topology().comm(), [&] { file_.close(); });
}

}  // namespace grainbridge::io
