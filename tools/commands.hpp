// The `poinsot` command's subcommands. Each lives in its own file and registers itself on the CLI11 app.
#pragma once

namespace CLI {
class App;
}

namespace poinsot::tools {

void add_solve_command(CLI::App& app);    // solve.cpp: JSON Lines in, verified profiles out
void add_compare_command(CLI::App& app);  // compare.cpp: quasi_optimal vs optimal accuracy study
void add_plot_command(CLI::App& app);     // plot.cpp: ω, λ, ε against time for one manoeuvre
void add_request_command(CLI::App& app);  // request.cpp: publish requests to a running planner over DDS

}  // namespace poinsot::tools
