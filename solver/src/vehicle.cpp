#include "poinsot/solver/vehicle.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>

#include "poinsot/solver/profile.hpp"

namespace poinsot::solver {
namespace {

constexpr double kSymmetryTolerance = 1e-9;  // relative to the largest entry
constexpr double kTriangleTolerance = 1e-9;  // relative to the sum of the moments
// Smallest / largest principal moment accepted: below it I⁻¹ would dominate every torque computation (spacecraft
// are within 1e-2; the bound only keeps the numerics finite).
constexpr double kMinMomentRatio = 1e-6;

// Peaks: components |M_x|, |M_y|, |M_z|, |M|, |ω|, |ε| of a profile, in physical units.
constexpr int kPeakComponents = 6;
using Values = std::array<double, kPeakComponents>;
// Scan density: the profiles' components oscillate at most at the body rate, so samples per radian of the peak
// dimensionless rate bound the spacing to a small fraction of a period.
constexpr int kMinScan = 257;
constexpr int kMaxScan = 8193;
constexpr double kScanPerRadian = 32.0;
constexpr int kGoldenIterations = 30;  // bracket of two samples shrunk by 0.618^30 ≈ 5e-7
// Local maxima below this fraction of the running largest sample cannot be the peak: the sampling error of a
// smooth function at this density is far smaller.
constexpr double kRefineFraction = 0.9;

// Gauss–Legendre, 8 nodes on [−1, 1].
constexpr std::array<double, 4> kGLx{0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
constexpr std::array<double, 4> kGLw{0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};

struct Evaluator {
  const Profile& profile;
  const Vehicle* vehicle;
  Values operator()(double tau) const noexcept {
    const KinematicState s = profile.at(tau * profile.T_s());
    Values v{};
    if (vehicle) {
      const Vec3 M = feedforward_torque(vehicle->inertia_kg_m2, s.w, s.eps);
      v = {std::abs(M.x()), std::abs(M.y()), std::abs(M.z()), M.norm(), 0.0, 0.0};
    }
    v[4] = s.w.norm();
    v[5] = s.eps.norm();
    return v;
  }
};

struct Peaks {
  Values value{};
  Values tau{};
};

int scan_count(const Profile& p) noexcept {
  const double peak_nd = p.peak_w_rad_s() * p.T_s();
  const double n = std::ceil(kScanPerRadian * std::max(1.0, peak_nd)) + 1.0;
  return static_cast<int>(std::clamp(n, static_cast<double>(kMinScan), static_cast<double>(kMaxScan)));
}

// Largest value of component k on [a, b] around an interior sample maximum (golden section).
void refine(const Evaluator& f, int k, double a, double b, Peaks& peaks) noexcept {
  constexpr double g = 0.6180339887498949;
  const auto ku = static_cast<std::size_t>(k);
  double x1 = b - g * (b - a), x2 = a + g * (b - a);
  double f1 = f(x1)[ku], f2 = f(x2)[ku];
  for (int i = 0; i < kGoldenIterations; ++i) {
    if (f1 > f2) {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - g * (b - a);
      f1 = f(x1)[ku];
    } else {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + g * (b - a);
      f2 = f(x2)[ku];
    }
  }
  const double x = f1 > f2 ? x1 : x2;
  const double v = std::max(f1, f2);
  if (v > peaks.value[ku]) {
    peaks.value[ku] = v;
    peaks.tau[ku] = x;
  }
}

Peaks scan(const Profile& profile, const Vehicle* vehicle) noexcept {
  const Evaluator f{profile, vehicle};
  const int n = scan_count(profile);
  const double h = 1.0 / (n - 1);
  Peaks peaks;
  Values prev2{}, prev1 = f(0.0);
  peaks.value = prev1;
  for (int i = 1; i < n; ++i) {
    const double tau = i == n - 1 ? 1.0 : i * h;
    const Values cur = f(tau);
    for (int k = 0; k < kPeakComponents; ++k) {
      const auto ku = static_cast<std::size_t>(k);
      if (cur[ku] > peaks.value[ku]) {
        peaks.value[ku] = cur[ku];
        peaks.tau[ku] = tau;
      }
      const bool interior_max = i >= 2 && prev1[ku] >= prev2[ku] && prev1[ku] >= cur[ku];
      if (interior_max && prev1[ku] >= kRefineFraction * peaks.value[ku] && prev1[ku] > 0.0) {
        refine(f, k, (i - 2) * h, tau, peaks);
      }
    }
    prev2 = prev1;
    prev1 = cur;
  }
  return peaks;
}

}  // namespace

Result<Vehicle> validate_vehicle(const Vehicle& vehicle) noexcept {
  const Mat3& I = vehicle.inertia_kg_m2;
  if (!I.allFinite()) return Error(ErrorCode::non_finite, "inertia_kg_m2 has a non-finite entry");
  const double largest = I.cwiseAbs().maxCoeff();
  if (!(largest > 0.0)) return Error(ErrorCode::bad_inertia, "inertia_kg_m2 is zero");
  const double asym = (I - I.transpose()).cwiseAbs().maxCoeff();
  if (asym > kSymmetryTolerance * largest) {
    return Error(ErrorCode::bad_inertia, "inertia_kg_m2 is not symmetric (largest |I_ij - I_ji| = %.3g kg*m^2)", asym);
  }
  Vehicle out;
  out.inertia_kg_m2 = 0.5 * (I + I.transpose());
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(out.inertia_kg_m2, Eigen::EigenvaluesOnly);
  const Vec3& m = eig.eigenvalues();  // ascending
  if (!(m[0] > 0.0)) {
    return Error(ErrorCode::bad_inertia,
                 "inertia_kg_m2 is not positive definite (principal moments %.6g, %.6g, %.6g kg*m^2)", m[0], m[1],
                 m[2]);
  }
  if (m[0] < kMinMomentRatio * m[2]) {
    return Error(ErrorCode::bad_inertia,
                 "principal moments %.6g, %.6g, %.6g kg*m^2: the smallest is below %.0e of the largest (a thin rod, "
                 "which Euler's equations cannot steer about its axis)",
                 m[0], m[1], m[2], kMinMomentRatio);
  }
  if (m[2] > m[0] + m[1] + kTriangleTolerance * m.sum()) {
    return Error(ErrorCode::bad_inertia,
                 "principal moments %.6g, %.6g, %.6g kg*m^2 violate the triangle inequality (largest > sum of the "
                 "other two): no rigid body has them",
                 m[0], m[1], m[2]);
  }
  return out;
}

double inertia_scale_kg_m2(const Vehicle& vehicle) noexcept {
  return vehicle.inertia_kg_m2.trace() / 3.0;
}

TorqueSummary torque_summary(const Profile& profile, const Vehicle& vehicle) noexcept {
  TorqueSummary s;
  const double T = profile.T_s();
  const double peak_nd = profile.peak_w_rad_s() * T;
  const int panels = static_cast<int>(std::clamp(std::ceil(4.0 * std::max(4.0, peak_nd)), 16.0, 4096.0));
  const double width = T / panels;
  double J = 0.0;
  for (int p = 0; p < panels; ++p) {
    const double mid = (p + 0.5) * width;
    double panel = 0.0;
    for (std::size_t k = 0; k < kGLx.size(); ++k) {
      for (double sign : {-1.0, 1.0}) {
        const KinematicState st = profile.at(mid + sign * 0.5 * width * kGLx[k]);
        panel += kGLw[k] * feedforward_torque(vehicle.inertia_kg_m2, st.w, st.eps).squaredNorm();
      }
    }
    J += 0.5 * width * panel;
  }
  s.J_torque = J;
  const Peaks peaks = scan(profile, &vehicle);
  for (int i = 0; i < 3; ++i) {
    s.peak_axis_Nm[i] = peaks.value[static_cast<std::size_t>(i)];
    s.peak_axis_t_s[i] = peaks.tau[static_cast<std::size_t>(i)] * T;
  }
  s.peak_norm_Nm = peaks.value[3];
  s.peak_norm_t_s = peaks.tau[3] * T;
  return s;
}

double torque_cost(const Profile& profile, const Vehicle& vehicle) noexcept {
  return torque_summary(profile, vehicle).J_torque;
}

Result<ActuatorLimits> validate_limits(const ActuatorLimits& limits, bool have_vehicle) noexcept {
  if (!limits.torque_Nm.allFinite() || !std::isfinite(limits.rate_rad_s) || !std::isfinite(limits.accel_rad_s2)) {
    return Error(ErrorCode::non_finite, "limits: a limit is not finite");
  }
  if (limits.torque_Nm.maxCoeff() > 0.0 && !have_vehicle) {
    return Error(ErrorCode::bad_request, "limits.torque_Nm needs the vehicle's inertia_kg_m2");
  }
  if (limits.torque_Nm.minCoeff() < 0.0 || limits.rate_rad_s < 0.0 || limits.accel_rad_s2 < 0.0) {
    return Error(ErrorCode::bad_request, "limits must be positive (absent means no limit)");
  }
  return limits;
}

const char* to_string(LimitKind kind) noexcept {
  switch (kind) {
    case LimitKind::none:
      return "none";
    case LimitKind::torque_x:
      return "torque_Nm[0]";
    case LimitKind::torque_y:
      return "torque_Nm[1]";
    case LimitKind::torque_z:
      return "torque_Nm[2]";
    case LimitKind::rate:
      return "rate_rad_s";
    case LimitKind::accel:
      return "accel_rad_s2";
  }
  return "unknown";
}

LimitCheck check_limits(const Profile& profile, const Vehicle* vehicle, const ActuatorLimits& limits) noexcept {
  LimitCheck r;
  if (!limits.any()) return r;
  const bool torque = vehicle != nullptr && limits.torque_Nm.maxCoeff() > 0.0;
  const Peaks peaks = scan(profile, torque ? vehicle : nullptr);
  auto consider = [&](LimitKind kind, double peak, double limit, double tau) {
    if (!(limit > 0.0)) return;
    const double ratio = peak / limit;
    if (r.worst == LimitKind::none || ratio > r.worst_ratio) {
      r.worst = kind;
      r.worst_ratio = ratio;
      r.worst_peak = peak;
      r.worst_limit = limit;
      r.worst_t_s = tau * profile.T_s();
    }
  };
  if (torque) {
    consider(LimitKind::torque_x, peaks.value[0], limits.torque_Nm.x(), peaks.tau[0]);
    consider(LimitKind::torque_y, peaks.value[1], limits.torque_Nm.y(), peaks.tau[1]);
    consider(LimitKind::torque_z, peaks.value[2], limits.torque_Nm.z(), peaks.tau[2]);
  }
  consider(LimitKind::rate, peaks.value[4], limits.rate_rad_s, peaks.tau[4]);
  consider(LimitKind::accel, peaks.value[5], limits.accel_rad_s2, peaks.tau[5]);
  return r;
}

Result<LimitCheck> enforce_limits(const Profile& profile, const Vehicle* vehicle,
                                  const ActuatorLimits& limits) noexcept {
  const LimitCheck c = check_limits(profile, vehicle, limits);
  if (c.ok()) return c;
  return Error(ErrorCode::limit_exceeded, "%s profile exceeds %s: peak %.6g against the limit %.6g at t = %.6g s",
               to_string(profile.method()).data(), to_string(c.worst), c.worst_peak, c.worst_limit, c.worst_t_s);
}

}  // namespace poinsot::solver
