#include "poinsot/solver/quasi_optimal.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace poinsot::solver {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2.0 * kPi;
constexpr double kInf = std::numeric_limits<double>::infinity();

using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;

// The residual is invariant under a rotation of the cone frame about its own axis k (Γ absorbs it, which is why
// the paper needs only α1, α2), and under k → −k (Γ → π − Γ). So the unknown is a line through the origin, and
// the search works on the sphere of axes with a local tangent chart instead of in (α1, α2), whose poles
// α2 = ±π/2 would make the Jacobian singular. α1, α2 are recovered once at the end.

// A zero end rate satisfies its rate equation for every cone axis, so that equation carries no information and
// the roots of the other one form a curve (NOTES.md §4): J must then be minimised along it.
enum class Mode { both, end_only, start_only, none };

struct Problem {
  Vec3 w0, wT;
  double rel_w = 1.0;  ///< scal(Λ̃0 ∘ ΛT): the same in every frame
  Vec3 rel_vec;        ///< vect(Λ̃0 ∘ ΛT) in body axes
  Mode mode = Mode::both;
  double residual_scale = 1.0;
  double inv_scale = 1.0;
};

/// Cone frame: rows (u, v, k) of the rotation matrix of Q, so that cone-axis coordinates are R·(body vector).
struct Axis {
  Vec3 u, v, k;
};

/// The seven closed-form equations at one axis, and the two consistency residuals that remain.
struct ConeState {
  Vec3 a, b;          ///< vect(Q∘ω0∘Q̃), vect(Q∘ωT∘Q̃)
  Eigen::Vector4d n;  ///< N = Q∘Λ̃0∘ΛT∘Q̃, scalar first
  Vec2 r{0.0, 0.0};
  Mat2 J = Mat2::Zero();  ///< ∂r/∂x in the chart at this axis
};

struct Branch {
  std::array<double, 8> c{};
  double J = kInf;
};

Axis make_axis(const Vec3& k_raw, const Vec3& u_hint) noexcept {
  Axis ax;
  ax.k = k_raw / std::sqrt(k_raw.squaredNorm());
  const Vec3 u = u_hint - u_hint.dot(ax.k) * ax.k;
  const double un2 = u.squaredNorm();
  ax.u = un2 > 1e-12 ? Vec3(u / std::sqrt(un2)) : Vec3(ax.k.unitOrthogonal());
  ax.v = ax.k.cross(ax.u);
  return ax;
}

/// The axis at chart coordinates x around base: the frame's first row follows base.u, so that the chart is smooth.
/// make_axis(base.k + x0 base.u + x1 base.v, base.u) in closed form: base is orthonormal, so |k|² = 1 + x0² + x1²,
/// u·k = x0 and |u − (u·k)k|² = (1 + x1²)/|k|². Two independent square roots and one division instead of two
/// dependent normalisations: this runs once per line-search trial and is on the critical path of every Newton step.
Axis chart(const Axis& base, const Vec2& x) noexcept {
  const Vec3 k_raw = base.k + x[0] * base.u + x[1] * base.v;
  const double k_norm2 = 1.0 + x[0] * x[0] + x[1] * x[1];
  const double sqrt_w = std::sqrt(1.0 + x[1] * x[1]);
  const double inv = 1.0 / (std::sqrt(k_norm2) * sqrt_w);
  Axis ax;
  ax.k = k_raw * (sqrt_w * inv);
  ax.u = (k_norm2 * base.u - x[0] * k_raw) * inv;
  ax.v = ax.k.cross(ax.u);
  return ax;
}

// N = ±exp{−i3 Γ(0)/2} ∘ exp{i2 B(1)/2} ∘ exp{i3 Γ(1)/2} has components
//   (cos(B/2) cos δ, sin(B/2) sin σ, sin(B/2) cos σ, cos(B/2) sin δ),  σ = (Γ1 + Γ0)/2, δ = (Γ1 − Γ0)/2,
// so cos Γ0, sin Γ0, cos Γ1, sin Γ1 follow from products of components without any trigonometry. Writing the
// attitude condition this way keeps both signs of N and stays regular near 180°.
struct EndPhases {
  double cos_g0, sin_g0, cos_g1, sin_g1;
};

