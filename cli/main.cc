// adsbtrack: one executable, subcommands as in docs/interfaces.md.
//   adsbtrack <command> [--flags]     adsbtrack help     adsbtrack <command> --help
#include <gflags/gflags.h>
#include <glog/logging.h>

#include <cstdlib>
#include <cstring>
#include <exception>
#include <iostream>
#include <new>
#include <set>
#include <string>
#include <vector>

#include "cli/cli_flags.h"
#include "cli/command.h"
#include "core/io/file_guard.h"
#include "core/io/temporary_files.h"
#include "core/util/errors.h"

namespace adsbtrack {
namespace {

void PrintHelp() {
  std::cout << "usage: adsbtrack <command> [--flags]\n\ncommands:\n";
  for (const Command& command : AllCommands()) {
    std::cout << "  " << command.usage << "\n      " << command.summary << "\n";
  }
  std::cout << "\n`adsbtrack <command> --help` lists a command's flags.\n"
            << "Exit status: 0 success, 2 bad usage or bad input, 1 other failure.\n";
}

// A flag's default as a user would write it (cli/cli_flags.h, NumberAsWritten): gflags
// prints a double with 17 digits (0.00029999999999999997 for 3e-4).
std::string DefaultAsWritten(const gflags::CommandLineFlagInfo& info) {
  if (info.type != "double") return info.default_value;
  return NumberAsWritten(std::strtod(info.default_value.c_str(), nullptr));
}

void PrintCommandHelp(const Command& command) {
  std::cout << "usage: adsbtrack " << command.usage << "\n\n" << command.summary
            << "\n\nflags:\n";
  for (const std::string& flag : command.flags) {
    gflags::CommandLineFlagInfo info;
    if (!gflags::GetCommandLineFlagInfo(flag.c_str(), &info)) continue;
    std::string description = info.description;
    for (const auto& [name, text] : command.flag_help) {
      if (name == flag) description = text;
    }
    std::cout << "  --" << info.name << " (" << info.type << ", default \""
              << DefaultAsWritten(info) << "\")\n      " << description << "\n";
  }
}

// gflags exits with status 1 on an unknown flag or a malformed value; docs/interfaces.md wants
// 2 and a message naming the flag, so flags are set one by one through
// gflags::SetCommandLineOption, which reports failure instead of exiting.
bool SetFlags(const Command& command, int argc, char** argv) {
  const std::set<std::string> known(command.flags.begin(), command.flags.end());
  static const std::set<std::string> kAlways = {"v", "logtostderr", "minloglevel",
                                                "stderrthreshold", "log_dir", "vmodule"};
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg.rfind("-", 0) != 0) {
      std::cerr << "adsbtrack " << command.name << ": unexpected argument '" << arg
                << "' (flags are --name=value)\n";
      return false;
    }
    arg = arg.substr(arg.rfind("--", 0) == 0 ? 2 : 1);
    const size_t equals = arg.find('=');
    std::string name = arg.substr(0, equals);
    std::string value;
    bool has_value = equals != std::string::npos;
    if (has_value) value = arg.substr(equals + 1);
    if (!known.count(name) && !kAlways.count(name)) {
      // --noflag for a boolean flag.
      if (!has_value && name.rfind("no", 0) == 0 && known.count(name.substr(2))) {
        name = name.substr(2);
        value = "false";
        has_value = true;
      } else {
        std::cerr << "adsbtrack " << command.name << ": unknown flag --" << name
                  << " (see adsbtrack " << command.name << " --help)\n";
        return false;
      }
    }
    gflags::CommandLineFlagInfo info;
    if (!gflags::GetCommandLineFlagInfo(name.c_str(), &info)) {
      std::cerr << "adsbtrack " << command.name << ": unknown flag --" << name << "\n";
      return false;
    }
    if (!has_value) {
      if (info.type != "bool") {
        std::cerr << "adsbtrack " << command.name << ": flag --" << name
                  << " needs a value (--" << name << "=...)\n";
        return false;
      }
      value = "true";
    }
    if (gflags::SetCommandLineOption(name.c_str(), value.c_str()).empty()) {
      std::cerr << "adsbtrack " << command.name << ": --" << name << ": illegal value '"
                << value << "' for a flag of type " << info.type << "\n";
      return false;
    }
    NoteFlagGiven(name);
  }
  return true;
}

int Main(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "help") == 0 || std::strcmp(argv[1], "--help") == 0 ||
      std::strcmp(argv[1], "-h") == 0) {
    if (argc >= 3) {
      for (const Command& command : AllCommands()) {
        if (command.name == std::string(argv[2])) {
          PrintCommandHelp(command);
          return 0;
        }
      }
    }
    PrintHelp();
    return argc < 2 ? 2 : 0;
  }
  const Command* selected = nullptr;
  for (const Command& command : AllCommands()) {
    if (command.name == std::string(argv[1])) selected = &command;
  }
  if (selected == nullptr) {
    std::cerr << "adsbtrack: unknown command '" << argv[1] << "' (see adsbtrack help)\n";
    return 2;
  }
  // Shift the command name out so gflags sees only the flags.
  std::vector<char*> args;
  args.push_back(argv[0]);
  for (int i = 2; i < argc; ++i) args.push_back(argv[i]);
  int flag_argc = static_cast<int>(args.size());
  char** flag_argv = args.data();
  for (int i = 1; i < flag_argc; ++i) {
    if (std::strcmp(flag_argv[i], "--help") == 0 || std::strcmp(flag_argv[i], "-h") == 0 ||
        std::strcmp(flag_argv[i], "-help") == 0) {
      PrintCommandHelp(*selected);
      return 0;
    }
  }
  if (!SetFlags(*selected, flag_argc, flag_argv)) return 2;
  FLAGS_logtostderr = true;
  google::InitGoogleLogging(argv[0]);
  EnableInputGuard();  // no output of this process may replace one of its inputs
  InstallTerminationHandlers();  // a signal or resource limit leaves no partial output
  try {
    return selected->run();
  } catch (const InputError& error) {
    std::cerr << "adsbtrack " << selected->name << ": " << error.what() << "\n";
    return 2;
  } catch (const UsageError& error) {
    std::cerr << "adsbtrack " << selected->name << ": " << error.what() << "\n";
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "adsbtrack " << selected->name
              << ": error: out of memory (no partial output left)\n";
    return 1;
  } catch (const std::exception& error) {
    std::cerr << "adsbtrack " << selected->name << ": error: " << error.what() << "\n";
    return 1;
  }
}

}  // namespace
}  // namespace adsbtrack

int main(int argc, char** argv) { return adsbtrack::Main(argc, argv); }
