// The dynamic problem (NOTES.md §6, issue 11): feedforward torque, optimal_torque, limits and the shortest T.
#include <gtest/gtest.h>

#include <atomic>
#include <bit>
#include <cmath>
#include <random>
#include <thread>
#include <vector>

#include "paper_cases.hpp"
#include "poinsot/solver/solver.hpp"

namespace poinsot::solver {
namespace {

// Inertias of the paper's tasks 1–5 (dimensionless, NOTES.md §6).
const std::array<Vec3, 5> kTask{Vec3{0.9869, 1.1843, 0.7895}, Vec3{0.9506, 1.3308, 0.5704},
                                Vec3{0.2358, 1.1466, 1.2766}, Vec3{0.1967, 1.2168, 1.2168},
                                Vec3{0.9116, 1.3674, 0.5470}};

Vehicle vehicle(const Vec3& moments) {
  return Vehicle{Mat3(moments.asDiagonal())};
}

ManeuverSpec with_vehicle(const BoundaryConditions& bc, double T_s, const Vec3& moments) {
  ManeuverSpec s = test::to_spec(bc, T_s);
  s.vehicle = vehicle(moments);
  return s;
}

VerifiedProfile solved(const ManeuverSpec& spec, Method m) {
  const Result<VerifiedProfile> r = solve(spec, SolveOptions{.method = m});
  EXPECT_TRUE(r.ok()) << to_string(m) << ": " << (r.ok() ? "" : r.error().message());
  if (!r.ok()) std::abort();
  return r.value();
}

// ---- Vehicle validation -----------------------------------------------------------------------------------------

TEST(Vehicle, ValidationRejectsBadInertia) {
  auto code = [](const Mat3& I) {
    const Result<Vehicle> v = validate_vehicle(Vehicle{I});
    return v.ok() ? std::string("ok") : std::string(to_string(v.error().code()));
  };
  EXPECT_EQ(code(Vec3(1, 2, 2.5).asDiagonal()), "ok");
  EXPECT_EQ(code(Vec3(1, 1, 2).asDiagonal()), "ok");              // the triangle inequality's limit (a flat plate)
  EXPECT_EQ(code(Vec3(1, 1, 2.01).asDiagonal()), "bad_inertia");  // no rigid body has it
  EXPECT_EQ(code(Vec3(1, -1, 1).asDiagonal()), "bad_inertia");
  EXPECT_EQ(code(Vec3(1e-7, 1, 1).asDiagonal()), "bad_inertia");  // a thin rod: numerically singular
  EXPECT_EQ(code(Vec3(1e-5, 1, 1).asDiagonal()), "ok");
  EXPECT_EQ(code(Mat3::Zero()), "bad_inertia");
  Mat3 asym = Vec3(2, 2, 2).asDiagonal();
  asym(0, 1) = 0.1;
  EXPECT_EQ(code(asym), "bad_inertia");
  Mat3 nan = Mat3::Identity();
  nan(2, 1) = std::nan("");
  EXPECT_EQ(code(nan), "non_finite");
  // A full symmetric tensor with products of inertia: positive definite, triangle rule on its eigenvalues.
  Mat3 full;
  full << 10, 1, -0.5, 1, 12, 0.3, -0.5, 0.3, 8;
  EXPECT_EQ(code(full), "ok");
  // is_rejection: bad input, not a failure to solve.
  EXPECT_TRUE(is_rejection(ErrorCode::bad_inertia));
  EXPECT_FALSE(is_rejection(ErrorCode::limit_exceeded));
}

TEST(Vehicle, SolveRejectsBadInertiaAndTorqueLimitsWithoutInertia) {
  ManeuverSpec s = with_vehicle(test::paper_case(), 60.0, {1, 1, 3});
  Result<VerifiedProfile> r = solve(s);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code(), ErrorCode::bad_inertia);
  s.vehicle.reset();
  s.actuator_limits.torque_Nm = {1, 1, 1};
  r = solve(s);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code(), ErrorCode::bad_request);
  s.actuator_limits = {};
  r = solve(s, SolveOptions{.method = Method::optimal_torque});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code(), ErrorCode::bad_request);
}

// ---- Feedforward torque -------------------------------------------------------------------------------------------