EndPhases end_phases(const Eigen::Vector4d& n) noexcept {
  const double cb2 = n[0] * n[0] + n[3] * n[3];
  const double sb2 = n[1] * n[1] + n[2] * n[2];
  const double prod = cb2 * sb2;
  if (prod > 0.0) {
    const double inv = 1.0 / std::sqrt(prod);
    return {(n[2] * n[0] + n[1] * n[3]) * inv, (n[1] * n[0] - n[2] * n[3]) * inv, (n[2] * n[0] - n[1] * n[3]) * inv,
            (n[1] * n[0] + n[2] * n[3]) * inv};
  }
  // Where B(1) = 0 or π the split of Γ into Γ(0) and Γ(1) is arbitrary; atan2(0, 0) = 0 picks one.
  const double sb = std::sqrt(sb2), cb = std::sqrt(cb2);
  const double cs = sb > 0.0 ? n[2] / sb : 1.0, ss = sb > 0.0 ? n[1] / sb : 0.0;
  const double cd = cb > 0.0 ? n[0] / cb : 1.0, sd = cb > 0.0 ? n[3] / cb : 0.0;
  return {cs * cd + ss * sd, ss * cd - cs * sd, cs * cd - ss * sd, ss * cd + cs * sd};
}

// The chart's tangent directions turn the frame rigidly: at x = 0, moving along u gives dk = u, du = −k, dv = 0,
// and along v gives dk = v, du = 0, dv = −k. So each projected vector c = (c1, c2, c3) = (u·w, v·w, k·w) has
// dc/dx0 = (−c3, 0, c1) and dc/dx1 = (0, −c3, c2), and the Jacobian costs no extra square root or division.
// It is filled by add_jacobian() only for the states Newton keeps: a rejected line-search trial needs r alone.
ConeState evaluate_residual(const Problem& p, const Axis& ax) noexcept {
  ConeState s;
  s.a = {ax.u.dot(p.w0), ax.v.dot(p.w0), ax.k.dot(p.w0)};
  s.b = {ax.u.dot(p.wT), ax.v.dot(p.wT), ax.k.dot(p.wT)};
  s.n = {p.rel_w, ax.u.dot(p.rel_vec), ax.v.dot(p.rel_vec), ax.k.dot(p.rel_vec)};
  const double n0 = s.n[0], n1 = s.n[1], n2 = s.n[2], n3 = s.n[3];
  const double cb2 = n0 * n0 + n3 * n3;
  const double sb2 = n1 * n1 + n2 * n2;
  const double prod = cb2 * sb2;
  const bool use0 = p.mode == Mode::both || p.mode == Mode::start_only;
  const bool use1 = p.mode == Mode::both || p.mode == Mode::end_only;
  if (!(prod > 0.0)) {
    const EndPhases e = end_phases(s.n);
    s.r = {use0 ? (s.a.x() * e.cos_g0 - s.a.y() * e.sin_g0) * p.inv_scale : 0.0,
           use1 ? (s.b.x() * e.cos_g1 - s.b.y() * e.sin_g1) * p.inv_scale : 0.0};
    return s;
  }
  // cos Γ0, sin Γ0, cos Γ1, sin Γ1 are P0/D, S0/D, P1/D, S1/D (see end_phases).
  const double inv_D = 1.0 / std::sqrt(prod);
  const double P0 = n2 * n0 + n1 * n3, S0 = n1 * n0 - n2 * n3;
  const double P1 = n2 * n0 - n1 * n3, S1 = n1 * n0 + n2 * n3;
  // (sin Γ, cos Γ) must be parallel to (a1, a2): the component of (a1, a2) across that direction.
  const double r1 = (s.a.x() * P0 - s.a.y() * S0) * inv_D;
  const double r2 = (s.b.x() * P1 - s.b.y() * S1) * inv_D;
  s.r = {use0 ? r1 * p.inv_scale : 0.0, use1 ? r2 * p.inv_scale : 0.0};
  return s;
}

