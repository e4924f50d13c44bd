// Boundary conditions of the paper's numerical examples (§6, §9), built as NOTES.md §2 prescribes: end attitudes
// are Λ0 ∘ exp{e φ/2} with e the normalised axis (9.1) — the printed 4–5 digit quaternions are too coarse.
#pragma once

#include <algorithm>
#include <atomic>
#include <numbers>
#include <thread>
#include <vector>

#include "poinsot/solver/maneuver_spec.hpp"
#include "poinsot/solver/quaternion.hpp"

namespace poinsot::test {

using solver::BoundaryConditions;
using solver::Quat;
using solver::Vec3;

inline Quat paper_q0() {
  return Quat{0.7951, 0.2981, -0.3975, 0.3478}.normalized();
}  // (6.6)
inline Vec3 paper_w0() {
  return {0.2739, -0.2388, -0.3};
}  // (6.6)
inline Vec3 paper_wT() {
  return {0.0, 0.0, -0.59};
}  // (6.7)
inline Vec3 paper_axis() {
  return Vec3{0.04500, -0.07519, -0.99615}.normalized();
}  // (9.1)
inline double deg(double d) {
  return d * std::numbers::pi / 180.0;
}

/// Λ0 ∘ exp{e φ/2}: a rotation by φ about the body axis (9.1).
inline Quat paper_end_attitude(double phi_deg) {
  return paper_q0() * solver::exp_unit(paper_axis(), deg(phi_deg));
}

/// (6.6)–(6.7): the end attitude is the 27.5° rotation of which the printed ΛT is the 4-digit rounding.
inline BoundaryConditions paper_case() {
  return {paper_q0(), paper_w0(), paper_end_attitude(27.5), paper_wT()};
}

/// (6.6)–(6.7) with the printed ΛT normalised (J_classical 0.47787, NOTES.md §2).
inline BoundaryConditions paper_case_printed() {
  return {paper_q0(), paper_w0(), Quat{0.8443, 0.3984, -0.3260, 0.1485}.normalized(), paper_wT()};
}

/// Tables 6 (ωT = (0, 0, −0.59)) and 7 (ωT = 0): (6.6) to the rotation by φ about (9.1).
inline BoundaryConditions table6_case(double phi_deg) {
  return {paper_q0(), paper_w0(), paper_end_attitude(phi_deg), paper_wT()};
}
inline BoundaryConditions table7_case(double phi_deg) {
  return {paper_q0(), paper_w0(), paper_end_attitude(phi_deg), Vec3::Zero()};
}

/// (6.8): a case with no quasi-optimal root (NOTES.md §4).
inline BoundaryConditions case_6_8() {
  return {paper_q0(), paper_w0(), Quat{0.79368, 0.49375, -0.26823, 0.23309}.normalized(), Vec3{0.2, 0.3, -0.2}};
}

/// Physical-units spec of dimensionless boundary conditions flown in T_s seconds.
inline solver::ManeuverSpec to_spec(const BoundaryConditions& bc, double T_s) {
  return {bc.q0, bc.w0 / T_s, bc.qT, bc.wT / T_s, T_s};
}

/// f() while every core spins: for the tests that a bounded amount of work gives the same bits under load.
template <class F>
auto with_every_core_busy(F&& f) {
  std::atomic<bool> stop{false};
  std::vector<std::thread> load;
  const unsigned cores = std::max(2u, std::thread::hardware_concurrency());
  for (unsigned i = 0; i < cores; ++i) {
    load.emplace_back([&stop] {
      volatile double x = 1.0;
      while (!stop.load(std::memory_order_relaxed)) x = x * 1.0000001 + 1e-9;
    });
  }
  auto result = f();
  stop = true;
  for (std::thread& t : load) t.join();
  return result;
}

}  // namespace poinsot::test