TEST(Torque, JTorqueQuadratureMatchesTheSeriesAndTheClosedForm) {
  // optimal_torque's own J comes from the Taylor series of |M|²; torque_summary integrates the profile by
  // Gauss–Legendre from q, ω, ε alone. Physical units: I in kg·m², T = 60 s.
  const Vec3 I = 1000.0 * kTask[2];
  const double T = 60.0;
  const VerifiedProfile p = solved(with_vehicle(test::paper_case(), T, I), Method::optimal_torque);
  const auto& law = std::get<TorqueLaw>(p.law());
  const double scale = I.sum() / 3.0;
  const double series = law.J * scale * scale / (T * T * T);
  const TorqueSummary s = torque_summary(p, vehicle(I));
  EXPECT_NEAR(s.J_torque / series, 1.0, 1e-10);
  // Plane rotation about a principal axis from rest to rest: M = I3·θ'' exactly, J = I3²·12Φ²/T³ (NOTES.md §3).
  const double phi = 1.2;
  const BoundaryConditions plane{test::paper_q0(), Vec3::Zero(), test::paper_q0() * exp_axis(2, phi), Vec3::Zero()};
  const VerifiedProfile e = solved(with_vehicle(plane, T, I), Method::eigenaxis);
  EXPECT_NEAR(torque_summary(e, vehicle(I)).J_torque / (I.z() * I.z() * 12.0 * phi * phi / (T * T * T)), 1.0, 1e-12);
  // Its peak torque is at the ends, |M3| = I3·6Φ/T².
  EXPECT_NEAR(torque_summary(e, vehicle(I)).peak_axis_Nm.z() / (I.z() * 6.0 * phi / (T * T)), 1.0, 1e-12);
}

TEST(Torque, LawTorqueEqualsEulerAtEverySample) {
  // The TorqueLaw carries M as a state; Profile::at gives q, ω, ε. M = I·ε + ω × Iω to 1e-12 at every sample.
  const Vec3 I = 50.0 * kTask[3];
  const double T = 120.0;
  const VerifiedProfile p = solved(with_vehicle(test::case_6_8(), T, I), Method::optimal_torque);
  const auto& law = std::get<TorqueLaw>(p.law());
  const double scale = I.sum() / 3.0;
  const TorqueSummary sum = torque_summary(p, vehicle(I));
  for (int i = 0; i <= 200; ++i) {
    const double t = T * i / 200.0;
    const KinematicState s = p.at(t);
    const Vec3 M = feedforward_torque(vehicle(I).inertia_kg_m2, s.w, s.eps);
    const Vec3 M_law = law.state(t / T).M * scale / (T * T);
    EXPECT_LE((M - M_law).norm(), 1e-12 * std::max(1.0, sum.peak_norm_Nm)) << "t = " << t;
    EXPECT_LE(M.cwiseAbs().maxCoeff(), sum.peak_axis_Nm.maxCoeff() * (1.0 + 1e-12));
    EXPECT_LE(M.norm(), sum.peak_norm_Nm * (1.0 + 1e-12));
  }
}

// ---- optimal_torque -------------------------------------------------------------------------------------------------

TEST(OptimalTorque, SphericalInertiaIsTheKinematicOptimum) {
  // For I = k·E the dynamic optimum is the kinematic one and J_torque = k²·J.
  const double k = 7.5;
  const double T = 40.0;
  for (const BoundaryConditions& bc : {test::paper_case(), test::case_6_8(), test::table6_case(120)}) {
    const ManeuverSpec spec = with_vehicle(bc, T, {k, k, k});
    const VerifiedProfile dyn = solved(spec, Method::optimal_torque);
    const VerifiedProfile kin = solved(spec, Method::optimal);
    EXPECT_NEAR(dyn.J() / kin.J(), 1.0, 1e-10);
    EXPECT_NEAR(torque_summary(dyn, vehicle({k, k, k})).J_torque / (k * k * kin.J()), 1.0, 1e-10);
    for (int i = 0; i <= 20; ++i) {
      const double t = T * i / 20.0;
      const KinematicState a = dyn.at(t), b = kin.at(t);
      EXPECT_LE(attitude_residual(a.q, b.q), 1e-10);
      EXPECT_LE((a.w - b.w).norm() * T, 1e-10);
      EXPECT_LE((a.eps - b.eps).norm() * T * T, 1e-9);
    }
  }
}

struct Row {
  int inertia;                // 1-based task whose inertia reproduces the row
  std::array<double, 7> q_w;  // λ0..λ3, ω1..ω3 at t = 0.5
};
struct EpsRow {
  int inertia;
  std::array<double, 9> eps;  // ε(0), ε(0.5), ε(1)
};

