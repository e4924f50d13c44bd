// Validates the benchmark peer itself: if the collocation NLP were wrong, the benchmark's J column would be noise.
#include <gtest/gtest.h>

#include "bench_cases.hpp"
#include "peer.hpp"
#include "poinsot/solver/eigenaxis.hpp"

namespace poinsot::bench {
namespace {

TEST(IpoptPeer, PaperCaseApproachesClassicalOptimum) {
  IpoptPeer peer;
  const PeerResult r = peer.solve(paper_bench_case().bc);
  ASSERT_TRUE(r.ok) << r.status;
  // NOTES.md §2: the classical optimum is 0.47813; Hermite–Simpson with 50 segments is O(h⁴) accurate.
  EXPECT_NEAR(r.J_nd, 0.47813, 2e-4);
  EXPECT_LT(r.max_defect, 1e-8);
  EXPECT_LT(r.attitude_residual, 1e-8);
  EXPECT_LT(r.max_norm_error, 1e-6);
}

TEST(IpoptPeer, QuasiNewtonAgreesWithExactHessian) {
  PeerOptions lbfgs;
  lbfgs.exact_hessian = false;
  lbfgs.tolerance = 1e-8;
  IpoptPeer peer(lbfgs);
  const PeerResult r = peer.solve(paper_bench_case().bc);
  ASSERT_TRUE(r.ok) << r.status;
  EXPECT_NEAR(r.J_nd, 0.47813, 5e-4);
}

TEST(IpoptPeer, PlaneRotationMatchesEigenaxisClosedForm) {
  IpoptPeer peer;
  for (const BenchCase& c : random_bench_cases()) {
    if (!c.eigenaxis) continue;
    const solver::Quat rel = c.bc.q0.conjugate() * c.bc.qT;
    const solver::Vec3 e = rel.vec().normalized();
    const double phi = 2.0 * std::atan2(rel.vec().norm(), rel.w());
    const double a = c.bc.w0.dot(e);
    const double b = c.bc.wT.dot(e);
    const double exact =
        std::min(solver::eigenaxis_cost(a, b, phi), solver::eigenaxis_cost(a, b, phi - 2.0 * std::numbers::pi));
    const PeerResult r = peer.solve(c.bc);
    ASSERT_TRUE(r.ok) << c.name << ": " << r.status;
    // The cubic θ(t) is integrated exactly by Simpson; only the attitude discretisation remains.
    EXPECT_NEAR(r.J_nd, exact, 1e-6 * (1.0 + exact)) << c.name;
  }
}

}  // namespace
}  // namespace poinsot::bench