void add_jacobian(const Problem& p, ConeState& s) noexcept {
  const double n0 = s.n[0], n1 = s.n[1], n2 = s.n[2], n3 = s.n[3];
  const double cb2 = n0 * n0 + n3 * n3;
  const double sb2 = n1 * n1 + n2 * n2;
  const double prod = cb2 * sb2;
  s.J.setZero();
  if (!(prod > 0.0)) return;
  const bool use0 = p.mode == Mode::both || p.mode == Mode::start_only;
  const bool use1 = p.mode == Mode::both || p.mode == Mode::end_only;
  const double inv_D = 1.0 / std::sqrt(prod);
  const double P0 = n2 * n0 + n1 * n3, S0 = n1 * n0 - n2 * n3;
  const double P1 = n2 * n0 - n1 * n3, S1 = n1 * n0 + n2 * n3;
  const Vec3& a = s.a;
  const Vec3& b = s.b;
  const double r1 = (a.x() * P0 - a.y() * S0) * inv_D;
  const double r2 = (b.x() * P1 - b.y() * S1) * inv_D;
  for (int i = 0; i < 2; ++i) {
    const double da1 = i == 0 ? -a.z() : 0.0, da2 = i == 0 ? 0.0 : -a.z();
    const double db1 = i == 0 ? -b.z() : 0.0, db2 = i == 0 ? 0.0 : -b.z();
    const double dn1 = i == 0 ? -n3 : 0.0, dn2 = i == 0 ? 0.0 : -n3, dn3 = i == 0 ? n1 : n2;
    const double dlogD = n3 * dn3 / cb2 + (n1 * dn1 + n2 * dn2) / sb2;
    const double dP0 = n0 * dn2 + n3 * dn1 + n1 * dn3, dS0 = n0 * dn1 - n3 * dn2 - n2 * dn3;
    const double dP1 = n0 * dn2 - n3 * dn1 - n1 * dn3, dS1 = n0 * dn1 + n3 * dn2 + n2 * dn3;
    const double dr1 = (da1 * P0 + a.x() * dP0 - da2 * S0 - a.y() * dS0) * inv_D - r1 * dlogD;
    const double dr2 = (db1 * P1 + b.x() * dP1 - db2 * S1 - b.y() * dS1) * inv_D - r2 * dlogD;
    s.J(0, i) = use0 ? dr1 * p.inv_scale : 0.0;
    s.J(1, i) = use1 ? dr2 * p.inv_scale : 0.0;
  }
}

ConeState evaluate(const Problem& p, const Axis& ax) noexcept {
  ConeState s = evaluate_residual(p, ax);
  add_jacobian(p, s);
  return s;
}

double law_cost(const std::array<double, 8>& c) noexcept {
  ConicalLaw law;
  law.c = c;
  return law.cost();
}

/// One solution of the z-y-z decomposition: Γ(0), Γ(1), B(1).
struct EndAngles {
  double G0, G1, B;
};

/// The principal decomposition (B(1) ∈ [0, π]) of N; the other solutions are the branches below.
EndAngles principal_angles(const Eigen::Vector4d& n) noexcept {
  const double half_diff = std::atan2(n[3], n[0]);
  const double half_sum = std::atan2(n[1], n[2]);
  return {half_sum - half_diff, half_sum + half_diff, 2.0 * std::atan2(std::hypot(n[1], n[2]), std::hypot(n[0], n[3]))};
}

// Every root in the axis expands over branches that leave the residual unchanged: the sign of B (with Γ → Γ + π
// at both ends), B(1) + 2πm (m odd is −ΛT), and Γ(1) + 2πj. The cubic part of J is a convex quadratic in each
// winding, minimal near B(1) = (B'(0) + B'(1))/2 and Γ(1) − Γ(0) = (Γ'(0) + Γ'(1))/2; a discrete descent from
// there settles the B'²Γ'² term's influence.
Branch best_branch(const ConeState& s, const EndAngles& principal) noexcept {
  Branch best;
  // The shift by π of the second sign only flips the signs of sin and cos: one sincos per end serves both.
  const double sin_G0 = std::sin(principal.G0), cos_G0 = std::cos(principal.G0);
  const double sin_G1 = std::sin(principal.G1), cos_G1 = std::cos(principal.G1);
  for (const double sign : {1.0, -1.0}) {
    const double shift = sign > 0.0 ? 0.0 : kPi;
    const double G0 = principal.G0 + shift;
    const double G1 = principal.G1 + shift;
    const double B = sign * principal.B;
    const double B1_0 = sign * (s.a.x() * sin_G0 + s.a.y() * cos_G0);
    const double B1_1 = sign * (s.b.x() * sin_G1 + s.b.y() * cos_G1);
    auto coefficients = [&](int m, int j) {
      return conical_coefficients(B + kTwoPi * m, B1_0, B1_1, G0, G1 + kTwoPi * j, s.a.z(), s.b.z());
    };
    int m = static_cast<int>(std::lround((0.5 * (B1_0 + B1_1) - B) / kTwoPi));
    int j = static_cast<int>(std::lround((0.5 * (s.a.z() + s.b.z()) - (G1 - G0)) / kTwoPi));
    double J = law_cost(coefficients(m, j));
    constexpr int kMaxMoves = 16;
    for (int move = 0; move < kMaxMoves; ++move) {
      constexpr std::array<std::array<int, 2>, 4> kSteps{{{1, 0}, {-1, 0}, {0, 1}, {0, -1}}};
      int best_step = -1;
      for (int i = 0; i < 4; ++i) {
        const double Ji = law_cost(coefficients(m + kSteps[i][0], j + kSteps[i][1]));
        if (Ji < J) {
          J = Ji;
          best_step = i;
        }
      }
      if (best_step < 0) break;
      m += kSteps[best_step][0];
      j += kSteps[best_step][1];
    }
    if (J < best.J) {
      best.J = J;
      best.c = coefficients(m, j);
    }
  }
  return best;
}

