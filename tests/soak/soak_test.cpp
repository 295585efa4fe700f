// The soak's short version (bench/soak/ has the long one), with the same workloads and the
// same bounds: resident memory after the warm-up grows by at most 5 %, and open file
// descriptors and memory mappings do not grow.
#include <gtest/gtest.h>

#include "bench/soak/process_probe.hpp"
#include "bench/soak/soak_workloads.hpp"

using namespace arplan::soak;

namespace {

constexpr double kRssGrowth = 0.05;

SoakSeries series(std::vector<ProcessSample> samples) {
  SoakSeries s{"made up", "runs", {}};
  for (size_t i = 0; i < samples.size(); ++i) s.points.push_back({double(i), samples[i]});
  return s;
}

}  // namespace

TEST(SoakProbe, SamplesThisProcess) {
  const ProcessSample s = sample_process();
  EXPECT_GT(s.rss_kb, 0);
  EXPECT_GE(s.fds, 3);  // stdin, stdout, stderr
  EXPECT_GT(s.mappings, 10);
}

TEST(SoakProbe, SeesADescriptorLeftOpen) {
  const ProcessSample before = sample_process();
  FILE* f = std::fopen("/proc/self/status", "r");
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(sample_process().fds, before.fds + 1);
  std::fclose(f);
  EXPECT_EQ(sample_process().fds, before.fds);
}

TEST(SoakProbe, JudgesFromTheFirstSampleAfterTheWarmUp) {
  // Memory that doubles during the warm-up and then grows 4 % is flat; 6 % is not.
  EXPECT_TRUE(
      check_flat(series({{1000, 5, 200}, {2000, 5, 200}, {2080, 5, 200}}), 1, kRssGrowth).ok);
  EXPECT_FALSE(
      check_flat(series({{1000, 5, 200}, {2000, 5, 200}, {2120, 5, 200}}), 1, kRssGrowth).ok);
  EXPECT_FALSE(
      check_flat(series({{1000, 5, 200}, {2000, 5, 200}, {2000, 6, 200}}), 1, kRssGrowth).ok);
  EXPECT_FALSE(
      check_flat(series({{1000, 5, 200}, {2000, 5, 200}, {2000, 5, 201}}), 1, kRssGrowth).ok);
  EXPECT_FALSE(check_flat(series({{1000, 5, 200}}), 1, kRssGrowth).ok);  // nothing to compare
}

// Pick-two-cups' projections leave garbage the collector does not count (memory outside its
// heap), so resident memory climbs until the first collections, about 150 runs in: the warm-up
// is the first half.
TEST(Soak, ProjectionsLeaveMemoryDescriptorsAndMappingsFlat) {
  SoakHost host(ARPLAN_SOURCE_DIR);
  const Projections p = host.projections(600, 30, true);
  const SoakVerdict v = check_flat(p.series, 300, kRssGrowth);
  EXPECT_TRUE(v.ok) << v.message;
  EXPECT_LT(p.failures, 60) << "most seeds pick both cups";
}

// Likewise short tasks in a fresh interpreter: resident memory climbs for the first 30,000 or so.
TEST(Soak, ShortTasksLeaveMemoryDescriptorsAndMappingsFlat) {
  SoakHost host(ARPLAN_SOURCE_DIR);
  const SoakSeries s = host.short_tasks(60000, 3000);
  const SoakVerdict v = check_flat(s, 30000, kRssGrowth);
  EXPECT_TRUE(v.ok) << v.message;
}

TEST(Soak, ASimulatedHourFiresTheMonitorOncePerLightOnAndStaysFlat) {
  SoakHost host(ARPLAN_SOURCE_DIR);
  const SimulatedDay day = host.simulated_day(3600, 60, 6);
  EXPECT_EQ(day.expected, 30);
  EXPECT_EQ(day.fired, day.expected);
  const SoakVerdict v = check_flat(day.series, 360, kRssGrowth);
  EXPECT_TRUE(v.ok) << v.message;
}