// Table 1 ((6.6)–(6.7)), rows labelled 1, 2, 3, 4: the rows labelled 3 and 4 are reproduced by inertias 4 and 3.
const std::array<Row, 4> kTable1{{{1, {0.8095, 0.3628, -0.3766, 0.2670, -0.0499, -0.0115, -0.4941}},
                                  {2, {0.8093, 0.3631, -0.3765, 0.2674, -0.0496, -0.0116, -0.4949}},
                                  {4, {0.8077, 0.3654, -0.3773, 0.2678, -0.0506, -0.0159, -0.4949}},
                                  {3, {0.8086, 0.3634, -0.3780, 0.2668, -0.0519, -0.0137, -0.4948}}}};
// Table 2, rows labelled 2, 3, 4, 5: reproduced by inertias 1, 2, 3, 4 (shifted by one).
const std::array<EpsRow, 4> kTable2{
    {{1, {-0.9649, 0.7262, -0.4736, -0.3051, 0.2053, -0.2902, 0.5357, -0.1154, -0.0965}},
     {2, {-0.9399, 0.7235, -0.4449, -0.3207, 0.2039, -0.2942, 0.5681, -0.1076, -0.0940}},
     {3, {-0.9262, 0.6536, -0.4422, -0.3182, 0.2586, -0.2978, 0.5591, -0.2446, -0.0886}},
     {4, {-0.7914, 0.6537, -0.4345, -0.3968, 0.2549, -0.3002, 0.7341, -0.2381, -0.0875}}}};
// Tables 3–4 ((6.6), (6.8)), rows labelled 3, 4, 5: labelled consistently.
const std::array<Row, 3> kTable3{{{3, {0.79080, 0.41371, -0.35618, 0.27679, 0.31768, -0.01578, -0.52304}},
                                  {4, {0.79103, 0.41317, -0.35664, 0.27635, 0.31932, -0.01491, -0.52314}},
                                  {5, {0.78999, 0.41442, -0.35860, 0.27492, 0.32414, -0.01453, -0.52402}}}};
const std::array<EpsRow, 3> kTable4{
    {{3, {0.36496, 0.53821, -1.00244, -0.07017, 0.44837, 0.10585, -0.54722, 0.88317, 1.18497}},
     {4, {0.28551, 0.51819, -1.00680, -0.04259, 0.45769, 0.10771, -0.55803, 0.86381, 1.18517}},
     {5, {0.19271, 0.34271, -1.05149, -0.05270, 0.54857, 0.12304, -0.41047, 0.70409, 1.16712}}}};

TorqueLaw dynamic_optimum(const BoundaryConditions& bc, int task) {
  const Mat3 I = kTask[static_cast<std::size_t>(task - 1)].asDiagonal();
  const Result<TorqueLaw> r = solve_optimal_torque(bc, I / (I.trace() / 3.0));
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message());
  return r.ok() ? r.value() : TorqueLaw{};
}

// The printed rows carry 4–5 digits and a shared error of the printed solutions (NOTES.md §5): states and ε(0.5)
// agree to 3e-4, ε(0) and ε(1) to 1e-3 (measured: 2.2e-4 and 8.6e-4 at worst; docs/dynamics.md).
constexpr double kStateTolerance = 3e-4;
constexpr double kEpsTolerance = 1e-3;

void expect_row(const TorqueLaw& law, const std::array<double, 7>& row, const char* what) {
  const KinematicState s = law.at(0.5);
  const Quat q = s.q.w() * row[0] < 0.0 ? Quat(-s.q.coeffs()) : s.q;
  const std::array<double, 7> ours{q.w(), q.x(), q.y(), q.z(), s.w.x(), s.w.y(), s.w.z()};
  for (std::size_t i = 0; i < 7; ++i) EXPECT_NEAR(ours[i], row[i], kStateTolerance) << what << " component " << i;
}