Branch best_branch(const ConeState& s) noexcept {
  return best_branch(s, principal_angles(s.n));
}

struct Counters {
  int evaluations = 0;
  int iterations = 0;
};

/// Damped Gauss–Newton (Levenberg–Marquardt) on the sphere of axes. With one residual identically zero the same
/// step is the minimum-norm projection onto the root curve, which is what the family search needs.
struct Root {
  Axis axis;
  double residual = kInf;
  bool converged = false;
};

/// The same root up to k → −k.
bool same_axis(const Vec3& a, const Vec3& b, double cos_tolerance = 1e-9) noexcept {
  return std::abs(a.dot(b)) > 1.0 - cos_tolerance;
}

/// Whether the Newton step from ax lands on one of known[0..count): within a fraction of the step's own length,
/// for a step short enough that the linear model holds. Newton from there converges to that root, so the run can
/// stop before spending the iterations that would only confirm it.
bool step_lands_on_known(const Axis& ax, const Vec2& step, const Axis* known, int count) noexcept {
  constexpr double kMaxTrustedStep = 0.2;  // rad
  constexpr double kLandingFraction = 0.3;
  const double step_norm = step.norm();
  if (count == 0 || !(step_norm < kMaxTrustedStep)) return false;
  const Vec3 predicted = ax.k + step[0] * ax.u + step[1] * ax.v;
  // |predicted/|predicted| − (±known)| for the nearer sign, from the cross product: no normalisation needed.
  const double limit2 = kLandingFraction * kLandingFraction * step_norm * step_norm * predicted.squaredNorm();
  for (int i = 0; i < count; ++i) {
    if (predicted.cross(known[i].k).squaredNorm() < limit2) return true;
  }
  return false;
}

