#include "hs_nlp.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace poinsot::bench {
namespace {

using Ipopt::Index;
using Ipopt::Number;
using Mat4 = Eigen::Matrix4d;

// Λ ∘ (0, ω) = M(ω) Λ. M is linear in ω, so the kinematics are bilinear and their second derivatives constant.
Mat4 right_pure(const double* w) {
  Mat4 m;
  m << 0.0, -w[0], -w[1], -w[2],  //
      w[0], 0.0, w[2], -w[1],     //
      w[1], -w[2], 0.0, w[0],     //
      w[2], w[1], -w[0], 0.0;
  return m;
}

// ∂M/∂ω_b: M(unit_b).
const std::array<Mat4, 3>& right_pure_basis() {
  static const std::array<Mat4, 3> basis = [] {
    std::array<Mat4, 3> b;
    for (int i = 0; i < 3; ++i) {
      std::array<double, 3> e{0.0, 0.0, 0.0};
      e[static_cast<std::size_t>(i)] = 1.0;
      b[static_cast<std::size_t>(i)] = right_pure(e.data());
    }
    return b;
  }();
  return basis;
}

// Every defect of segment i is Σ_k α_k x(n_k) + β_k f(n_k) over its three nodes n_k = 2i + k.
struct DefectWeights {
  std::array<double, 3> alpha;
  std::array<double, 3> beta;
};
std::array<DefectWeights, 2> defect_weights(double h) {
  return {{{{-1.0, 0.0, 1.0}, {-h / 6.0, -4.0 * h / 6.0, -h / 6.0}},  // Simpson
           {{-0.5, 1.0, -0.5}, {-h / 8.0, 0.0, h / 8.0}}}};           // Hermite midpoint
}

constexpr int kRowsPerSegment = 14;
constexpr int kJacPerSegment = 2 * (4 * 21 + 3 * 6);
constexpr int kHessPerNode = 12 + 3;

}  // namespace

HermiteSimpsonNlp::HermiteSimpsonNlp(const solver::BoundaryConditions& bc, int segments,
                                     std::vector<double> initial_guess)
    : bc_(bc), segments_(segments), h_(1.0 / segments), guess_(std::move(initial_guess)) {}

double HermiteSimpsonNlp::quadrature_weight(int k) const {
  if (k == 0 || k == nodes() - 1) return h_ / 6.0;
  return (k % 2 == 1) ? 4.0 * h_ / 6.0 : 2.0 * h_ / 6.0;
}

bool HermiteSimpsonNlp::get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                                     IndexStyleEnum& index_style) {
  n = variables();
  m = constraints();
  nnz_jac_g = kJacPerSegment * segments_ + 12;
  nnz_h_lag = kHessPerNode * nodes();
  index_style = C_STYLE;
  return true;
}

bool HermiteSimpsonNlp::get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) {
  std::fill(x_l, x_l + n, -1e19);
  std::fill(x_u, x_u + n, 1e19);
  const auto fix = [&](int i, double v) { x_l[i] = x_u[i] = v; };
  const std::array<double, 4> q0{bc_.q0.w(), bc_.q0.x(), bc_.q0.y(), bc_.q0.z()};
  for (int a = 0; a < 4; ++a) fix(a, q0[static_cast<std::size_t>(a)]);
  const int last = kNodeVars * (nodes() - 1);
  for (int b = 0; b < 3; ++b) {
    fix(4 + b, bc_.w0[b]);
    fix(last + 4 + b, bc_.wT[b]);
  }
  std::fill(g_l, g_l + m, 0.0);
  std::fill(g_u, g_u + m, 0.0);
  return true;
}

bool HermiteSimpsonNlp::get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number*, Number*, Index,
                                           bool init_lambda, Number*) {
  if (!init_x || init_z || init_lambda || static_cast<std::size_t>(n) != guess_.size()) return false;
  std::copy(guess_.begin(), guess_.end(), x);
  return true;
}