// ε(0.5) agrees to the state tolerance; ε(0) and ε(1) are shifted oppositely by up to 9e-4, the signature of the
// printed solutions' small terminal-attitude error (NOTES.md §5): their differences must cancel.
void expect_eps_row(const TorqueLaw& law, const std::array<double, 9>& row, const char* what) {
  std::array<Vec3, 3> d;
  for (int k = 0; k < 3; ++k) {
    const Vec3 e = law.at(0.5 * k).eps;
    for (int i = 0; i < 3; ++i) {
      d[static_cast<std::size_t>(k)][i] = e[i] - row[static_cast<std::size_t>(3 * k + i)];
      EXPECT_NEAR(e[i], row[static_cast<std::size_t>(3 * k + i)], k == 1 ? kStateTolerance : kEpsTolerance)
          << what << " t=" << 0.5 * k << " " << i;
    }
  }
  // 5e-4: the ends' shifts reach 8.6e-4 and cancel to 4e-4 at worst (Table 2's 4-digit rows).
  EXPECT_LE((d[0] + d[2]).lpNorm<Eigen::Infinity>(), 5e-4) << what << ": ends not shifted oppositely";
}

TEST(OptimalTorque, PaperTables1And2DynamicRows) {
  const BoundaryConditions bc = test::paper_case();
  for (const Row& r : kTable1) expect_row(dynamic_optimum(bc, r.inertia), r.q_w, "Table 1");
  for (const EpsRow& r : kTable2) expect_eps_row(dynamic_optimum(bc, r.inertia), r.eps, "Table 2");
}

TEST(OptimalTorque, PaperTables3And4DynamicRows) {
  const BoundaryConditions bc = test::case_6_8();
  for (const Row& r : kTable3) expect_row(dynamic_optimum(bc, r.inertia), r.q_w, "Table 3");
  for (const EpsRow& r : kTable4) expect_eps_row(dynamic_optimum(bc, r.inertia), r.eps, "Table 4");
}

TEST(OptimalTorque, PaperRowLabelsAreShiftedWhereNotesSaySo) {
  // The label finding, asserted: Table 2's row labelled "2" is far from task 2's optimum and close to task 1's.
  const BoundaryConditions bc = test::paper_case();
  const std::array<double, 9> labelled_2 = kTable2[0].eps;
  auto distance = [&](int task) {
    const TorqueLaw law = dynamic_optimum(bc, task);
    double d = 0.0;
    for (int k = 0; k < 3; ++k) {
      const Vec3 e = law.at(0.5 * k).eps;
      for (int i = 0; i < 3; ++i) d = std::max(d, std::abs(e[i] - labelled_2[static_cast<std::size_t>(3 * k + i)]));
    }
    return d;
  };
  EXPECT_LT(distance(1), kEpsTolerance);
  EXPECT_GT(distance(2), 10.0 * kEpsTolerance);
}

TEST(OptimalTorque, SavesOverTheKinematicOptimumForThePaperTasks) {
  // The paper's point: the kinematic optimum is nearly optimal in ∫|M|² for these bodies (0.03–0.9 % dearer).
  for (const BoundaryConditions& bc : {test::paper_case(), test::case_6_8()}) {
    for (int task = 1; task <= 5; ++task) {
      const ManeuverSpec spec = with_vehicle(bc, 1.0, kTask[static_cast<std::size_t>(task - 1)]);
      const Vehicle v = vehicle(kTask[static_cast<std::size_t>(task - 1)]);
      const double dyn = torque_cost(solved(spec, Method::optimal_torque), v);
      const double kin = torque_cost(solved(spec, Method::optimal), v);
      EXPECT_LT(dyn, kin) << "task " << task;
      EXPECT_GT(dyn, 0.99 * kin) << "task " << task;
    }
  }
}

TEST(OptimalTorque, ShuttleRestToRestTurnIsMuchCheaper) {
  // A 130° rest-to-rest turn of the Shuttle-like body about a generic axis: the dynamic optimum uses the cheap
  // minor axis. Every answer is verified; auto must pick it (cheapest in ∫|M|²).
  const Vec3 I{0.197, 1.217, 1.217};
  const Vec3 axis = Vec3{1.0, 1.0, 0.0}.normalized();
  const BoundaryConditions bc{test::paper_q0(), Vec3::Zero(), test::paper_q0() * exp_unit(axis, test::deg(130)),
                              Vec3::Zero()};
  const ManeuverSpec spec = with_vehicle(bc, 1.0, I);
  const double dyn = torque_cost(solved(spec, Method::optimal_torque), vehicle(I));
  const double kin = torque_cost(solved(spec, Method::optimal), vehicle(I));
  EXPECT_LT(dyn, 0.62 * kin);  // measured 0.595
  const VerifiedProfile a = solved(spec, Method::auto_select);
  EXPECT_EQ(a.method(), Method::optimal_torque);
  EXPECT_NEAR(torque_cost(a, vehicle(I)) / dyn, 1.0, 1e-12);
}

