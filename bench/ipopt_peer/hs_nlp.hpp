// Hermite–Simpson direct collocation of the energy-optimal attitude problem (NOTES.md §1) as an IPOPT TNLP.
//
// Benchmark peer only: it exists to measure Poinsot against a generic optimiser on the same boundary conditions,
// and is never linked into the product. Dimensionless (T = 1). Separated Hermite–Simpson form: the state
// x = (Λ, ω) and the control ε are variables at the 2N + 1 segment ends and midpoints; each segment carries the
// Simpson defect and the Hermite midpoint defect. The kinematics 2Λ' = Λ∘ω preserve ‖Λ‖ exactly, so no norm
// constraint is imposed (it would over-determine Λ); the norm drift of the discretisation (O(h⁴)) is reported.
// The terminal condition is sign-free, vect(Λ(1) ∘ Λ̃T) = 0, and linear in Λ(1).
#pragma once

#include <IpTNLP.hpp>
#include <cstddef>
#include <vector>

#include "poinsot/solver/maneuver_spec.hpp"

namespace poinsot::bench {

class HermiteSimpsonNlp : public Ipopt::TNLP {
 public:
  static constexpr int kNodeVars = 10;  // Λ (4), ω (3), ε (3)

  /// The variables of node k in a full variable vector.
  template <class T>
  [[nodiscard]] static T* node(T* x, int k) {
    return x + static_cast<std::ptrdiff_t>(kNodeVars) * k;
  }

  HermiteSimpsonNlp(const solver::BoundaryConditions& bc, int segments, std::vector<double> initial_guess);

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m, Ipopt::Number* g_l,
                       Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number* z_L,
                          Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda, Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Index nele_jac,
                  Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor, Ipopt::Index m,
              const Ipopt::Number* lambda, bool new_lambda, Ipopt::Index nele_hess, Ipopt::Index* iRow,
              Ipopt::Index* jCol, Ipopt::Number* values) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number* z_L,
                         const Ipopt::Number* z_U, Ipopt::Index m, const Ipopt::Number* g, const Ipopt::Number* lambda,
                         Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;

  [[nodiscard]] int nodes() const { return 2 * segments_ + 1; }
  [[nodiscard]] int variables() const { return kNodeVars * nodes(); }
  [[nodiscard]] int constraints() const { return 14 * segments_ + 3; }
  [[nodiscard]] const std::vector<double>& solution() const { return solution_; }
  [[nodiscard]] double objective() const { return objective_; }
  [[nodiscard]] double max_constraint_violation() const { return max_violation_; }
  [[nodiscard]] Ipopt::SolverReturn status() const { return status_; }

 private:
  /// Simpson weight of node k in ∫|ε|² (ends h/6, midpoints 4h/6, shared segment ends 2h/6).
  [[nodiscard]] double quadrature_weight(int k) const;

  solver::BoundaryConditions bc_;
  int segments_;
  double h_;
  std::vector<double> guess_;
  std::vector<double> solution_;
  double objective_ = 0.0;
  double max_violation_ = 0.0;
  Ipopt::SolverReturn status_ = Ipopt::INTERNAL_ERROR;
};

}  // namespace poinsot::bench