/// known[0..known_count): roots already found. A run that is closing in on one of them (its Newton step lands on
/// it, or a small residual with the axis within ~1e-4 rad) can only end there, so it stops early and reports no
/// new root. Most seeds after the first two end this way.
Root newton(const Problem& p, const Axis& seed, int max_iterations, double tolerance, Counters& n,
            const Axis* known = nullptr, int known_count = 0) noexcept {
  constexpr double kNearRootResidual = 1e-4;
  constexpr double kNearRootCos = 1e-8;
  constexpr double kMaxStep = 0.5;  // rad on the sphere: keeps the linear model honest
  constexpr int kMaxHalvings = 10;
  Root root{seed, kInf, false};
  ConeState s = evaluate(p, root.axis);
  ++n.evaluations;
  double rn = s.r.norm();
  // Newton near a root gains digits every step; a run that has not gained one in a while is in a valley with no
  // root and is abandoned (most seeds of a no-root case end here, and they dominate its cost).
  constexpr int kStallWindow = 6;
  double rn_window = rn;
  for (int it = 0; it < max_iterations; ++it) {
    root.residual = rn;
    if (rn <= tolerance) {
      root.converged = true;
      return root;
    }
    if (it > 0 && it % kStallWindow == 0) {
      if (rn > 0.1 * rn_window) break;
      rn_window = rn;
    }
    ++n.iterations;
    const Mat2& J = s.J;
    const Mat2 JtJ = J.transpose() * J;
    const double mu = 1e-12 * (JtJ.trace() + 1e-30);
    // (JᵀJ + μI) step = −Jᵀr, symmetric 2×2: by its inverse (a factorisation object costs more than the solve).
    const double a11 = JtJ(0, 0) + mu, a12 = JtJ(0, 1), a22 = JtJ(1, 1) + mu;
    const Vec2 g = J.transpose() * s.r;
    const double inv_det = 1.0 / (a11 * a22 - a12 * a12);
    Vec2 step{-(a22 * g[0] - a12 * g[1]) * inv_det, -(a11 * g[1] - a12 * g[0]) * inv_det};
    if (!step.allFinite()) return root;
    if (step.norm() > kMaxStep) step *= kMaxStep / step.norm();
    if (step_lands_on_known(root.axis, step, known, known_count)) return {root.axis, rn, false};
    bool accepted = false;
    for (int h = 0; h < kMaxHalvings && !accepted; ++h, step *= 0.5) {
      const Axis trial = chart(root.axis, step);
      const ConeState ts = evaluate_residual(p, trial);
      ++n.evaluations;
      const double tn = ts.r.norm();
      if (tn < rn) {
        root.axis = trial;
        s = ts;
        add_jacobian(p, s);
        rn = tn;
        accepted = true;
      }
    }
    if (!accepted) break;
    if (rn < kNearRootResidual && rn > tolerance) {
      for (int i = 0; i < known_count; ++i) {
        if (same_axis(known[i].k, root.axis.k, kNearRootCos)) return {root.axis, rn, false};
      }
    }
  }
  root.residual = rn;
  root.converged = rn <= tolerance;
  return root;
}

// Seeds: directions the boundary data single out, then a fixed spread over the hemisphere of axes.
constexpr int kGridSeeds = 24;
constexpr int kMaxSeeds = 16 + kGridSeeds;

struct Seeds {
  std::array<Vec3, kMaxSeeds> k;
  int count = 0;
  void add(const Vec3& v) noexcept {
    const double nv = v.norm();
    if (count < kMaxSeeds && nv > 1e-9) k[count++] = v / nv;
  }
};

const std::array<Vec3, kGridSeeds>& hemisphere_grid() noexcept {
  // Fibonacci points on the upper hemisphere: near-uniform without a tuning parameter.
  static const std::array<Vec3, kGridSeeds> grid = [] {
    std::array<Vec3, kGridSeeds> g;
    const double golden = kPi * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < kGridSeeds; ++i) {
      const double z = 1.0 - (i + 0.5) / kGridSeeds;
      const double rho = std::sqrt(1.0 - z * z);
      g[i] = Vec3{rho * std::cos(golden * i), rho * std::sin(golden * i), z};
    }
    return g;
  }();
  return grid;
}

/// Seeds in order of use: those the caller puts first (near a half turn), then the directions the data single
/// out, then the grid. The order is by yield, measured on 20,000 random manoeuvres: e⊥ finds a root in 95 % of
/// the cases and ωT − ω0, ω0, ωT most often find the other of its pair; the cross products mostly lead back to
/// e⊥'s root and come last.
void add_standard_seeds(const Problem& p, Seeds& s) noexcept {
  const Vec3 e = p.rel_vec.norm() > 1e-12 ? Vec3(p.rel_vec.normalized()) : Vec3::UnitZ();
  s.add(e.unitOrthogonal());  // plane rotations are exact with an axis perpendicular to e
  s.add(p.wT - p.w0);
  s.add(p.w0);
  s.add(p.wT);
  s.add(e + 0.05 * e.unitOrthogonal());  // e itself is a degenerate point of the decomposition
  s.add(e.cross(p.w0));
  s.add(p.w0.cross(p.wT));
  s.add(e.cross(p.wT));
  for (const Vec3& g : hemisphere_grid()) s.add(g);
}

constexpr int kMaxRoots = kMaxSeeds + 4;
/// |scal(Λ̃0 ∘ ΛT)| below which the half-turn circle is searched, and below which it is taken as exact.
constexpr double kHalfTurnRegion = 0.05;
constexpr double kExactHalfTurn = 1e-10;

