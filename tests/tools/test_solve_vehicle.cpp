// `poinsot solve` with a vehicle, limits and "T_s": "min" (issue 11), as a harness drives it: a real process.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

namespace {

using nlohmann::json;

std::vector<json> solve_lines(const std::vector<json>& requests) {
  char path[] = "/tmp/poinsot-vehicle-XXXXXX";
  const int fd = mkstemp(path);
  EXPECT_GE(fd, 0);
  {
    std::ofstream f(path);
    for (const json& r : requests) f << r.dump() << "\n";
  }
  const std::string cmd = std::string(POINSOT_BIN) + " solve --input " + path;
  FILE* pipe = popen(cmd.c_str(), "r");
  std::vector<json> answers;
  std::string line;
  char buf[1 << 16];
  while (std::fgets(buf, sizeof buf, pipe) != nullptr) {
    line += buf;
    if (!line.empty() && line.back() == '\n') {
      answers.push_back(json::parse(line));
      line.clear();
    }
  }
  pclose(pipe);
  std::remove(path);
  close(fd);
  return answers;
}

// The paper's case (6.6)–(6.7) flown in 100 s, quaternions normalised.
json paper_request() {
  return {{"q0", {0.7950925619438745, 0.2980972113136322, -0.3974962814396807, 0.3477967463766564}},
          {"w0_rad_s", {0.002739, -0.002388, -0.003}},
          {"qT", {0.844345047009919, 0.39842125634105374, -0.32601739349192654, 0.14850792310905242}},
          {"wT_rad_s", {0, 0, -0.0059}},
          {"T_s", 100},
          {"sample_times_s", {0, 12.5, 50, 77.7, 100}}};
}

Eigen::Vector3d vec(const json& j) {
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

TEST(SolveVehicle, WithoutInertiaTheAnswerKeepsItsFields) {
  const std::vector<json> a = solve_lines({paper_request()});
  ASSERT_EQ(a.size(), 1u);
  std::set<std::string> keys;
  for (const auto& [k, v] : a[0].items()) keys.insert(k);
  // No vehicle field; auto's candidates are the one addition of its own.
  EXPECT_EQ(keys, (std::set<std::string>{"status", "method", "T_s", "J", "J_nd", "parameters", "bc_residual",
                                         "peak_eps_rad_s2", "peak_w_rad_s", "eps_sq_bound_rad2_s4", "samples",
                                         "solve_time_us", "candidates"}));
  for (const json& s : a[0]["samples"]) EXPECT_FALSE(s.contains("torque_Nm"));
}

TEST(SolveVehicle, TorqueAtEverySampleIsEulersEquation) {
  // Principal moments and a full tensor, every method that solves the case.
  const std::vector<json> inertias{json::array({4853000, 23601000, 26278000}),
                                   json::array({{10, 1, -0.5}, {1, 12, 0.3}, {-0.5, 0.3, 8}})};
  std::vector<json> requests;
  for (const json& I : inertias) {
    for (const char* m : {"auto", "quasi_optimal", "optimal", "optimal_torque"}) {
      json r = paper_request();
      r["inertia_kg_m2"] = I;
      r["method"] = m;
      requests.push_back(r);
    }
  }
  const std::vector<json> answers = solve_lines(requests);
  ASSERT_EQ(answers.size(), requests.size());
  for (std::size_t i = 0; i < answers.size(); ++i) {
    const json& a = answers[i];
    ASSERT_EQ(a["status"], "ok") << a.dump();
    Eigen::Matrix3d I;
    const json& Ij = requests[i]["inertia_kg_m2"];
    if (Ij[0].is_array()) {
      for (int r = 0; r < 3; ++r) I.row(r) = vec(Ij[static_cast<std::size_t>(r)]).transpose();
    } else {
      I = vec(Ij).asDiagonal();
    }
    const Eigen::Vector3d peak = vec(a["peak_torque_Nm"]);
    ASSERT_EQ(a["samples"].size(), 5u);
    for (const json& s : a["samples"]) {
      const Eigen::Vector3d w = vec(s["w_rad_s"]), eps = vec(s["eps_rad_s2"]);
      const Eigen::Vector3d M = I * eps + w.cross(I * w);
      const Eigen::Vector3d got = vec(s["torque_Nm"]);
      EXPECT_LE((got - M).norm(), 1e-12 * std::max(1e-300, M.norm()) + 1e-300) << a["method"];
      EXPECT_LE(got.cwiseAbs().maxCoeff(), peak.maxCoeff() * (1 + 1e-12));
      EXPECT_LE(got.norm(), a["peak_torque_norm_Nm"].get<double>() * (1 + 1e-12));
    }
    EXPECT_GT(a["J_torque"].get<double>(), 0.0);
  }
  // auto is never dearer in J_torque than any method it could have chosen.
  for (std::size_t k = 0; k < 2; ++k) {
    const double J_auto = answers[4 * k]["J_torque"].get<double>();
    for (std::size_t m = 1; m < 4; ++m) EXPECT_LE(J_auto, answers[4 * k + m]["J_torque"].get<double>() * (1 + 1e-9));
    EXPECT_EQ(answers[4 * k]["method"], "optimal_torque");
  }
}

TEST(SolveVehicle, PlaneRotationTorqueEnergyIsClosedForm) {
  // Rest to rest by 90° about z in 60 s, I3 = 300: M = I3·θ'', J_torque = I3²·12Φ²/T³, peak I3·6Φ/T² at the ends.
  const double phi = M_PI / 2, T = 60, I3 = 300;
  json r{{"q0", {1, 0, 0, 0}},
         {"w0_rad_s", {0, 0, 0}},
         {"qT", {std::cos(phi / 2), 0, 0, std::sin(phi / 2)}},
         {"wT_rad_s", {0, 0, 0}},
         {"T_s", T},
         {"inertia_kg_m2", {100, 200, I3}}};
  const std::vector<json> a = solve_lines({r});
  ASSERT_EQ(a[0]["status"], "ok");
  EXPECT_NEAR(a[0]["J_torque"].get<double>() / (I3 * I3 * 12 * phi * phi / (T * T * T)), 1.0, 1e-12);
  EXPECT_NEAR(a[0]["peak_torque_Nm"][2].get<double>() / (I3 * 6 * phi / (T * T)), 1.0, 1e-12);
}

TEST(SolveVehicle, LimitsAndMinimumT) {
  json plane{{"q0", {1, 0, 0, 0}},
             {"w0_rad_s", {0, 0, 0}},
             {"qT", {std::cos(M_PI / 4), 0, 0, std::sin(M_PI / 4)}},
             {"wT_rad_s", {0, 0, 0}},
             {"inertia_kg_m2", {100, 200, 300}}};
  // Peak torque of the 60 s turn: 300·6·(π/2)/3600 = 0.785 N·m.
  json fixed = plane;
  fixed["T_s"] = 60;
  fixed["limits"] = {{"torque_Nm", 0.5}};
  json ok = fixed;
  ok["limits"] = {{"torque_Nm", {1, 1, 0.8}}, {"rate_rad_s", 0.1}};
  json min = plane;
  min["T_s"] = "min";
  min["limits"] = {{"torque_Nm", 0.5}};
  const std::vector<json> a = solve_lines({fixed, ok, min});
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a[0]["status"], "failed");
  EXPECT_EQ(a[0]["error"]["code"], "limit_exceeded");
  EXPECT_NE(a[0]["error"]["message"].get<std::string>().find("torque_Nm[2]"), std::string::npos);
  EXPECT_EQ(a[1]["status"], "ok");
  ASSERT_EQ(a[2]["status"], "ok") << a[2].dump();
  // T_min = sqrt(I3·6Φ/M_max) for the plane rotation: 300·6·(π/2)/0.5 = 5654.9 s² → 75.2 s.
  const double T_min = std::sqrt(300 * 6 * (M_PI / 2) / 0.5);
  EXPECT_GE(a[2]["T_s"].get<double>(), T_min * (1 - 1e-9));
  EXPECT_LE(a[2]["T_s"].get<double>(), T_min * 1.001);
  EXPECT_EQ(a[2]["binding_limit"], "torque_Nm[2]");
  EXPECT_LE(a[2]["peak_torque_Nm"][2].get<double>(), 0.5);
}

TEST(SolveVehicle, BadVehicleAndLimitFieldsAreRejected) {
  json base = paper_request();
  base.erase("sample_times_s");
  auto with = [&](std::initializer_list<std::pair<const char*, json>> fields) {
    json j = base;
    for (const auto& [k, v] : fields) j[k] = v;
    return j;
  };
  const std::vector<std::pair<json, std::string>> cases{
      {with({{"inertia_kg_m2", {1, 1, 3}}}), "bad_inertia"},
      {with({{"inertia_kg_m2", {1, -1, 1}}}), "bad_inertia"},
      {with({{"inertia_kg_m2", {{1, 0.1, 0}, {0, 1, 0}, {0, 0, 1}}}}), "bad_inertia"},
      {with({{"inertia_kg_m2", {1, 2}}}), "bad_request"},
      {with({{"inertia_kg_m2", {1, "two", 3}}}), "bad_request"},
      {with({{"limits", {{"torque_Nm", 1}}}}), "bad_request"},  // torque limit without an inertia
      {with({{"limits", {{"speed", 1}}}}), "bad_request"},
      {with({{"limits", {{"rate_rad_s", -1}}}}), "bad_request"},
      {with({{"limits", 3}}), "bad_request"},
      {with({{"T_s", "min"}}), "bad_request"},  // min without limits
      {with({{"T_max_s", 100}}), "bad_request"},
      {with({{"T_s", "min"}, {"limits", {{"rate_rad_s", 1}}}, {"sample_times_s", {0}}}), "bad_request"},
      {with({{"method", "optimal_torque"}}), "bad_request"},  // needs the inertia
  };
  std::vector<json> requests;
  requests.reserve(cases.size());
  for (const auto& c : cases) requests.push_back(c.first);
  const std::vector<json> a = solve_lines(requests);
  ASSERT_EQ(a.size(), cases.size());
  for (std::size_t i = 0; i < cases.size(); ++i) {
    EXPECT_EQ(a[i]["status"], "rejected") << cases[i].first.dump();
    EXPECT_EQ(a[i]["error"]["code"], cases[i].second) << cases[i].first.dump() << " -> " << a[i].dump();
  }
}

}  // namespace
