// libFuzzer target: bytes → ManeuverSpec and method → solver::solve.
//
// Raw double bit patterns alone would almost always be rejected by validation, so each number is decoded with a
// selector byte: raw bits (NaN payloads, subnormals, huge values), a table of special values, or a finite value in a
// range the solver accepts. Quaternions can be normalised (optionally nudged within the 1e-6 tolerance), and the
// rates can be put along the eigen-axis, so the exact cases and the boundaries between methods are reached too.
#include <fuzzer/FuzzedDataProvider.h>

#include <array>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "fuzz_check.hpp"

namespace {

using poinsot::solver::Quat;
using poinsot::solver::Vec3;

double special(FuzzedDataProvider& in) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  static constexpr std::array<double, 14> table{std::numeric_limits<double>::quiet_NaN(),
                                                -std::numeric_limits<double>::quiet_NaN(),
                                                inf,
                                                -inf,
                                                0.0,
                                                -0.0,
                                                std::numeric_limits<double>::denorm_min(),
                                                std::numeric_limits<double>::min(),
                                                std::numeric_limits<double>::max(),
                                                -std::numeric_limits<double>::max(),
                                                std::numeric_limits<double>::epsilon(),
                                                1.0,
                                                -1.0,
                                                1e-300};
  return table[in.ConsumeIntegralInRange<std::size_t>(0, table.size() - 1)];
}

double number(FuzzedDataProvider& in, double typical) {
  const auto sel = in.ConsumeIntegral<std::uint8_t>();
  if (sel < 16) {
    const auto bits = in.ConsumeIntegral<std::uint64_t>();
    double v = 0.0;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  if (sel < 32) return special(in);
  const double scale = sel < 224 ? typical : typical * 1e3;
  return in.ConsumeFloatingPointInRange<double>(-scale, scale);
}

Quat quaternion(FuzzedDataProvider& in) {
  Quat q(number(in, 1.0), number(in, 1.0), number(in, 1.0), number(in, 1.0));
  const auto mode = in.ConsumeIntegral<std::uint8_t>();
  if (mode >= 64 && q.norm() > 0.0 && std::isfinite(q.norm())) {
    q.normalize();
    if (mode >= 192) q.coeffs() *= 1.0 + in.ConsumeFloatingPointInRange<double>(-2e-6, 2e-6);
  }
  return q;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace poinsot;
  FuzzedDataProvider in(data, size);
  solver::SolveOptions options;
  options.method = static_cast<solver::Method>(in.ConsumeIntegralInRange<int>(0, 4));
  // A quarter of optimal's default work budget: it still reaches every path (multiple shooting, continuation, the
  // budget's own iteration_limit), and the slowest input stays well inside libFuzzer's 10 s under ASan.
  options.optimal.max_taylor_steps = 10000;
  solver::ManeuverSpec spec;
  spec.T_s = in.ConsumeBool() ? number(in, 100.0) : static_cast<double>(in.ConsumeIntegralInRange<int>(1, 600));
  spec.q0 = quaternion(in);
  spec.qT = quaternion(in);
  const double rate_scale = 2.0 / (std::isfinite(spec.T_s) && spec.T_s > 0.0 ? spec.T_s : 1.0);
  spec.w0_rad_s = {number(in, rate_scale), number(in, rate_scale), number(in, rate_scale)};
  spec.wT_rad_s = {number(in, rate_scale), number(in, rate_scale), number(in, rate_scale)};
  if (in.ConsumeBool()) {
    // Rates along the eigen-axis of q̃0 ∘ qT (where it exists): the plane rotation and its degenerate neighbours.
    const Vec3 axis = (spec.q0.conjugate() * spec.qT).vec();
    if (axis.allFinite() && axis.norm() > 0.0) {
      const Vec3 e = axis.normalized();
      spec.w0_rad_s = e * spec.w0_rad_s.x();
      spec.wT_rad_s = e * spec.wT_rad_s.x();
    }
  }

  const auto start = std::chrono::steady_clock::now();
  const solver::Result<solver::VerifiedProfile> r = solver::solve(spec, options);
  if (std::getenv("POINSOT_FUZZ_PRINT") != nullptr) {  // replaying a reproducer: say what it was
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    std::printf(
        "{\"q0\":[%.17g,%.17g,%.17g,%.17g],\"w0_rad_s\":[%.17g,%.17g,%.17g],\"qT\":[%.17g,%.17g,%.17g,%.17g],"
        "\"wT_rad_s\":[%.17g,%.17g,%.17g],\"T_s\":%.17g,\"method\":\"%s\"}\n-> %s (%s) in %.1f ms\n",
        spec.q0.w(), spec.q0.x(), spec.q0.y(), spec.q0.z(), spec.w0_rad_s.x(), spec.w0_rad_s.y(), spec.w0_rad_s.z(),
        spec.qT.w(), spec.qT.x(), spec.qT.y(), spec.qT.z(), spec.wT_rad_s.x(), spec.wT_rad_s.y(), spec.wT_rad_s.z(),
        spec.T_s, solver::to_string(options.method).data(), r.ok() ? "ok" : solver::to_string(r.error().code()).data(),
        r.ok() ? "" : r.error().message().data(), ms);
  }
  if (r.ok()) fuzz::check_ok_profile(spec, options, r.value());
  return 0;
}
