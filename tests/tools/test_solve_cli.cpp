// `poinsot solve` as a harness drives it: one JSON answer per input line, in order, bad lines answered and
// skipped over, exit status from the outcome.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace {

using nlohmann::json;

struct SolveRun {
  std::vector<json> answers;
  int exit_status = -1;
};

SolveRun run_solve(const std::string& input, const std::string& extra_args = "") {
  char path[] = "/tmp/poinsot-solve-XXXXXX";
  const int fd = mkstemp(path);
  EXPECT_GE(fd, 0);
  {
    std::ofstream f(path);
    f << input;
  }
  const std::string cmd = std::string(POINSOT_BIN) + " solve --input " + path + " " + extra_args;
  FILE* pipe = popen(cmd.c_str(), "r");
  SolveRun run;
  std::string line;
  char buf[1 << 16];
  while (std::fgets(buf, sizeof buf, pipe) != nullptr) {
    line += buf;
    if (!line.empty() && line.back() == '\n') {
      run.answers.push_back(json::parse(line));
      line.clear();
    }
  }
  const int status = pclose(pipe);
  run.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::remove(path);
  close(fd);
  return run;
}

std::string demo_line() {
  std::ifstream f(std::string(POINSOT_SOURCE_DIR) + "/config/demo_maneuver.jsonl");
  std::string line;
  std::getline(f, line);
  return line;
}

json plane_request() {
  // A rest-to-rest 90° turn about z in 60 s: eigen-axis, J·T³ = 12 (π/2)² (NOTES.md §3).
  return {{"q0", {1, 0, 0, 0}},
          {"w0_rad_s", {0, 0, 0}},
          {"qT", {0.7071067811865476, 0, 0, 0.7071067811865476}},
          {"wT_rad_s", {0, 0, 0}},
          {"T_s", 60},
          {"sample_times_s", {0, 30, 60}},
          {"id", "plane"}};
}

TEST(SolveCli, PlaneRotationAnswerWithSamples) {
  const SolveRun run = run_solve(plane_request().dump() + "\n");
  ASSERT_EQ(run.answers.size(), 1u);
  const json& a = run.answers[0];
  EXPECT_EQ(a["status"], "ok");
  EXPECT_EQ(a["method"], "eigenaxis");
  EXPECT_EQ(a["id"], "plane");
  EXPECT_NEAR(a["J_nd"].get<double>(), 12 * std::pow(M_PI / 2, 2), 1e-9);
  EXPECT_NEAR(a["J"].get<double>(), 12 * std::pow(M_PI / 2, 2) / std::pow(60.0, 3), 1e-15);
  EXPECT_LT(a["bc_residual"].get<double>(), 1e-9);
  ASSERT_EQ(a["samples"].size(), 3u);
  // Midway through a symmetric rest-to-rest turn: 45° about z, peak rate 1.5·Φ/T.
  const json& mid = a["samples"][1];
  EXPECT_NEAR(mid["q"][0].get<double>(), std::cos(M_PI / 8), 1e-12);
  EXPECT_NEAR(mid["q"][3].get<double>(), std::sin(M_PI / 8), 1e-12);
  EXPECT_NEAR(mid["w_rad_s"][2].get<double>(), 1.5 * (M_PI / 2) / 60.0, 1e-12);
  EXPECT_NEAR(a["peak_w_rad_s"].get<double>(), 1.5 * (M_PI / 2) / 60.0, 1e-12);
  EXPECT_EQ(run.exit_status, 0);
}

TEST(SolveCli, EveryBadLineIsAnsweredInOrderAndTheRestGoOn) {
  json base = plane_request();
  base.erase("sample_times_s");
  auto with = [&](const char* key, json value) {
    json j = base;
    j[key] = std::move(value);
    return j.dump();
  };
  auto without = [&](const char* key) {
    json j = base;
    j.erase(key);
    return j.dump();
  };
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"{not json", "bad_request"},
      {"[1,2,3]", "bad_request"},
      {without("qT"), "bad_request"},
      {with("w0_rad_s", json::array({0, 0})), "bad_request"},
      {with("T_s", "sixty"), "bad_request"},
      {R"({"q0":[1,0,0,0],"w0_rad_s":[0,0,1e999],"qT":[1,0,0,0],"wT_rad_s":[0,0,0],"T_s":60})", "non_finite"},
      {R"({"q0":[1,0,0,0],"w0_rad_s":[0,NaN,0],"qT":[1,0,0,0],"wT_rad_s":[0,0,0],"T_s":60})", "non_finite"},
      {R"({"q0":[1,0,0,0],"w0_rad_s":[0,0,0],"qT":[1,0,0,0],"wT_rad_s":[0,0,0],"T_s":-Infinity})", "non_finite"},
      {R"({"q0":[1,0,0,0],"w0_rad_s":[0,0,0],"qT":[1,0,0,0],"wT_rad_s":[0,0,0],"T_s":"NaNa"})", "bad_request"},
      {with("q0", json::array({1, 0, 0, 0.05})), "non_unit_quaternion"},  // norm 1.00125
      {with("qT", json::array({0.9, 0, 0, 0})), "non_unit_quaternion"},
      {with("T_s", 0), "bad_duration"},
      {with("T_s", -3), "bad_duration"},
      {with("w0_rad_s", json::array({0, 0, 30})), "rate_out_of_bounds"},
      {with("method", "simplex"), "unknown_method"},
      {with("sample_times_s", json::array({0, 61})), "bad_sample_time"},
      {with("sample_times_s", json::array({-1})), "bad_sample_time"},
  };
  std::string input;
  for (const auto& [line, code] : cases) input += line + "\n" + base.dump() + "\n";
  input += "\n   \n";  // blank lines are skipped, not answered
  const SolveRun run = run_solve(input);
  ASSERT_EQ(run.answers.size(), 2 * cases.size());
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const json& bad = run.answers[2 * i];
    EXPECT_EQ(bad["status"], "rejected") << cases[i].first;
    EXPECT_EQ(bad["error"]["code"], cases[i].second) << cases[i].first;
    EXPECT_FALSE(bad["error"]["message"].get<std::string>().empty());
    EXPECT_EQ(run.answers[2 * i + 1]["status"], "ok") << "the line after " << cases[i].first;
  }
  EXPECT_EQ(run.exit_status, 1);
}

