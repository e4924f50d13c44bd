#include <cstdio>
#include "poinsot/solver/solver.hpp"
int main() {
  poinsot::solver::ManeuverSpec s;
  s.qT = poinsot::solver::exp_unit({0, 0, 1}, 1.0);
  s.T_s = 10;
  auto r = poinsot::solver::solve(s);
  if (!r) return 1;
  std::printf("%s J_nd=%.6f\n", std::string(poinsot::solver::to_string(r->method())).c_str(), r->J_nd());
  return 0;
}