struct RootSet {
  std::array<Axis, kMaxRoots> axis;
  int count = 0;
  bool add(const Axis& a) noexcept {
    for (int i = 0; i < count; ++i) {
      if (same_axis(axis[i].k, a.k)) return false;
    }
    if (count < kMaxRoots) axis[count++] = a;
    return true;
  }
};

struct Candidate {
  Axis axis;
  Branch branch;
};

/// Along a curve of roots (one rate zero): step along the tangent, project back with Newton, keep what lowers J;
/// halve the step when neither direction helps. J is smooth along the curve per branch and the minimum over
/// branches is continuous, so a pattern search converges without derivatives of J.
Candidate minimise_on_curve(const Problem& p, const Candidate& start, double tolerance, Counters& n) noexcept {
  constexpr int kMaxPatternSteps = 80;
  constexpr int kProjectionIterations = 8;
  constexpr double kMinStep = 1e-7;
  constexpr double kMaxStep = 0.5;
  Candidate best = start;
  double h = 0.25;
  for (int it = 0; it < kMaxPatternSteps && h > kMinStep; ++it) {
    const ConeState s = evaluate(p, best.axis);
    ++n.evaluations;
    // One residual row is identically zero; the other's gradient is normal to the curve.
    const Mat2& J = s.J;
    const Vec2 g = J.row(0).transpose() + J.row(1).transpose();
    if (!(g.norm() > 0.0)) break;
    const Vec2 tangent = Vec2{-g[1], g[0]} / g.norm();
    bool moved = false;
    for (const double dir : {1.0, -1.0}) {
      const Root r = newton(p, chart(best.axis, dir * h * tangent), kProjectionIterations, tolerance, n);
      if (!r.converged) continue;
      const Branch b = best_branch(evaluate(p, r.axis));
      ++n.evaluations;
      if (b.J < best.branch.J) {
        best = {r.axis, b};
        moved = true;
        break;
      }
    }
    h = moved ? std::min(2.0 * h, kMaxStep) : 0.5 * h;
  }
  return best;
}

// Near a half turn the decomposition degenerates on the circle of axes perpendicular to the eigen-axis: there
// cos(B(1)/2) = 0, and N fixes only Γ(0) + Γ(1). Γ(0) is then free to satisfy the first rate equation and the
// second becomes one equation on the circle. At exactly 180° these are roots the regular residual cannot see;
// just below 180° they are the limits of regular roots whose basins shrink to nothing, so they seed Newton.
constexpr int kHalfTurnScan = 180;
constexpr int kHalfTurnBisections = 60;
constexpr int kMaxHalfTurnRoots = 4;

struct HalfTurnRoot {
  Axis axis;
  EndAngles angles{};
};

struct HalfTurnValue {
  Axis axis;
  EndAngles angles{};
  double r2 = 0.0;
};

HalfTurnValue half_turn_value(const Problem& p, const Vec3& e, const Vec3& p1, const Vec3& p2, double psi) noexcept {
  HalfTurnValue v;
  v.axis = make_axis(std::cos(psi) * p1 + std::sin(psi) * p2, e);
  const ConeState s = evaluate(p, v.axis);
  const double half_sum = std::atan2(s.n[1], s.n[2]);
  v.angles.G0 = std::atan2(s.a.x(), s.a.y());
  v.angles.G1 = 2.0 * half_sum - v.angles.G0;
  v.angles.B = kPi;
  v.r2 = (s.b.x() * std::cos(v.angles.G1) - s.b.y() * std::sin(v.angles.G1)) / p.residual_scale;
  return v;
}

