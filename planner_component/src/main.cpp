// poinsot-planner: see docs/planner.md. The parameters are declared once, here (key, flag, doc, check).
#include <memory>

#include "planner.hpp"
#include "poinsot/component/main.hpp"
#include "poinsot/solver/method.hpp"

namespace {

int run(int argc, char** argv) {
  using poinsot::component::ParameterTable;
  poinsot::planner::PlannerConfig c;
  ParameterTable t("planner");
  const CLI::Validator method(
      [](std::string& v) -> std::string {
        return poinsot::solver::method_from_string(v) ? std::string() : "unknown method '" + v + "'";
      },
      "METHOD");
  t.add("spacecraft", "--spacecraft", c.spacecraft, "served spacecraft ids (default: every spacecraft)",
        poinsot::component::bounded_name(poinsot::transport::kMaxIdLength))
      .add("queue_capacity", "--queue-capacity", c.queue_capacity, "pending requests kept",
           CLI::Range(std::size_t{1}, std::size_t{100'000'000}))
      .add("dedup_capacity", "--dedup-capacity", c.dedup_capacity, "request ids remembered for de-duplication",
           CLI::Range(std::size_t{1}, std::size_t{100'000'000}))
      .add("default_method", "--default-method", c.default_method,
           "method when a request names none (auto, eigenaxis, regular_precession, quasi_optimal, optimal, "
           "optimal_torque)",
           method)
      .add("status_retention", "--status-retention", c.status_retention,
           "newest statuses kept for late joiners; older ones are unregistered (0 = keep all)")
      .add("epoch_lead_s", "--epoch-lead", c.epoch_lead_s,
           "epoch_s = 0 (as soon as possible): the epoch is the answer time plus this [s]", CLI::Range(0.0, 3600.0))
      .add("max_epoch_age_s", "--max-epoch-age", c.max_epoch_age_s,
           "an epoch further in the past is rejected stale_epoch [s]", CLI::Range(0.0, 86400.0))
      .add("max_epoch_lead_s", "--max-epoch-lead", c.max_epoch_lead_s,
           "an epoch further ahead is rejected bad_epoch [s]", CLI::Range(0.0, 3.2e7))
      .add("use_sim_time", "--use-sim-time,!--no-use-sim-time", c.use_sim_time,
           "mission clock from poinsot/clock (a faster-than-real-time sim) instead of UNIX time")
      .add("worker_threads", "--worker-threads", c.worker_threads,
           "worker threads solving requests; requests are sharded by spacecraft id, so one spacecraft's answers keep "
           "their order (1 = one worker, arrival order)",
           CLI::Range(std::size_t{1}, std::size_t{16}))
      .add("watchdog_period_s", "--watchdog-period", c.watchdog_period_s,
           "a request held by a worker longer than this turns the planner degraded [s]", CLI::Range(0.05, 86400.0))
      .add("inject_delay_ms", "--inject-delay-ms", c.inject_delay_ms,
           "fault injection, tests only: sleep this long before each solve (a slow, stuck or killed planner)",
           CLI::Range(0, 3'600'000));
  return poinsot::component::component_main(
      argc, argv,
      {"poinsot-planner", "planner",
       "poinsot-planner: answers ManeuverRequests with a ReferenceProfile and one ManeuverStatus each"},
      t, [&](poinsot::component::CommonOptions common) {
        return std::make_unique<poinsot::planner::Planner>(std::move(common), c);
      });
}

}  // namespace

int main(int argc, char** argv) {
  return poinsot::component::guarded_main("poinsot-planner", run, argc, argv);
}