TEST(OptimalTorque, RestToRestAboutAPrincipalAxisIsThePlaneRotation) {
  // About a principal axis ω × Iω = 0 along the eigen-axis cubic, so M = I_k·θ'' and the kinematic optimum is also
  // the dynamic one: J_torque = I_k²·12Φ² (T = 1).
  const Vec3 I{0.197, 1.217, 1.217};
  const double phi = test::deg(130);
  const BoundaryConditions bc{test::paper_q0(), Vec3::Zero(), test::paper_q0() * exp_axis(1, phi), Vec3::Zero()};
  const VerifiedProfile p = solved(with_vehicle(bc, 1.0, I), Method::optimal_torque);
  EXPECT_NEAR(torque_cost(p, vehicle(I)) / (I.y() * I.y() * 12.0 * phi * phi), 1.0, 1e-9);
}

// A 170° turn of the Shuttle-like body with boundary rates of 1 rad per manoeuvre time: the kinematic seed lands
// on a dearer extremal and multiple shooting from the kinematic trajectory is needed (about 2,700 Taylor steps,
// measured; the single-shooting inertia homotopy that found the same extremal before took 27,000).
BoundaryConditions hard_shuttle_case() {
  const Quat q0 = Quat(0.9, 0.1, -0.3, 0.2).normalized();
  return {q0, Vec3{1.0, 0.0, -1.0}, q0 * exp_unit(Vec3{1.0, 1.0, 0.0}.normalized(), test::deg(170)),
          Vec3{0.0, 1.0, 0.0}};
}

Mat3 shuttle_nd() {
  const Mat3 I = Vec3{0.197, 1.217, 1.217}.asDiagonal();
  return I / (I.trace() / 3.0);
}

TEST(OptimalTorque, SameRequestSameBitsUnderLoad) {
  // The work is bounded by Taylor steps, not by the clock: solved idle and with every core busy, the same bits. The
  // wall-clock guard is lifted: under a sanitizer with every core busy the hard case can take longer than 10 s.
  OptimalTorqueOptions o;
  o.time_budget_s = 1e6;
  o.kinematic.time_budget_s = 1e6;
  OptimalTorqueReport idle_rep, busy_rep;
  const Result<TorqueLaw> idle = solve_optimal_torque(hard_shuttle_case(), shuttle_nd(), o, &idle_rep);
  ASSERT_TRUE(idle.ok()) << idle.error().message();
  EXPECT_GT(idle_rep.seeds_tried, 1);  // the hard path, not the direct seed
  const Result<TorqueLaw> busy =
      test::with_every_core_busy([&] { return solve_optimal_torque(hard_shuttle_case(), shuttle_nd(), o, &busy_rep); });
  ASSERT_TRUE(busy.ok()) << busy.error().message();
  auto bits = [](double x) { return std::bit_cast<std::uint64_t>(x); };
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(bits(idle->M0[i]), bits(busy->M0[i])) << "M0[" << i << "]";
    EXPECT_EQ(bits(idle->c[i]), bits(busy->c[i])) << "c[" << i << "]";
  }
  EXPECT_EQ(bits(idle->J), bits(busy->J));
  EXPECT_EQ(idle_rep.taylor_steps, busy_rep.taylor_steps);
  EXPECT_LT(idle->J, idle_rep.kinematic_torque_cost);
}

TEST(OptimalTorque, WorkBudgetIsADeterministicCodedFailure) {
  OptimalTorqueOptions o;
  o.max_taylor_steps = 500;  // the direct seed's Newton run alone needs more on this case
  OptimalTorqueReport rep;
  const Result<TorqueLaw> r = solve_optimal_torque(hard_shuttle_case(), shuttle_nd(), o, &rep);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code(), ErrorCode::iteration_limit) << r.error().message();
  EXPECT_GE(rep.taylor_steps, 500);
  EXPECT_LT(rep.taylor_steps, 500 + 4000);  // stops within one integration of the budget
}

// Cases of the anisotropic sweeps of docs/dynamics.md (`poinsot compare --inertia ... --T-s 1 --rate-max 1.5
// --seed 1`, index in the sweep) that failed before multiple shooting from the kinematic trajectory: "only extremals
// dearer than the kinematic optimum" (no_convergence) or the work budget (iteration_limit). T = 1 s, so the
// numbers are also the dimensionless boundary conditions. ISS 58 needs the multiple-shooting inertia homotopy.
struct SweepCase {
  const char* name;
  Vec3 inertia;
  BoundaryConditions bc;
};