int half_turn_roots(const Problem& p, double tolerance, std::array<HalfTurnRoot, kMaxHalfTurnRoots>& out,
                    Counters& n) noexcept {
  if (p.mode != Mode::both || p.rel_vec.norm() < 0.5) return 0;
  const Vec3 e = p.rel_vec.normalized();
  const Vec3 p1 = e.unitOrthogonal();
  const Vec3 p2 = e.cross(p1);
  int count = 0;
  // ψ and ψ + π are the axes k and −k: the same root, so half the circle suffices.
  HalfTurnValue prev = half_turn_value(p, e, p1, p2, 0.0);
  for (int i = 1; i <= kHalfTurnScan && count < kMaxHalfTurnRoots; ++i) {
    const double psi_hi = kPi * i / kHalfTurnScan;
    const HalfTurnValue next = half_turn_value(p, e, p1, p2, psi_hi);
    if ((prev.r2 <= 0.0) != (next.r2 <= 0.0)) {
      double lo = psi_hi - kPi / kHalfTurnScan, hi = psi_hi;
      const bool lo_negative = prev.r2 <= 0.0;
      for (int it = 0; it < kHalfTurnBisections; ++it) {
        const double mid = 0.5 * (lo + hi);
        ((half_turn_value(p, e, p1, p2, mid).r2 <= 0.0) == lo_negative ? lo : hi) = mid;
      }
      n.evaluations += kHalfTurnBisections;
      // A jump of Γ(0) by π where (a1, a2) passes through zero flips the sign without a root: check the value.
      const HalfTurnValue root = half_turn_value(p, e, p1, p2, 0.5 * (lo + hi));
      if (std::abs(root.r2) <= tolerance) out[count++] = {root.axis, root.angles};
    }
    prev = next;
  }
  n.evaluations += kHalfTurnScan;
  return count;
}

Problem make_problem(const BoundaryConditions& bc) noexcept {
  Problem p;
  p.w0 = bc.w0;
  p.wT = bc.wT;
  const Quat rel = bc.q0.conjugate() * bc.qT;
  p.rel_w = rel.w();
  p.rel_vec = rel.vec();
  p.residual_scale = 1.0 + bc.w0.norm() + bc.wT.norm();
  p.inv_scale = 1.0 / p.residual_scale;
  // Below this a rate is zero to the verification's resolution (1e-9), and its equation is treated as empty.
  constexpr double kZeroRate = 1e-12;
  const bool z0 = bc.w0.norm() <= kZeroRate;
  const bool zT = bc.wT.norm() <= kZeroRate;
  p.mode = z0 && zT ? Mode::none : z0 ? Mode::end_only : zT ? Mode::start_only : Mode::both;
  return p;
}

/// The law of one root: Q from the frame, then α1, α2 and the frame's turn δ about i3 folded into Γ.
/// The axis is taken with k3 ≥ 0, so |α1| ≤ π/2 as in the paper's example: k → −k is the frame turned by π about
/// its first axis, which maps Γ to π − Γ and leaves B alone.
ConicalLaw to_law(const BoundaryConditions& bc, const Candidate& cand) noexcept {
  const bool flip = cand.axis.k.z() < 0.0;
  const double s = flip ? -1.0 : 1.0;
  Eigen::Matrix3d R;
  R.row(0) = cand.axis.u;
  R.row(1) = s * cand.axis.v;
  R.row(2) = s * cand.axis.k;
  std::array<double, 8> c = cand.branch.c;
  if (flip) {
    for (int i : {1, 3, 6}) c[i] = -c[i];
    c[7] = kPi - c[7];
  }
  const ConeFrameAngles f = decompose_cone_frame(Quat(R));
  ConicalLaw law;
  law.q0 = bc.q0;
  law.alpha1 = f.alpha1;
  law.alpha2 = f.alpha2;
  law.c = c;
  law.c[7] += f.delta;
  return law;
}

/// The closed form's own boundary values: guards the branch bookkeeping before the independent check in solve().
double closed_form_mismatch(const BoundaryConditions& bc, const ConicalLaw& law) noexcept {
  const KinematicState s0 = law.at(0.0);
  const KinematicState s1 = law.at(1.0);
  return std::max(
      {(s0.w - bc.w0).norm(), (s1.w - bc.wT).norm(), attitude_residual(s1.q, bc.qT), attitude_residual(s0.q, bc.q0)});
}

template <std::size_t K>
void sort_by_cost(std::array<Candidate, K>& cands, int count) noexcept {
  std::sort(cands.begin(), cands.begin() + count,
            [](const Candidate& x, const Candidate& y) { return x.branch.J < y.branch.J; });
}

}  // namespace

