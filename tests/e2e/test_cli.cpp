// The command line's contract: version, help for every command, exit codes.
#include <gtest/gtest.h>

#include "cli.h"

namespace evermap::testing {
namespace {

TEST(Cli, PrintsItsVersion) {
  const auto r = Evermap("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out.rfind("evermap 0.", 0), 0u) << r.out;
}

TEST(Cli, HelpListsTheCommands) {
  for (const char* args : {"help", "--help"}) {
    const auto r = Evermap(args);
    EXPECT_EQ(r.exit_code, 0) << args;
    EXPECT_NE(r.out.find("rawlog"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("--verbose"), std::string::npos) << r.out;
  }
}

TEST(Cli, EveryCommandHasHelp) {
  for (const char* path : {"rawlog", "rawlog info", "spectral", "spectral fit", "spectral predict",
                           "spectral eval", "spectral info"}) {
    const auto via_flag = Evermap(std::string(path) + " --help");
    EXPECT_EQ(via_flag.exit_code, 0) << path;
    const auto via_help = Evermap(std::string("help ") + path);
    EXPECT_EQ(via_help.exit_code, 0) << path;
    EXPECT_EQ(via_help.out, via_flag.out) << path;
  }
  const auto info = Evermap("rawlog info --help");
  for (const char* flag : {"FILE", "--ini", "--json", "--output"}) {
    EXPECT_NE(info.out.find(flag), std::string::npos) << flag << "\n" << info.out;
  }
}

TEST(Cli, UsageErrorsExitWithTwo) {
  for (const char* args : {"", "no-such-command", "rawlog", "rawlog info", "rawlog info --bogus x",
                           "help no-such-command"}) {
    const auto r = Evermap(args);
    EXPECT_EQ(r.exit_code, 2) << "evermap " << args << "\n" << r.err;
    EXPECT_FALSE(r.err.empty()) << args;
  }
}

}  // namespace
}  // namespace evermap::testing
