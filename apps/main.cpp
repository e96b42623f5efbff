// sacnav: train, evaluate and deploy learned local planners. Exit codes: 0 success, 2 bad input,
// 1 internal failure.
#include <cstdio>
#include <exception>

#include "apps/commands.hpp"
#include "sacnav/core/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"sacnav: deep-RL local planners for mobile robots (EP-PER-SAC and baselines)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", SACNAV_VERSION);
  sacnav::apps::add_scenario_commands(app);
  sacnav::apps::add_demo_command(app);
#ifdef SACNAV_HAVE_TORCH
  sacnav::apps::add_learner_commands(app);
  sacnav::apps::add_experiment_command(app);
#endif
  sacnav::apps::add_eval_commands(app);
  sacnav::apps::add_report_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  } catch (const sacnav::InputError& e) {
    std::fprintf(stderr, "sacnav: error: %s\n", e.what());
    return 2;
  } catch (const sacnav::NumericalError& e) {
    std::fprintf(stderr, "sacnav: numerical error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sacnav: internal failure: %s\n", e.what());
    return 1;
  }
  return 0;
}
