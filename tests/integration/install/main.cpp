// Links the installed poinsot::solver and poinsot::transport: solves the rest-to-rest eigen-axis case and creates a
// participant through the transport's factory (inproc: no network, but the link pulls in both DDS backends and so
// needs the vendor libraries the package names).
#include <cstdio>
#include <string>

#include "poinsot/solver/solver.hpp"
#include "poinsot/transport/transport.hpp"

int main() {
  poinsot::solver::ManeuverSpec s;
  s.qT = poinsot::solver::exp_unit({0, 0, 1}, 1.0);
  s.T_s = 10;
  auto r = poinsot::solver::solve(s);
  if (!r) return 1;
  poinsot::transport::ParticipantOptions po;
  po.domain_id = 0;
  po.name = "consumer";
  auto p = poinsot::transport::make_participant(poinsot::transport::Backend::inproc, po);
  if (!p) return 2;
  const bool fast = poinsot::transport::backend_from_string("fastdds").ok();
  std::printf("%s J_nd=%.6f transport=%s\n", std::string(poinsot::solver::to_string(r->method())).c_str(), r->J_nd(),
              fast ? "ok" : "no");
  return 0;
}