const Vec3 kShuttle{0.197, 1.217, 1.217};
const Vec3 kIss{0.2358, 1.1466, 1.2766};

const std::array<SweepCase, 5> kFormerFailures{{
    {"Shuttle 70 (156°, was no_convergence)",
     kShuttle,
     {Quat(0.76393488810402466, -0.024375802092470551, 0.12727166965029876, -0.63214810694509349),
      Vec3{-0.79842738708680561, -1.0549546089170683, 0.6724408961343703},
      Quat(0.37862546188829449, 0.85097095036905768, -0.36285530704965596, 0.028761560871386843),
      Vec3{0.032654408238935791, -0.17331790817355242, 1.4132888936039878}}},
    {"Shuttle 48 (173°, was iteration_limit)",
     kShuttle,
     {Quat(-0.79205838606978818, -0.44677972619738565, 0.41489191923174501, -0.029934673402439688),
      Vec3{-0.89673866243413536, 0.54803543824857215, -0.68570113183414017},
      Quat(0.44284832134775831, -0.48777901832640524, 0.51648001486697814, 0.54699669816462981),
      Vec3{0.47686166616260484, 0.098101813122666665, 0.50615207175457144}}},
    {"Shuttle 144 (102°, was no_convergence)",
     kShuttle,
     {Quat(0.040365041434833999, -0.62073375247353468, 0.49358651060107706, -0.60780969762150194),
      Vec3{-0.56223347337809049, 0.12423687857220959, 1.2164096891823875},
      Quat(0.31189202371646468, 0.16588466494329468, 0.46454276589165289, -0.81203796840814779),
      Vec3{-0.53348099313153663, 0.079967523714293609, 0.0079087528423080356}}},
    {"ISS 140 (113°, was no_convergence)",
     kIss,
     {Quat(0.57402791142155174, 0.27128847739024792, -0.34755324335007864, 0.690000914478476),
      Vec3{0.71604222861329059, -1.1276733964278605, 0.467609419368539},
      Quat(0.91433389437365464, -0.11652836896898286, 0.30634622511138676, 0.23783746379605264),
      Vec3{0.014188116844353813, 0.002107121428411705, 0.015929321582358397}}},
    {"ISS 58 (161°, was iteration_limit)",
     kIss,
     {Quat(-0.38534126103424726, 0.90156195171545461, 0.13072494816835128, -0.14700050234587067),
      Vec3{-0.82492256926464258, -0.15575455494978541, -0.41054104100987604},
      Quat(-0.091991137710667095, 0.289069013617064, -0.95035552631666331, 0.069290039316867391),
      Vec3{0.058513747197930295, -0.24436802078469619, -0.0096377316876634263}}},
}};

TEST(OptimalTorque, FormerSweepFailuresConvergeBelowTheKinematicOptimum) {
  for (const SweepCase& c : kFormerFailures) {
    const double scale = c.inertia.sum() / 3.0;  // solve()'s dimensionless inertia (vehicle.hpp)
    const Mat3 I = Mat3(c.inertia.asDiagonal()) / scale;
    // The guard lifted as in SameRequestSameBitsUnderLoad (a sanitizer on a busy machine): the work budget decides.
    OptimalTorqueOptions o;
    o.time_budget_s = 1e6;
    o.kinematic.time_budget_s = 1e6;
    OptimalTorqueReport rep;
    const Result<TorqueLaw> law = solve_optimal_torque(c.bc, I, o, &rep);
    ASSERT_TRUE(law.ok()) << c.name << ": " << law.error().message();
    EXPECT_GE(rep.multiple_shooting_seeds, 1) << c.name;  // the path this test is about
    EXPECT_LE(check_dynamics(law.value(), c.bc).max(), 1e-9) << c.name;
    // Below the kinematic optimum flown by the same body, as solve() gives it (physical units, T = 1 s): by at least
    // 2 % in each of these cases.
    const double kin = torque_cost(solved(with_vehicle(c.bc, 1.0, c.inertia), Method::optimal), vehicle(c.inertia));
    const double J = law->J * scale * scale;
    EXPECT_LT(J, 0.98 * kin) << c.name;
    EXPECT_GT(J, 0.1 * kin) << c.name;
  }
}

