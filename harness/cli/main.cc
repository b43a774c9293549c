// tts: the harness's command-line program. Exit codes: 0 success, 1 failure while running,
// 2 bad usage or input (unknown flag, malformed value, missing file).

#include <iostream>

#include <CLI/CLI.hpp>

#include "common/config/yaml_config.h"
#include "harness/cli/cli_support.h"
#include "harness/cli/collect_command.h"
#include "harness/cli/dataset_command.h"
#include "harness/cli/demo_command.h"
#include "harness/cli/eval_command.h"
#ifdef TTS_HAVE_FRANKA
#include "harness/cli/franka_command.h"
#endif
#include "harness/cli/render_command.h"
#include "harness/cli/robot_command.h"
#include "harness/cli/sweep_command.h"
#include "harness/cli/tracks_command.h"
#include "harness/cli/train_command.h"
#include "robots/urdf_parser.h"

namespace {

// CLI11 answers an unknown command with "A subcommand is required"; this says what was wrong.
// "" if `name` is one of the commands.
std::string UnknownCommand(CLI::App& app, const std::string& name) {
  std::string names;
  for (CLI::App* c : app.get_subcommands([](CLI::App*) { return true; })) {
    if (c->check_name(name)) return "";
    names += (names.empty() ? "" : ", ") + c->get_name();
  }
  return "unknown command '" + name + "'; the commands are " + names + " (see tts --help)";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"tts-harness: simulation and evaluation harness for the Triplet-to-Track System"};
  app.require_subcommand(1);
  tts::cli::AddRenderCommand(app);
  tts::cli::AddRobotCommand(app);
#ifdef TTS_HAVE_FRANKA
  tts::cli::AddFrankaEmulatorCommand(app);
  tts::cli::AddRobotMoveCommand(*app.get_subcommand("robot"));
  tts::cli::AddRobotGripperCommand(*app.get_subcommand("robot"));
  tts::cli::RegisterFrankaRunner();
#endif
  tts::cli::AddDemoCommand(app);
  tts::cli::AddEvalCommands(app);
  tts::cli::AddCollectCommand(app);
  tts::cli::AddDatasetCommand(app);
  tts::cli::AddTrainCommand(app);
  tts::cli::AddRelationCommand(app);
  tts::cli::AddGraphCommand(app);
  tts::cli::AddTracksCommand(app);
  tts::cli::AddSweepCommand(app);
  if (argc > 1 && argv[1][0] != '-') {
    const std::string unknown = UnknownCommand(app, argv[1]);
    if (!unknown.empty()) {
      std::cerr << "tts: " << unknown << "\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const tts::cli::ExitStatus& e) {
    return e.code;
  } catch (const CLI::CallForHelp&) {
    return app.exit(CLI::CallForHelp());
  } catch (const CLI::CallForAllHelp&) {
    return app.exit(CLI::CallForAllHelp());
  } catch (const CLI::ParseError& e) {
    // CLI11 reports errors from subcommand callbacks as ParseError too; ours are wrapped.
    std::cerr << "tts: " << e.what() << " (see tts --help)\n";
    return 2;
  } catch (const tts::cli::UsageError& e) {
    std::cerr << "tts: " << e.what() << "\n";
    return 2;
  } catch (const tts::config::ConfigError& e) {
    std::cerr << "tts: " << e.what() << "\n";
    return 2;
  } catch (const tts::robots::UrdfError& e) {
    std::cerr << "tts: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "tts: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