TEST(SolveCli, ValidInputAnExactMethodCannotSolveIsFailed) {
  json j = plane_request();
  j["w0_rad_s"] = {0.01, 0, 0};
  j["method"] = "eigenaxis";
  const SolveRun run = run_solve(j.dump() + "\n");
  ASSERT_EQ(run.answers.size(), 1u);
  EXPECT_EQ(run.answers[0]["status"], "failed");
  EXPECT_EQ(run.answers[0]["error"]["code"], "not_applicable");
  EXPECT_EQ(run.exit_status, 1);
}

TEST(SolveCli, DemoManoeuvreIsThePapersCase) {
  const SolveRun run = run_solve(demo_line() + "\n");
  ASSERT_EQ(run.answers.size(), 1u);
  const json& a = run.answers[0];
  ASSERT_EQ(a["status"], "ok") << a.dump();
  // auto tries the closed form (paper §9: J_modified = 0.4797, 0.47967 for the reconstructed ΛT, NOTES.md §4) and
  // the true optimum (0.47813, NOTES.md §2), and returns the cheaper.
  EXPECT_EQ(a["method"], "optimal");
  EXPECT_NEAR(a["J_nd"].get<double>(), 0.47813, 5e-6);
  EXPECT_LT(a["bc_residual"].get<double>(), 1e-9);
  ASSERT_EQ(a["candidates"].size(), 2u) << a.dump();
  EXPECT_EQ(a["candidates"][0]["method"], "quasi_optimal");
  EXPECT_EQ(a["candidates"][0]["status"], "ok");
  EXPECT_NEAR(a["candidates"][0]["J_nd"].get<double>(), 0.47967, 5e-5);
  EXPECT_EQ(a["candidates"][1]["method"], "optimal");
  EXPECT_DOUBLE_EQ(a["candidates"][1]["J_nd"].get<double>(), a["J_nd"].get<double>());
  EXPECT_FALSE(a.contains("warnings"));
  EXPECT_EQ(run.exit_status, 0);
}

TEST(SolveCli, AutoListsWhatItTriedAndANamedMethodDoesNot) {
  json exact = plane_request();
  exact.erase("sample_times_s");
  json quasi = exact;
  quasi["method"] = "quasi_optimal";
  const SolveRun run = run_solve(exact.dump() + "\n" + quasi.dump() + "\n");
  ASSERT_EQ(run.answers.size(), 2u);
  // An exact case is the optimum: auto stops there.
  ASSERT_EQ(run.answers[0]["candidates"].size(), 1u);
  EXPECT_EQ(run.answers[0]["candidates"][0]["method"], "eigenaxis");
  EXPECT_FALSE(run.answers[1].contains("candidates"));
}

TEST(SolveCli, TypedQuaternionsAreNormalisedWithAWarning) {
  // The paper prints 4-digit quaternions, and people type [0.7071, 0.7071, 0, 0]: norm 0.99999 and 1.0000 to 4
  // digits. Accepted within 1e-3 of 1, normalised, and said.
  json j = plane_request();
  j.erase("sample_times_s");
  j["q0"] = {0.7071, 0.7071, 0, 0};
  j["qT"] = {0.7071, 0.7071, 0, 0};
  const SolveRun run = run_solve(j.dump() + "\n");
  ASSERT_EQ(run.answers.size(), 1u);
  const json& a = run.answers[0];
  ASSERT_EQ(a["status"], "ok") << a.dump();
  ASSERT_EQ(a["warnings"].size(), 2u) << a.dump();
  EXPECT_EQ(a["warnings"][0], "q0 normalised from norm 0.99999041");
  EXPECT_EQ(a["warnings"][1], "qT normalised from norm 0.99999041");
  EXPECT_EQ(run.exit_status, 0);
}

TEST(SolveCli, HelpExplainsTheContract) {
  FILE* pipe = popen((std::string(POINSOT_BIN) + " solve --help").c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, pipe) != nullptr) out += buf;
  EXPECT_EQ(WEXITSTATUS(pclose(pipe)), 0);
  for (const char* word : {"q0", "w0_rad_s", "sample_times_s", "rejected", "failed", "Exit status"}) {
    EXPECT_NE(out.find(word), std::string::npos) << word;
  }
}

TEST(SolveCli, MissingInputFileIsAnIoError) {
  FILE* pipe = popen((std::string(POINSOT_BIN) + " solve --input /nonexistent/x.jsonl 2>/dev/null").c_str(), "r");
  EXPECT_EQ(WEXITSTATUS(pclose(pipe)), 2);
}

}  // namespace
