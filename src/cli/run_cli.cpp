#include <iostream>

#include "agri_machine_stack/cli/commands.hpp"

namespace agri_machine_stack {
namespace cli {

int runCli(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const ExitStatus& e) {
    std::cerr << "agri: " << e.what() << "\n";
    return e.status();
  } catch (const std::exception& e) {
    std::cerr << "agri: error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}

}  // namespace cli
}  // namespace agri_machine_stack
