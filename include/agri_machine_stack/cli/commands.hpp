// Sub-commands of the `agri` command-line tool.
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

namespace agri_machine_stack {
namespace cli {

/// A command that ends with its own exit status (an interrupted run: 130) after unwinding,
/// so that every file it writes is closed; runCli prints "agri: " and the message.
class ExitStatus : public std::runtime_error {
 public:
  ExitStatus(int status, const std::string& what) : std::runtime_error(what), status_(status) {}
  int status() const { return status_; }

 private:
  int status_;
};

/// Parses the command line and runs the chosen command: a parse error exits as CLI11 says,
/// ExitStatus with its status, any other error prints "agri: error: ..." and returns 2.
int runCli(CLI::App& app, int argc, char** argv);
/// Registers `agri blade ...` on the app.
void addBladeCommand(CLI::App& app);
/// Registers `agri doe design|fit|anova|optimize|sweep`.
void addDoeCommand(CLI::App& app);
/// Registers `agri spacing`, `agri profile`, `agri meter`.
void addQualityCommands(CLI::App& app);
/// Registers `agri bag import`, `agri bag sample` and `agri bag report`.
void addBagCommands(CLI::App& app);
/// Registers `agri bag report` on the bag sub-command.
void addBagReportCommand(CLI::App& bag);
/// Runs an `agri dem run` scenario in this process; returns its summary.
nlohmann::json runDemScenario(const std::string& scenario);
/// Pours (or takes from the bed cache) and settles an `agri dem run` scenario's bed, and
/// stops there: the bed is in the cache for the runs that follow.
void prepareDemScenario(const std::string& scenario);
/// Registers `agri dem run` and `agri dem calibrate`.
void addDemCommand(CLI::App& app);
/// Registers `agri dem calibrate` on the dem sub-command.
void addCalibrateCommand(CLI::App& dem_app);
void addKnifeCommand(CLI::App& app);
/// Registers `agri guidance decode`, `agri nmea parse` and `agri isobus decode` (and names
/// `agri isobus replay`, which the agri_ros program runs).
void addGuidanceCommands(CLI::App& app);
/// Registers `agri isobus replay` (agri_ros: it writes a bag).
void addIsobusReplayCommand(CLI::App& app);
/// Registers `agri doe sweep` (on doe) and `agri scenario run` (on app).
void addSweepCommands(CLI::App& app, CLI::App& doe);

}  // namespace cli
}  // namespace agri_machine_stack
