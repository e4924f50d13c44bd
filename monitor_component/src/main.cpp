// poinsot-monitor: see docs/monitor.md. The parameters are declared once, here (key, flag, doc, check).
#include <memory>

#include "monitor.hpp"
#include "poinsot/component/main.hpp"

namespace {

int run(int argc, char** argv) {
  using poinsot::component::ParameterTable;
  poinsot::monitor::MonitorConfig c;
  ParameterTable t("monitor");
  // Explicit ranges, not CLI::PositiveNumber: this CLI11's PositiveNumber admits 0 and names 1.8e308 in its message.
  t.add("status_timeout_s", "--status-timeout", c.status_timeout_s, "a request unanswered this long is an alarm [s]",
        CLI::Range(1e-3, 86400.0))
      .add("liveliness_timeout_s", "--liveliness-timeout", c.liveliness_timeout_s,
           "a component silent this long is an alarm [s]", CLI::Range(1e-3, 86400.0))
      .add("terminal_error_bound_arcsec", "--bound", c.terminal_error_bound_arcsec,
           "PASS bound on the terminal attitude error [arcsec]", CLI::Range(1e-12, 1.3e6))
      .add("reference_tolerance_rad", "", c.reference_tolerance_rad,
           "the sim's q_ref against the monitor's own evaluation of the law [rad]", CLI::Range(1e-15, 3.15))
      .add("output_dir", "--output-dir", c.output_dir, "CSV and SVG per manoeuvre (empty: none)")
      .add("plot", "--plot", c.plot, "svg | none", CLI::IsMember({"svg", "none"}))
      .add("exit_after", "--exit-after", c.exit_after, "exit after N verdicts (0 = until a signal)",
           CLI::Range(0, 1'000'000'000))
      .add("timeout_s", "--timeout", c.timeout_s, "give up after this many seconds (0 = never)", CLI::Range(0.0, 1e9))
      .add("summary_file", "--summary", c.summary_file, "JSON summary written at exit");
  return poinsot::component::component_main(
      argc, argv,
      {"poinsot-monitor", "monitor",
       "poinsot-monitor: follows every manoeuvre on the bus, checks it against its own reference, judges"},
      t, [&](poinsot::component::CommonOptions common) {
        return std::make_unique<poinsot::monitor::Monitor>(std::move(common), c);
      });
}

}  // namespace

int main(int argc, char** argv) {
  return poinsot::component::guarded_main("poinsot-monitor", run, argc, argv);
}
