#pragma once
/// \file CellState.hpp
/// \brief History variables of the cells a rank evaluates, as a committed and a trial array.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace grainbridge {

/// \brief size() doubles of history per cell for cells [firstCell(), firstCell() + numCells()),
/// held twice: the *committed* state (of the last accepted step) and the *trial* state (of the
/// last evaluation).
///
/// Both arrays are contiguous and cell-major: the history of cell c starts at
/// (c - firstCell()) * size(). An evaluation reads committed(c) and writes trial(c); commit()
/// copies trial into committed (the step was accepted), restore() copies committed into trial
/// (the step was rejected or is retried). Both are O(numCells() * size()) copies with no
/// communication. Zero variables per cell allocate nothing (bytes() == 0), but the assembler
/// does not even build a CellState for a stateless kernel.
///
/// MechanicsModelEvaluator holds one for the cells it evaluates on a rank: the owned cells and
/// the cell straddling the boundary with the previous rank (ChainTopology::firstCell()), which
/// both ranks evaluate with the same committed history and the same q and so update alike
/// (docs/architecture-state.md).
class CellState {
 public:
  /// Storage for \p numCells cells starting at \p firstCell, one variable per entry of \p names;
  /// both states zero until initialize().
  CellState(long long firstCell, long long numCells, std::vector<std::string> names);

  /// Sets the committed and the trial state of every cell to \p initial(cell, h) (which writes
  /// the size() values of h).
  void initialize(const std::function<void(long long cell, double* h)>& initial);

  /// Variables per cell.
  int size() const { return size_; }
  const std::vector<std::string>& names() const { return names_; }
  long long firstCell() const { return firstCell_; }
  long long numCells() const { return numCells_; }
  bool holds(long long cell) const { return cell >= firstCell_ && cell < firstCell_ + numCells_; }

  /// The trial history of \p cell (size() values), written by the evaluations.
  double* trial(long long cell) { return trial_.data() + offset(cell); }
  const double* trial(long long cell) const { return trial_.data() + offset(cell); }
  /// The committed history of \p cell (size() values).
  const double* committed(long long cell) const { return committed_.data() + offset(cell); }

  /// Trial state of all cells, cell-major (the assembly loop walks it with a stride of size()).
  double* trialData() { return trial_.data(); }
  const double* committedData() const { return committed_.data(); }

  /// Sets both states of every cell to \p values (numCells() * size(), cell-major): a restart.
  void assign(const std::vector<double>& values);
  /// Sets the committed state to \p committed and the trial state to \p trial (each
  /// numCells() * size(), cell-major): a state moved from another layout (TopologyTransfer).
  void assign(const std::vector<double>& committed, const std::vector<double>& trial);

  /// Trial -> committed.
  void commit();
  /// Committed -> trial.
  void restore();

  /// Bytes held by the two arrays.
  std::size_t bytes() const { return (committed_.capacity() + trial_.capacity()) * sizeof(double); }

 private:
  std::size_t offset(long long cell) const {
    return static_cast<std::size_t>(cell - firstCell_) * static_cast<std::size_t>(size_);
  }

  long long firstCell_, numCells_;
  std::vector<std::string> names_;
  int size_;
  std::vector<double> committed_, trial_;
};

}  // namespace grainbridge
