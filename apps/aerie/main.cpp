// aerie: the one command-line program and the only composition root (docs/architecture.md).

#include <CLI/CLI.hpp>
#include <exception>
#include <iostream>

#include "campaign_command.hpp"
#include "cli_support.hpp"
#include "estimate_command.hpp"
#include "fly_command.hpp"
#include "log_command.hpp"
#include "mission_commands.hpp"
#include "report_command.hpp"
#include "sim_command.hpp"
#include "station_commands.hpp"
#include "vehicle_command.hpp"
#include "vision_commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"aerie: long-duration autonomous rotorcraft stack and SITL simulator"};
  app.require_subcommand(1);
  aerie::cli::add_mission_commands(app);
  aerie::cli::add_fly_command(app);
  aerie::cli::add_vision_commands(app);
  aerie::cli::add_estimate_commands(app);
  aerie::cli::add_sim_command(app);
  aerie::cli::add_station_commands(app);
  aerie::cli::add_vehicle_command(app);
  aerie::cli::add_campaign_command(app);
  aerie::cli::add_report_command(app);
  aerie::cli::add_log_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    // A bad command line is bad input like any other: one sentence, status 1.
    std::cerr << "aerie: " << e.what() << " (see --help)\n";
    return 1;
  } catch (const aerie::cli::ExitRequest& e) {
    return e.status();
  } catch (const aerie::cli::CommandError& e) {
    std::cerr << "aerie: " << e.what() << "\n";
    return 1;
  } catch (const aerie::cli::RunFailed& e) {
    std::cerr << "aerie: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "aerie: internal error: " << e.what() << "\n";
    return 3;
  }
  return 0;
}
