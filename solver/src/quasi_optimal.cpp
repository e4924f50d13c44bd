#include "poinsot/solver/quasi_optimal.hpp"

namespace poinsot::solver {

Result<ConicalLaw> solve_quasi_optimal(const BoundaryConditions&, const QuasiOptimalOptions&,
                                       QuasiOptimalReport*) noexcept {
  return Error(ErrorCode::unsupported, "quasi_optimal is not implemented yet");
}

}  // namespace poinsot::solver
