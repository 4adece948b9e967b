#include "grainbridge/core/CellState.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace grainbridge {

CellState::CellState(long long firstCell, long long numCells, std::vector<std::string> names)
    : firstCell_(firstCell),
      numCells_(numCells),
      names_(std::move(names)),
      size_(static_cast<int>(names_.size())) {
  if (numCells < 0) throw std::invalid_argument("CellState: negative number of cells");
  const std::size_t n = static_cast<std::size_t>(numCells) * static_cast<std::size_t>(size_);
  if (n == 0) return;  // nothing to hold: no allocation
  committed_.assign(n, 0.0);
  trial_.assign(n, 0.0);
}

void CellState::initialize(const std::function<void(long long cell, double* h)>& initial) {
  if (size_ == 0) return;
  for (long long c = firstCell_; c < firstCell_ + numCells_; ++c) initial(c, committed_.data() + offset(c));
  restore();
}

void CellState::assign(const std::vector<double>& values) {
  if (values.size() != committed_.size())
    throw std::invalid_argument("CellState::assign: " + std::to_string(values.size()) + " values for " +
                                std::to_string(committed_.size()));
  committed_ = values;
  trial_ = values;
}

void CellState::assign(const std::vector<double>& committed, const std::vector<double>& trial) {
  if (committed.size() != committed_.size() || trial.size() != trial_.size())
    throw std::invalid_argument("CellState::assign: " + std::to_string(committed.size()) + " committed and " +
                                std::to_string(trial.size()) + " trial values for " +
                                std::to_string(committed_.size()));
  committed_ = committed;
  trial_ = trial;
}

void CellState::commit() { std::copy(trial_.begin(), trial_.end(), committed_.begin()); }

void CellState::restore() { std::copy(committed_.begin(), committed_.end(), trial_.begin()); }

}  // namespace grainbridge
