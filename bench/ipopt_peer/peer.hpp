// The IPOPT collocation peer behind a small facade, so that benchmark and test code never see IPOPT headers.
#pragma once

#include <memory>
#include <string>

#include "poinsot/solver/maneuver_spec.hpp"

namespace poinsot::bench {

struct PeerOptions {
  int segments = 50;
  bool exact_hessian = true;  ///< false: IPOPT's limited-memory quasi-Newton
  double tolerance = 1e-10;
  int max_iterations = 1000;
  /// Solve from both eigen-axis guesses (Φ and Φ − 2π, i.e. ΛT and −ΛT) and keep the cheaper. Off: only the
  /// guess whose eigen-axis cost is lower, which is one IPOPT solve.
  bool both_branches = false;
};

struct PeerResult {
  bool ok = false;     ///< IPOPT reported a (locally) optimal, feasible point
  std::string status;  ///< IPOPT's return status
  int iterations = 0;
  double J_nd = 0.0;               ///< Simpson quadrature of |ε|² (dimensionless)
  double max_defect = 0.0;         ///< largest constraint violation at the solution
  double max_norm_error = 0.0;     ///< max over nodes of | ‖Λ‖ − 1 |
  double attitude_residual = 0.0;  ///< |vect(Λ(1)/‖Λ(1)‖ ∘ Λ̃T)|
};

/// Reusable: the IPOPT application is created and initialised once, and each solve() builds a fresh NLP.
class IpoptPeer {
 public:
  explicit IpoptPeer(const PeerOptions& options = {});
  ~IpoptPeer();
  IpoptPeer(const IpoptPeer&) = delete;
  IpoptPeer& operator=(const IpoptPeer&) = delete;

  [[nodiscard]] PeerResult solve(const solver::BoundaryConditions& bc);

 private:
  struct Impl;
  PeerOptions options_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace poinsot::bench
