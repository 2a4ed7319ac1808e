// mrcr: the command line of the MRCR engine. Every subcommand lives in its own file here.
// Exit codes: 0 success, 1 a check failed (e.g. an invalid plan), 2 bad input.
#include <algorithm>
#include <iostream>
#include <memory>
#include <system_error>

#include "engine/model/InputError.hpp"
#include "instances/io/JsonFile.hpp"
#include "tools/cli/Command.hpp"

namespace mrcr::cli {
std::vector<CommandInfo>& commands() {
  static std::vector<CommandInfo> all;
  return all;
}

// Every message is one line of bounded length, whatever the input put into it: control
// characters (a newline in a field value could forge a second "mrcr: error:" line) are escaped
// and the text is cut, so a 50 MB string in a file is not echoed back.
std::string oneLine(const std::string& message) { return mrcr::shownText(message, 400); }

namespace {
// The whole command line but the last net, which main adds.
int runCommandLine(int argc, char** argv) {
  CLI::App app{"mrcr: multi-robot clutter removal planning engine"};
  app.require_subcommand(1);
  // Usage errors get the one line bad input always gets (COMMON rule), not CLI11's two.
  app.failure_message(
      [](const CLI::App*, const CLI::Error& e) { return "mrcr: error: " + oneLine(e.what()) + " (see --help)\n"; });
  auto& cmds = commands();
  std::sort(cmds.begin(), cmds.end(), [](auto& a, auto& b) { return a.name < b.name; });
  std::vector<std::function<int()>> actions(cmds.size());
  std::vector<CLI::App*> subs;
  for (std::size_t i = 0; i < cmds.size(); ++i) {
    CLI::App* sub = app.add_subcommand(cmds[i].name, cmds[i].description);
    actions[i] = cmds[i].setup(*sub);
    subs.push_back(sub);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    for (std::size_t i = 0; i < subs.size(); ++i)
      if (subs[i]->parsed()) return actions[i]();
  } catch (const mrcr::InputError& e) {
    std::cerr << "mrcr: error: " << oneLine(e.what()) << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "mrcr: error: out of memory\n";
    return 3;
  } catch (const std::system_error& e) {
    // Files and processes of the environment (a folder that is a file, a full disk): the user's
    // to fix, as bad input is; filesystem_error is a system_error and names the paths.
    std::cerr << "mrcr: error: " << oneLine(e.what()) << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "mrcr: internal error: " << oneLine(e.what()) << "\n";
    return 4;
  }
  return 0;
}
}  // namespace
}  // namespace mrcr::cli

int main(int argc, char** argv) {
  // Building the subcommands (before the parse) can throw too, e.g. CLI11 refusing an option
  // a command registers twice: a defect, reported as one line with code 4, not std::terminate.
  try {
    return mrcr::cli::runCommandLine(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "mrcr: internal error: " << mrcr::cli::oneLine(e.what()) << "\n";
  } catch (...) {
    std::cerr << "mrcr: internal error: an exception of unknown type\n";
  }
  return 4;
}
