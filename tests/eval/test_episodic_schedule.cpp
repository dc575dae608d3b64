// The episodic experiment's schedule (eval/episodic_schedule.h) and its
// figures (eval/episodic_summary.h) on known inputs.
#include <gtest/gtest.h>

#include <set>

#include "evermap/core/error.h"
#include "evermap/eval/episodic_schedule.h"
#include "evermap/eval/episodic_summary.h"

namespace evermap::eval {
namespace {

constexpr Ticks kDay = 86400 * kTicksPerSecond;

EpisodicSchedule Paper() {
  EpisodicSchedule s;
  s.start = ParseIsoUtc("2026-11-02T00:00");  // a Monday
  return s;
}

int WeekdayOf(Ticks t) {  // 0 = Monday
  return static_cast<int>(((t - kUnixEpochTicks) / kDay + 3) % 7);
}

TEST(EpisodicSchedule, ThirtyEightWeekdayRunsInEightWeeks) {
  const std::vector<Ticks> times = RunTimes(Paper());
  ASSERT_EQ(times.size(), 38u);
  std::set<int64_t> days;
  for (size_t i = 0; i < times.size(); ++i) {
    EXPECT_LT(WeekdayOf(times[i]), 5) << FormatIsoUtc(times[i]);
    const double hour = TicksToSeconds(times[i] - Paper().start) / 3600.0 - 24.0 * ((times[i] - Paper().start) / kDay);
    EXPECT_GE(hour, 9.0);
    EXPECT_LT(hour, 17.0);
    days.insert((times[i] - Paper().start) / kDay);
    if (i > 0) {
      EXPECT_GT(times[i], times[i - 1]);
    }
  }
  EXPECT_EQ(days.size(), 38u) << "one run per day";
  EXPECT_LT(*days.rbegin(), 56) << "within the eight weeks";
  EXPECT_GE(*days.rbegin(), 49) << "the last week is used";
  EXPECT_GT(times.front(), TeachTime(Paper()));
}

TEST(EpisodicSchedule, EveryWeekdayWhenAsManyRunsAsWeekdays) {
  EpisodicSchedule s = Paper();
  s.weeks = 2;
  s.runs = 10;
  const std::vector<Ticks> times = RunTimes(s);
  ASSERT_EQ(times.size(), 10u);
  for (size_t i = 0; i < times.size(); ++i) {
    EXPECT_EQ((times[i] - s.start) / kDay, static_cast<int64_t>(i < 5 ? i : i + 2));
  }
}

TEST(EpisodicSchedule, SeededAndVaried) {
  EpisodicSchedule a = Paper(), b = Paper();
  b.seed = 2;
  EXPECT_EQ(RunTimes(a), RunTimes(Paper()));
  EXPECT_NE(RunTimes(a), RunTimes(b));
  // Times of day spread over the working day.
  double lo = 24, hi = 0;
  for (Ticks t : RunTimes(a)) {
    const double hour = TicksToSeconds((t - a.start) % kDay) / 3600.0;
    lo = std::min(lo, hour);
    hi = std::max(hi, hour);
  }
  EXPECT_LT(lo, 10.5);
  EXPECT_GT(hi, 15.5);
}

TEST(EpisodicSchedule, BadSchedulesAreRefused) {
  EpisodicSchedule s = Paper();
  s.start = ParseIsoUtc("2026-11-03T00:00");
  EXPECT_NE(s.Validate().value_or("").find("not a Monday"), std::string::npos);
  s = Paper();
  s.start += kTicksPerSecond * 3600;
  EXPECT_NE(s.Validate().value_or("").find("not midnight"), std::string::npos);
  s = Paper();
  s.runs = 41;
  EXPECT_NE(s.Validate().value_or("").find("runs = 41"), std::string::npos);
  EXPECT_THROW(RunTimes(s), UsageError);
  s = Paper();
  s.weeks = 0;
  EXPECT_TRUE(s.Validate());
}

TEST(EpisodicSummary, MeanAndSampleStd) {
  const MeanStd m = MeanAndStd({2, 4, 4, 4, 5, 5, 7, 9});
  EXPECT_DOUBLE_EQ(m.mean, 5.0);
  EXPECT_NEAR(m.std, 2.138089935, 1e-9);
  EXPECT_EQ(MeanAndStd({}).mean, 0.0);
  EXPECT_EQ(MeanAndStd({3}).std, 0.0);
}

// A result with runs of given lengths, one per day.
EpisodicResult WithLengths(const std::vector<double>& lengths) {
  EpisodicResult r;
  r.teach_time = ParseIsoUtc("2026-11-02T08:00");
  for (size_t i = 0; i < lengths.size(); ++i) {
    for (Robot robot : {Robot::kStatic, Robot::kAdaptive}) {
      EpisodicRun run;
      run.index = static_cast<int>(i);
      run.robot = robot;
      run.start = r.teach_time + static_cast<Ticks>(i + 1) * kDay;
      run.run.outcome = navigation::RunOutcome::kArrived;
      run.run.reached_goal = true;
      run.run.metrics.length_m = lengths[i];
      run.run.metrics.nodes = {{0, true, robot == Robot::kStatic ? 100u : 150u, 0, 1}};
      run.run.metrics.path_similarity_mean = robot == Robot::kStatic ? 50 : 60;
      r.runs.push_back(run);
    }
  }
  return r;
}

TEST(EpisodicSummary, RatiosAndTrend) {
  // Noise around a constant: flat. A steady climb of 0.1 m/day: not flat.
  std::vector<double> flat, climbing;
  for (int i = 0; i < 20; ++i) {
    flat.push_back(19.0 + ((i * 7) % 5 - 2) * 0.05);
    climbing.push_back(19.0 + 0.1 * i + ((i * 7) % 5 - 2) * 0.05);
  }
  const EpisodicSummary f = Summarise(WithLengths(flat), 0);
  EXPECT_TRUE(f.static_robot.length_trend_flat);
  EXPECT_NEAR(f.best_view_ratio, 1.5, 1e-12);
  EXPECT_NEAR(f.path_ratio, 1.2, 1e-12);
  EXPECT_EQ(f.static_robot.runs, 20);
  const EpisodicSummary c = Summarise(WithLengths(climbing), 0);
  EXPECT_FALSE(c.static_robot.length_trend_flat);
  EXPECT_NEAR(c.static_robot.length_slope_m_per_week, 0.7, 0.05);
  // Only runs from `counted_from` on count.
  const EpisodicSummary late = Summarise(WithLengths(flat), ParseIsoUtc("2026-11-12T00:00"));
  EXPECT_EQ(late.static_robot.runs, 11);
  EXPECT_EQ(late.static_robot.runs_all, 20);
}

}  // namespace
}  // namespace evermap::eval