Result<ConicalLaw> solve_quasi_optimal(const BoundaryConditions& bc, const QuasiOptimalOptions& opt,
                                       QuasiOptimalReport* report) noexcept {
  const Problem p = make_problem(bc);
  Counters n;
  QuasiOptimalReport rep;

  std::array<Candidate, kMaxRoots> cands;
  int count = 0;
  if (p.mode == Mode::none) {
    // Rest to rest: every axis is a root. An axis perpendicular to the eigen-axis reproduces the plane rotation,
    // the true optimum, so no other member of the family can be cheaper.
    const Vec3 e = p.rel_vec.norm() > 1e-12 ? Vec3(p.rel_vec.normalized()) : Vec3::UnitZ();
    const Axis ax = make_axis(e.unitOrthogonal(), e);
    cands[count++] = {ax, best_branch(evaluate(p, ax))};
    rep.family = true;
    rep.roots_found = 1;
  } else {
    Seeds seeds;
    std::array<HalfTurnRoot, kMaxHalfTurnRoots> half_turn;
    const int n_half_turn = std::abs(p.rel_w) < kHalfTurnRegion ? half_turn_roots(p, 1e-9, half_turn, n) : 0;
    for (int i = 0; i < n_half_turn; ++i) {
      if (std::abs(p.rel_w) <= kExactHalfTurn) {
        // At the half turn itself the regular residual is undefined on the circle; take the root as it is.
        const ConeState s = evaluate(p, half_turn[i].axis);
        if (count < kMaxRoots) cands[count++] = {half_turn[i].axis, best_branch(s, half_turn[i].angles)};
      }
      // Just off the circle, on both sides: the regular root lies within about |scal N| of it.
      const Vec3 e = p.rel_vec.normalized();
      for (const double side : {1.0, -1.0}) seeds.add(half_turn[i].axis.k + side * 2.0 * std::abs(p.rel_w) * e);
    }
    add_standard_seeds(p, seeds);

    // Isolated roots come in pairs (they are born and die in folds), so once roots_wanted are in hand further
    // seeds rarely add one; on a family every seed lands on a new point, and family_starts of them are enough.
    // An odd count means the other root of a pair was missed: then every seed is used before giving up on it
    // (unless a single root was asked for).
    const bool isolated = p.mode == Mode::both;
    const int wanted = isolated ? opt.roots_wanted : opt.family_starts;
    const int max_seeds = std::min(seeds.count, opt.max_seeds + 2 * n_half_turn);
    RootSet roots;
    int tried = 0;
    auto unpaired = [&] { return isolated && wanted > 1 && roots.count % 2 == 1; };
    auto enough = [&] { return wanted > 0 && roots.count >= wanted && !unpaired() && tried >= opt.min_seeds; };
    for (; tried < (unpaired() ? seeds.count : max_seeds) && !enough(); ++tried) {
      const Vec3& k = seeds.k[tried];  // unit (Seeds::add): the frame needs no normalisation
      const Vec3 u = k.unitOrthogonal();
      const Root r = newton(p, Axis{u, k.cross(u), k}, opt.max_newton_iterations, opt.residual_tolerance, n,
                            roots.axis.data(), p.mode == Mode::both ? roots.count : 0);
      if (r.converged) roots.add(r.axis);
    }
    rep.seeds_tried = tried;
    rep.roots_found = roots.count + count;
    for (int i = 0; i < roots.count && count < kMaxRoots; ++i) {
      ++n.evaluations;
      cands[count++] = {roots.axis[i], best_branch(evaluate(p, roots.axis[i]))};
    }
    if (p.mode != Mode::both) {
      // The roots found lie on the curve(s) of the family; descend from the cheapest few.
      rep.family = true;
      sort_by_cost(cands, count);
      for (int i = 0; i < std::min(count, opt.family_starts); ++i) {
        cands[i] = minimise_on_curve(p, cands[i], opt.residual_tolerance, n);
      }
    }
  }
  rep.residual_evaluations = n.evaluations;
  rep.newton_iterations = n.iterations;

  sort_by_cost(cands, count);
  constexpr double kClosedFormTolerance = 1e-10;
  for (int i = 0; i < count; ++i) {
    const ConicalLaw law = to_law(bc, cands[i]);
    if (closed_form_mismatch(bc, law) <= kClosedFormTolerance * p.residual_scale) {
      if (report != nullptr) *report = rep;
      return law;
    }
  }
  if (report != nullptr) *report = rep;
  return Error(ErrorCode::no_root,
               "quasi_optimal: the consistency equations (7.13)-(7.15) in the cone angles have no root from %d seeds",
               rep.seeds_tried);
}

}  // namespace poinsot::solver
