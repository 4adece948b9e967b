#include "grainbridge/core/CellKernel.hpp"

#include <stdexcept>
#include <string>

namespace grainbridge {

void CellKernel::internalForces(CellForceSweep& sweep) const {
  // The generic path: one virtual call per cell, the same calls as the assembler's per-cell loop.
  if (sweep.hasHistory())
    sweep.cells(sweep.firstCell(), sweep.endCell(),
                [this](long long c, const double* q, const double* committed, double* trial, double* g) {
                  evaluateCellWithHistory(c, q, committed, trial, nullptr, g, nullptr);
                });
  else
    sweep.cells(sweep.firstCell(), sweep.endCell(),
                [this](long long c, const double* q, const double*, double*, double* g) {
                  evaluateCell(c, q, nullptr, g, nullptr);
                });
  sweep.finish();
}

void CellKernel::committedBranchGradient(long long cell, const double*, const double*, double*) const {
  throw std::logic_error("the " + cellWord() + " law declares a failure variable but no committed-branch gradient (" +
                         cellWord() + " " + std::to_string(cell) + ")");
}

}  // namespace grainbridge
