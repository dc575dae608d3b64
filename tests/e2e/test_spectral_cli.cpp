// `evermap spectral ...` end to end on the real door data (tests/data/door-1hz).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli.h"

namespace evermap::testing {
namespace {

std::string Door(const std::string& name) {
  return ShellQuote((SourceDir() / "tests/data/door-1hz" / name).string());
}

TEST(SpectralCli, FitInfoPredictRoundTrip) {
  TempDir dir;
  const std::string model = ShellQuote((dir / "door.fre").string());
  auto r = Evermap("spectral fit --input " + Door("week.txt") +
                   " --sample-period 1 --kind uniform --order 2 --json -o " + model);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto fit = nlohmann::json::parse(r.out);
  EXPECT_EQ(fit["samples"], 604800);
  EXPECT_LT(fit["bytes"].get<int>(), 4096) << "the lossless week fits in a few kB";

  r = Evermap("spectral info --json --model " + model);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto info = nlohmann::json::parse(r.out);
  EXPECT_EQ(info["kind"], "uniform");
  EXPECT_EQ(info["order"], 2);
  EXPECT_NEAR(info["gain"].get<double>(), 0.2576, 5e-4);
  // The door's strongest rhythm is daily: one of the two periods is 24 h.
  bool daily = false;
  for (const auto& c : info["components"]) daily |= std::abs(c["period_h"].get<double>() - 24) < 0.1;
  EXPECT_TRUE(daily) << info.dump(2);

  r = Evermap("spectral predict --model " + model + " --from 604800 --to 691199 --step 3600");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  size_t lines = 0;
  for (char c : r.out) lines += c == '\n';
  EXPECT_EQ(lines, 24u);
  EXPECT_EQ(r.out.rfind("604800 ", 0), 0u) << r.out.substr(0, 80);
}

TEST(SpectralCli, EvalWithReferenceBinsReproducesThePublishedTable) {
  const auto r = Evermap("spectral eval --json --train " + Door("week.txt") + " --test " +
                         Door("day8.txt") + " --test " + Door("day9.txt") +
                         " --sample-period 1 --kind uniform --orders 0-2 --ini " +
                         ShellQuote((SourceDir() / "ini/spectral_reference.ini").string()));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  // tests/data/door-1hz/README.md: day 8 / day 9 error of the reference.
  const double day8[] = {0.358, 0.116, 0.032};
  const double day9[] = {0.267, 0.106, 0.047};
  ASSERT_EQ(j["orders"].size(), 3u);
  for (int o = 0; o < 3; ++o) {
    EXPECT_NEAR(j["orders"][o]["tests"][0]["error"].get<double>(), day8[o], 0.01) << "order " << o;
    EXPECT_NEAR(j["orders"][o]["tests"][1]["error"].get<double>(), day9[o], 0.01) << "order " << o;
  }
}

TEST(SpectralCli, BadInputIsAClearError) {
  TempDir dir;
  const auto bad = dir / "bad.txt";
  const std::string text = "0 0\n1 1\n2 maybe\n";
  WriteBytes(bad, std::vector<uint8_t>(text.begin(), text.end()));
  auto r = Evermap("spectral fit --kind nonuniform --input " + ShellQuote(bad.string()) + " -o " +
                   ShellQuote((dir / "m.fre").string()));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("bad.txt:3"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "m.fre"));

  const auto corrupt = dir / "corrupt.fre";
  WriteBytes(corrupt, {0x89, 'E', 'V', 'M', 1, 2, 3});
  r = Evermap("spectral info --model " + ShellQuote(corrupt.string()));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("corrupt.fre"), std::string::npos) << r.err;

  r = Evermap("spectral eval --train " + Door("day8.txt") + " --test " + Door("day9.txt") +
              " --sample-period 1 --orders 3-1");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--orders \"3-1\": empty range"), std::string::npos) << r.err;
  r = Evermap("spectral eval --train " + Door("day8.txt") + " --test " + Door("day9.txt") +
              " --sample-period 1 --orders 1,x");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--orders \"1,x\": expected orders in 0..4096"), std::string::npos) << r.err;
}

// One order grammar for every command (app/orders_arg.h): a..b, a-b, and lists.
TEST(SpectralCli, OrderListsInEveryForm) {
  for (const std::string orders : {"0..2", "0-2", "0,1,2"}) {
    const auto r = Evermap("spectral eval --json --train " + Door("day8.txt") + " --test " + Door("day9.txt") +
                           " --sample-period 1 --kind uniform --orders " + orders);
    ASSERT_EQ(r.exit_code, 0) << orders << ": " << r.err;
    const auto j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["orders"].size(), 3u) << orders;
    for (int o = 0; o < 3; ++o) EXPECT_EQ(j["orders"][o]["order"], o) << orders;
  }
  const auto r = Evermap("spectral eval --json --train " + Door("day8.txt") + " --test " + Door("day9.txt") +
                         " --sample-period 1 --kind uniform --orders 2,0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["orders"].size(), 2u);
  EXPECT_EQ(j["orders"][0]["order"], 2);
  EXPECT_EQ(j["orders"][1]["order"], 0);
}

}  // namespace
}  // namespace evermap::testing
