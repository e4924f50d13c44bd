#include "poinsot/solver/optimal.hpp"

namespace poinsot::solver {

Result<ExtremalLaw> solve_optimal(const BoundaryConditions&, const OptimalOptions&, OptimalReport*) noexcept {
  return Error(ErrorCode::unsupported, "the optimal method is not available in this build yet");
}

}  // namespace poinsot::solver