TEST(OptimalTorque, IndependentCheckAndParametersRoundTrip) {
  const Mat3 I = kTask[2].asDiagonal();
  const Mat3 In = I / (I.trace() / 3.0);
  OptimalTorqueReport rep;
  const Result<TorqueLaw> r = solve_optimal_torque(test::case_6_8(), In, {}, &rep);
  ASSERT_TRUE(r.ok());
  EXPECT_LE(rep.check_residual, 1e-9);
  EXPECT_LE(check_dynamics(r.value(), test::case_6_8()).max(), 1e-9);
  EXPECT_LT(r->J, rep.kinematic_torque_cost);
  // A perturbed law fails the check: the check looks at the torque, not at Newton's residual.
  TorqueLaw bad = r.value();
  bad.M0.x() += 1e-6;
  ASSERT_TRUE(bad.build());
  EXPECT_GT(check_dynamics(bad, test::case_6_8()).max(), 1e-8);
  TorqueLaw back;
  ASSERT_TRUE(TorqueLaw::from_parameters(r->parameters(), 2.0, back));
  EXPECT_DOUBLE_EQ(back.J, r->J);
  EXPECT_EQ(back.scale_kg_m2, 2.0);
}

// ---- Limits and the shortest T --------------------------------------------------------------------------------------

TEST(Limits, ViolatedFixedTIsLimitExceeded) {
  ManeuverSpec s = with_vehicle(test::paper_case(), 10.0, {100, 120, 80});
  const VerifiedProfile p = solved(s, Method::optimal);
  const TorqueSummary t = torque_summary(p, *s.vehicle);
  s.actuator_limits.torque_Nm = Vec3::Constant(0.9 * t.peak_axis_Nm.maxCoeff());
  Result<VerifiedProfile> r = solve(s, SolveOptions{.method = Method::optimal});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code(), ErrorCode::limit_exceeded);
  EXPECT_NE(r.error().message().find("torque_Nm"), std::string_view::npos) << r.error().message();
  s.actuator_limits.torque_Nm = Vec3::Constant(1.01 * t.peak_axis_Nm.maxCoeff());
  EXPECT_TRUE(solve(s, SolveOptions{.method = Method::optimal}).ok());
  s.actuator_limits = {};
  s.actuator_limits.rate_rad_s = 0.99 * p.peak_w_rad_s();
  r = solve(s, SolveOptions{.method = Method::optimal});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code(), ErrorCode::limit_exceeded);
  EXPECT_NE(r.error().message().find("rate_rad_s"), std::string_view::npos);
  s.actuator_limits = {};
  s.actuator_limits.accel_rad_s2 = 0.99 * p.peak_eps_rad_s2();
  r = solve(s, SolveOptions{.method = Method::optimal});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message().find("accel_rad_s2"), std::string_view::npos);
}

TEST(Limits, NeverExceededOnARandomSweep) {
  // Random manoeuvres, vehicles and limits set from the profile's own dense peaks: an ok answer never exceeds a
  // limit anywhere on a fine independent grid (10 000 points).
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int ok = 0, refused = 0;
  for (int c = 0; c < 30; ++c) {
    const Quat q0 = Quat(u(rng), u(rng), u(rng), u(rng)).normalized();
    const Quat qT = Quat(u(rng), u(rng), u(rng), u(rng)).normalized();
    const double T = 20.0 + 40.0 * (u(rng) + 1.0);
    const Vec3 I{1.0 + std::abs(u(rng)), 1.0 + std::abs(u(rng)), 1.0 + std::abs(u(rng))};
    ManeuverSpec s{q0, Vec3(u(rng), u(rng), u(rng)) * 0.02, qT, Vec3(u(rng), u(rng), u(rng)) * 0.02, T};
    s.vehicle = vehicle(I);
    const Result<VerifiedProfile> free = solve(s);
    ASSERT_TRUE(free.ok()) << c;
    const TorqueSummary ts = torque_summary(free.value(), *s.vehicle);
    // Limits just above or just below the peaks.
    const double f = 1.0 + 0.02 * u(rng);
    s.actuator_limits.torque_Nm = ts.peak_axis_Nm * f + Vec3::Constant(1e-12);
    s.actuator_limits.rate_rad_s = free->peak_w_rad_s() * (1.0 + 0.02 * std::abs(u(rng)));
    const Result<VerifiedProfile> r = solve(s);
    if (!r.ok()) {
      EXPECT_EQ(r.error().code(), ErrorCode::limit_exceeded);
      ++refused;
      continue;
    }
    ++ok;
    for (int i = 0; i <= 10000; ++i) {
      const KinematicState st = r->at(T * i / 10000.0);
      const Vec3 M = feedforward_torque(s.vehicle->inertia_kg_m2, st.w, st.eps);
      for (int k = 0; k < 3; ++k) ASSERT_LE(std::abs(M[k]), s.actuator_limits.torque_Nm[k]) << c << " " << i;
      ASSERT_LE(st.w.norm(), s.actuator_limits.rate_rad_s) << c << " " << i;
    }
  }
  EXPECT_GT(ok, 5);
  EXPECT_GT(refused, 5);
}

