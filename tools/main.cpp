// The `poinsot` command: solve, compare, plot, request.
#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "commands.hpp"

namespace {

int run(int argc, char** argv) {
  CLI::App app{"poinsot: energy-optimal spacecraft attitude manoeuvres (quasi-optimal closed form and true optimum)"};
  app.require_subcommand(1);
  poinsot::tools::add_solve_command(app);
#ifdef POINSOT_HAVE_COMPARE
  poinsot::tools::add_compare_command(app);
#endif
#ifdef POINSOT_HAVE_PLOT
  poinsot::tools::add_plot_command(app);
#endif
#ifdef POINSOT_HAVE_REQUEST
  poinsot::tools::add_request_command(app);
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {
    // Subcommands report their exit status this way so that main keeps one exit path.
    return e.get_exit_code();
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    // Nothing a subcommand throws may end the process without a word: say what it was, exit 2.
    std::cerr << "poinsot: " << e.what() << "\n";
  } catch (...) {
    std::cerr << "poinsot: unknown error\n";
  }
  return 2;
}
