// `agri`: the project's command-line tool (design calculators, later DEM and DOE runs).
#include <iostream>

#include "agri_machine_stack/cli/commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"agri: tillage and seeding machine calculators of agri_machine_stack"};
  app.require_subcommand(1);
  agri_machine_stack::cli::addBladeCommand(app);
  agri_machine_stack::cli::addDoeCommand(app);
  agri_machine_stack::cli::addQualityCommands(app);
  agri_machine_stack::cli::addBagCommands(app);
  agri_machine_stack::cli::addDemCommand(app);
  agri_machine_stack::cli::addKnifeCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "agri: error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