TEST(Limits, MinimumTIsWithinATenthOfAPercent) {
  struct Case {
    BoundaryConditions bc;
    Method method = Method::auto_select;
    ActuatorLimits limits;
  };
  const ActuatorLimits torque{Vec3{0.02, 0.02, 0.02}, 0.0, 0.0};
  const ActuatorLimits rate{Vec3::Zero(), 0.05, 0.0};
  const ActuatorLimits accel{Vec3::Zero(), 0.0, 1e-3};
  const ActuatorLimits all{Vec3{0.02, 0.03, 0.02}, 0.05, 1e-3};
  const BoundaryConditions rest{test::paper_q0(), Vec3::Zero(), test::paper_end_attitude(90), Vec3::Zero()};
  // The paper's boundary rates in rad/s (non-zero ends: the peaks are not monotonic in T).
  const BoundaryConditions moving{test::paper_q0(), test::paper_w0() * 0.01, test::paper_end_attitude(27.5),
                                  test::paper_wT() * 0.01};
  const ActuatorLimits moving_limits{Vec3{0.002, 0.002, 0.002}, 0.0, 2e-5};
  for (const Case& c : {Case{rest, Method::optimal, torque}, Case{rest, Method::auto_select, rate},
                        Case{rest, Method::optimal_torque, torque}, Case{rest, Method::auto_select, accel},
                        Case{rest, Method::auto_select, all}, Case{moving, Method::optimal, moving_limits},
                        Case{moving, Method::auto_select, moving_limits}}) {
    ManeuverSpec s = with_vehicle(c.bc, 1.0, {10, 12, 8});
    s.actuator_limits = c.limits;
    const SolveOptions o{.method = c.method};
    const Result<MinTResult> r = solve_min_T(s, o);
    ASSERT_TRUE(r.ok()) << r.error().message();
    const double T = r->profile.T_s();
    EXPECT_TRUE(r->check.ok());
    EXPECT_NE(r->binding, LimitKind::none);
    // T meets the limits, T·0.999 does not.
    ManeuverSpec at = s;
    at.T_s = T;
    EXPECT_TRUE(solve(at, o).ok()) << T;
    at.T_s = 0.999 * T;
    const Result<VerifiedProfile> below = solve(at, o);
    ASSERT_FALSE(below.ok()) << T;
    EXPECT_EQ(below.error().code(), ErrorCode::limit_exceeded);
    at.T_s = 0.99 * T;
    EXPECT_FALSE(solve(at, o).ok());
  }
  // Rest to rest, rate limit alone: the eigen-axis cubic peaks at 1.5Φ/T, so T_min = 1.5Φ/ω_max.
  ManeuverSpec s = test::to_spec(rest, 1.0);  // no vehicle: auto is the eigen-axis law
  s.actuator_limits = rate;
  const Result<MinTResult> r = solve_min_T(s, SolveOptions{});
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r->profile.T_s() / (1.5 * test::deg(90) / 0.05), 1.0, 1e-3);
  EXPECT_EQ(r->binding, LimitKind::rate);
}

TEST(Limits, MinimumTInfeasibleIsLimitExceeded) {
  ManeuverSpec s = with_vehicle(test::paper_case(), 1.0, {10, 12, 8});
  s.w0_rad_s = {0.01, 0.0, 0.0};
  s.wT_rad_s = Vec3::Zero();
  s.actuator_limits.rate_rad_s = 0.005;  // below the boundary rate itself
  Result<MinTResult> r = solve_min_T(s, SolveOptions{});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code(), ErrorCode::limit_exceeded);
  s.actuator_limits = {};
  s.actuator_limits.torque_Nm = {1e-9, 1e-9, 1e-9};
  r = solve_min_T(s, SolveOptions{}, MinTOptions{.T_max_s = 100.0});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code(), ErrorCode::limit_exceeded);
}

}  // namespace
}  // namespace poinsot::solver
