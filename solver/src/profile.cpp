#include "poinsot/solver/profile.hpp"

#include <algorithm>
#include <cmath>

namespace poinsot::solver {
namespace {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

void put_quat(LawParameters& p, const Quat& q) {
  for (double v : to_wxyz(q)) p.values[p.count++] = v;
}
void put_vec(LawParameters& p, const Vec3& v) {
  for (int i = 0; i < 3; ++i) p.values[p.count++] = v[i];
}
Quat get_quat(const LawParameters& p, std::size_t at) {
  return {p.values[at], p.values[at + 1], p.values[at + 2], p.values[at + 3]};
}
Vec3 get_vec(const LawParameters& p, std::size_t at) {
  return {p.values[at], p.values[at + 1], p.values[at + 2]};
}

// Largest value of a smooth f on [0, 1]: the best of kPeakSamples samples, then the vertex of the parabola through
// it and its neighbours, which is exact to third order in the sample spacing.
template <class F>
double sampled_max(F&& f) {
  constexpr int n = Profile::kPeakSamples;
  constexpr double h = 1.0 / (n - 1);
  int best = 0;
  double best_value = f(0.0);
  double prev = best_value;
  double before_best = best_value;
  double after_best = best_value;
  for (int i = 1; i < n; ++i) {
    const double v = f(i * h);
    if (i == best + 1) after_best = v;
    if (v > best_value) {
      best = i;
      before_best = prev;
      best_value = v;
      after_best = v;
    }
    prev = v;
  }
  if (best == 0 || best == n - 1) return best_value;
  const double curvature = before_best - 2.0 * best_value + after_best;
  if (!(curvature < 0.0)) return best_value;
  const double offset = 0.5 * (before_best - after_best) / curvature;  // in samples, within (−½, ½)
  return std::max(best_value, f((best + offset) * h));
}

}  // namespace

Profile::Profile(Method method, double T_s, const ConicalLaw& law) noexcept
    : method_(method), T_s_(T_s), law_(law), J_nd_(law.cost()) {
  compute_peaks();
}

Profile::Profile(Method method, double T_s, const ExtremalLaw& law) noexcept
    : method_(method), T_s_(T_s), law_(law), J_nd_(law.cost()) {
  compute_peaks();
}

Profile::Profile(Method method, double T_s, const TorqueLaw& law) noexcept : method_(method), T_s_(T_s), law_(law) {
  // ∫|ε|² by 8-node Gauss–Legendre on each knot interval: the law's own series gives ∫|M|², not ∫|ε|².
  constexpr std::array<double, 4> x{0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
  constexpr std::array<double, 4> w{0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
  constexpr double h = 1.0 / (TorqueLaw::kKnots - 1);
  for (int k = 0; k + 1 < TorqueLaw::kKnots; ++k) {
    const double mid = (k + 0.5) * h;
    for (std::size_t i = 0; i < x.size(); ++i) {
      J_nd_ += 0.5 * h * w[i] *
               (law.at(mid - 0.5 * h * x[i]).eps.squaredNorm() + law.at(mid + 0.5 * h * x[i]).eps.squaredNorm());
    }
  }
  compute_peaks();
}

void Profile::compute_peaks() noexcept {
  peak_eps_nd_ = 0.0;
  peak_w_nd_ = 0.0;
  eps_sq_bound_nd_ = 0.0;
  visit_law(law_, Overloaded{[this](const ConicalLaw& law) {
                               // |ω|² = B'² + Γ'² and |ε|² (8.7) are polynomials in t: no trigonometry needed.
                               auto w_sq = [&law](double t) {
                                 const ConicalAngles a = conical_angles(law.c, t);
                                 return a.B1 * a.B1 + a.G1 * a.G1;
                               };
                               auto eps_sq = [&law](double t) { return law.eps_sq(t); };
                               auto bound = [&law](double t) { return law.eps_sq_bound(t); };
                               peak_w_nd_ = std::sqrt(sampled_max(w_sq));
                               peak_eps_nd_ = std::sqrt(sampled_max(eps_sq));
                               eps_sq_bound_nd_ = sampled_max(bound);
                             },
                             [this](const TorqueLaw& law) {
                               for (std::size_t k = 0; k < law.knots.size(); ++k) {
                                 const KinematicState st = law.at(static_cast<double>(k) / (TorqueLaw::kKnots - 1));
                                 peak_w_nd_ = std::max(peak_w_nd_, st.w.norm());
                                 peak_eps_nd_ = std::max(peak_eps_nd_, st.eps.norm());
                               }
                               eps_sq_bound_nd_ = peak_eps_nd_ * peak_eps_nd_;
                             },
                             [this](const ExtremalLaw& law) {
                               for (std::size_t k = 0; k < law.knots.size(); ++k) {
                                 const double tau = static_cast<double>(k) / (ExtremalLaw::kKnots - 1);
                                 peak_w_nd_ = std::max(peak_w_nd_, law.knots[k].w.norm());
                                 peak_eps_nd_ = std::max(peak_eps_nd_, law.knots[k].eps.norm());
                                 eps_sq_bound_nd_ = std::max(eps_sq_bound_nd_, law.eps_sq_bound(tau));
                               }
                             }});
}

KinematicState Profile::at_nd(double tau) const noexcept {
  tau = std::clamp(tau, 0.0, 1.0);
  return visit_law(law_, [tau](const auto& law) { return law.at(tau); });
}

KinematicState Profile::at(double t_s) const noexcept {
  KinematicState s = at_nd(t_s / T_s_);
  s.w /= T_s_;
  s.eps /= T_s_ * T_s_;
  return s;
}

LawParameters Profile::parameters() const noexcept {
  LawParameters p;
  visit_law(law_, Overloaded{[&p](const ConicalLaw& law) {
                               p.kind = LawKind::conical;
                               put_quat(p, law.q0);
                               p.values[p.count++] = law.alpha1;
                               p.values[p.count++] = law.alpha2;
                               for (double v : law.c) p.values[p.count++] = v;
                             },
                             [&p](const TorqueLaw&) { p.kind = LawKind::torque; },
                             [&p](const ExtremalLaw& law) {
                               p.kind = LawKind::extremal;
                               put_quat(p, law.q0);
                               put_vec(p, law.w0);
                               put_vec(p, law.eps0);
                               put_vec(p, law.c);
                             }});
  return p;
}

Result<Profile> Profile::from_parameters(Method method, double T_s, const LawParameters& p) noexcept {
  if (!(std::isfinite(T_s) && T_s > 0.0)) return Error(ErrorCode::bad_duration, "T_s must be finite and > 0");
  if (p.count > LawParameters::kMax) return Error(ErrorCode::bad_request, "too many law parameters (%zu)", p.count);
  for (std::size_t i = 0; i < p.count; ++i) {
    if (!std::isfinite(p.values[i])) return Error(ErrorCode::non_finite, "law parameter %zu is not finite", i);
  }
  switch (p.kind) {
    case LawKind::conical: {
      if (p.count != 14) return Error(ErrorCode::bad_request, "a conical law has 14 parameters, got %zu", p.count);
      ConicalLaw law;
      law.q0 = get_quat(p, 0).normalized();
      law.alpha1 = p.values[4];
      law.alpha2 = p.values[5];
      std::copy_n(p.values.begin() + 6, 8, law.c.begin());
      return Profile(method, T_s, law);
    }
    case LawKind::extremal: {
      if (p.count != 13) return Error(ErrorCode::bad_request, "an extremal law has 13 parameters, got %zu", p.count);
      ExtremalLaw law;
      law.q0 = get_quat(p, 0).normalized();
      law.w0 = get_vec(p, 4);
      law.eps0 = get_vec(p, 7);
      law.c = get_vec(p, 10);
      law.build();
      return Profile(method, T_s, law);
    }
    case LawKind::torque:
      return Error(ErrorCode::unsupported, "a torque law travels as TorqueLawParameters, not LawParameters");
  }
  return Error(ErrorCode::bad_request, "unknown law kind %d", static_cast<int>(p.kind));
}

}  // namespace poinsot::solver