bool HermiteSimpsonNlp::eval_f(Index, const Number* x, bool, Number& obj_value) {
  double J = 0.0;
  for (int k = 0; k < nodes(); ++k) {
    const Number* e = node(x, k) + 7;
    J += quadrature_weight(k) * (e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
  }
  obj_value = J;
  return true;
}

bool HermiteSimpsonNlp::eval_grad_f(Index n, const Number* x, bool, Number* grad_f) {
  std::fill(grad_f, grad_f + n, 0.0);
  for (int k = 0; k < nodes(); ++k) {
    const int o = kNodeVars * k + 7;
    for (int c = 0; c < 3; ++c) grad_f[o + c] = 2.0 * quadrature_weight(k) * x[o + c];
  }
  return true;
}

bool HermiteSimpsonNlp::eval_g(Index, const Number* x, bool, Index, Number* g) {
  const auto weights = defect_weights(h_);
  for (int i = 0; i < segments_; ++i) {
    std::array<Eigen::Vector4d, 3> f;  // ½ Λ ∘ ω at the three nodes
    for (int k = 0; k < 3; ++k) {
      const Number* xn = node(x, 2 * i + k);
      f[static_cast<std::size_t>(k)] = 0.5 * right_pure(xn + 4) * Eigen::Map<const Eigen::Vector4d>(xn);
    }
    for (int t = 0; t < 2; ++t) {
      const DefectWeights& w = weights[static_cast<std::size_t>(t)];
      Number* row = g + static_cast<std::ptrdiff_t>(kRowsPerSegment * i + 7 * t);
      for (int j = 0; j < 7; ++j) row[j] = 0.0;
      for (int k = 0; k < 3; ++k) {
        const auto ku = static_cast<std::size_t>(k);
        const Number* xn = node(x, 2 * i + k);
        for (int j = 0; j < 4; ++j) row[j] += w.alpha[ku] * xn[j] + w.beta[ku] * f[ku][j];
        for (int b = 0; b < 3; ++b) row[4 + b] += w.alpha[ku] * xn[4 + b] + w.beta[ku] * xn[7 + b];
      }
    }
  }
  const Number* qN = node(x, nodes() - 1);
  const solver::Quat end(qN[0], qN[1], qN[2], qN[3]);
  const solver::Vec3 r = (end * bc_.qT.conjugate()).vec();
  for (int c = 0; c < 3; ++c) g[kRowsPerSegment * segments_ + c] = r[c];
  return true;
}

bool HermiteSimpsonNlp::eval_jac_g(Index, const Number* x, bool, Index, Index nele_jac, Index* iRow, Index* jCol,
                                   Number* values) {
  const auto weights = defect_weights(h_);
  const auto& basis = right_pure_basis();
  Index p = 0;
  const auto put = [&](int row, int col, double v) {
    if (values == nullptr) {
      iRow[p] = row;
      jCol[p] = col;
    } else {
      values[p] = v;
    }
    ++p;
  };
  for (int i = 0; i < segments_; ++i) {
    for (int t = 0; t < 2; ++t) {
      const DefectWeights& w = weights[static_cast<std::size_t>(t)];
      const int row0 = kRowsPerSegment * i + 7 * t;
      for (int j = 0; j < 4; ++j) {
        for (int k = 0; k < 3; ++k) {
          const auto ku = static_cast<std::size_t>(k);
          const int col0 = kNodeVars * (2 * i + k);
          const Number* xn = values == nullptr ? nullptr : x + col0;
          Mat4 M = Mat4::Zero();
          if (xn != nullptr) M = right_pure(xn + 4);
          for (int a = 0; a < 4; ++a) {
            const double v = (a == j ? w.alpha[ku] : 0.0) + 0.5 * w.beta[ku] * M(j, a);
            put(row0 + j, col0 + a, v);
          }
          for (int b = 0; b < 3; ++b) {
            double v = 0.0;
            if (xn != nullptr) {
              v = 0.5 * w.beta[ku] *
                  (basis[static_cast<std::size_t>(b)].row(j) * Eigen::Map<const Eigen::Vector4d>(xn))(0);
            }
            put(row0 + j, col0 + 4 + b, v);
          }
        }
      }
      for (int b = 0; b < 3; ++b) {
        for (int k = 0; k < 3; ++k) {
          const auto ku = static_cast<std::size_t>(k);
          const int col0 = kNodeVars * (2 * i + k);
          put(row0 + 4 + b, col0 + 4 + b, w.alpha[ku]);
          put(row0 + 4 + b, col0 + 7 + b, w.beta[ku]);
        }
      }
    }
  }
  // vect(Λ(1) ∘ Λ̃T) is linear in Λ(1): its columns are vect(unit_a ∘ Λ̃T).
  const int colN = kNodeVars * (nodes() - 1);
  const solver::Quat conjT = bc_.qT.conjugate();
  for (int c = 0; c < 3; ++c) {
    for (int a = 0; a < 4; ++a) {
      std::array<double, 4> u{0.0, 0.0, 0.0, 0.0};
      u[static_cast<std::size_t>(a)] = 1.0;
      const solver::Vec3 col = (solver::Quat(u[0], u[1], u[2], u[3]) * conjT).vec();
      put(kRowsPerSegment * segments_ + c, colN + a, col[c]);
    }
  }
  return p == nele_jac;
}

bool HermiteSimpsonNlp::eval_h(Index, const Number*, bool, Number obj_factor, Index, const Number* lambda, bool,
                               Index nele_hess, Index* iRow, Index* jCol, Number* values) {
  const auto weights = defect_weights(h_);
  const auto& basis = right_pure_basis();
  // σ_kj: the multiplier-weighted coefficient of f_j(node k) summed over every defect that uses node k.
  std::vector<std::array<double, 4>> sigma;
  if (values != nullptr) {
    sigma.assign(static_cast<std::size_t>(nodes()), {0.0, 0.0, 0.0, 0.0});
    for (int i = 0; i < segments_; ++i) {
      for (int t = 0; t < 2; ++t) {
        const DefectWeights& w = weights[static_cast<std::size_t>(t)];
        const Number* lam = lambda + static_cast<std::ptrdiff_t>(kRowsPerSegment * i + 7 * t);
        for (int k = 0; k < 3; ++k) {
          const int n = 2 * i + k;
          auto& s = sigma[static_cast<std::size_t>(n)];
          for (int j = 0; j < 4; ++j) s[static_cast<std::size_t>(j)] += lam[j] * w.beta[static_cast<std::size_t>(k)];
        }
      }
    }
  }
  Index p = 0;
  for (int k = 0; k < nodes(); ++k) {
    const int o = kNodeVars * k;
    for (int b = 0; b < 3; ++b) {
      for (int a = 0; a < 4; ++a) {
        if (values == nullptr) {
          iRow[p] = o + 4 + b;
          jCol[p] = o + a;
        } else {
          double v = 0.0;
          for (int j = 0; j < 4; ++j) {
            v += sigma[static_cast<std::size_t>(k)][static_cast<std::size_t>(j)] * 0.5 *
                 basis[static_cast<std::size_t>(b)](j, a);
          }
          values[p] = v;
        }
        ++p;
      }
    }
    for (int c = 0; c < 3; ++c) {
      if (values == nullptr) {
        iRow[p] = jCol[p] = o + 7 + c;
      } else {
        values[p] = obj_factor * 2.0 * quadrature_weight(k);
      }
      ++p;
    }
  }
  return p == nele_hess;
}

void HermiteSimpsonNlp::finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number*,
                                          const Number*, Index m, const Number* g, const Number*, Number obj_value,
                                          const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) {
  status_ = status;
  solution_.assign(x, x + n);
  objective_ = obj_value;
  max_violation_ = 0.0;
  for (Index c = 0; c < m; ++c) max_violation_ = std::max(max_violation_, std::abs(g[c]));
}

}  // namespace poinsot::bench
