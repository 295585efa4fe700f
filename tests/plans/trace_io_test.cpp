// Trace files: the exact bytes written, round trips, atomic saves, and the messages of files
// that cannot be loaded.
#include "plans/trace_io.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace arplan::plans {
namespace {

namespace fs = std::filesystem;

TraceEvent event(double time, std::string kind, std::map<std::string, TraceValue> fields) {
  return TraceEvent{time, std::move(kind), std::move(fields)};
}

Trace small_trace() {
  Trace t;
  t.header = {{"plan", "pick.rpl"}, {"seed", int64_t{42}}, {"sandboxed", true}};
  t.events.push_back(event(0, "task-created",
                           {{"task", int64_t{1}},
                            {"parent", nullptr},
                            {"path", "((top-level pick))"},
                            {"name", "(top-level pick)"}}));
  t.events.push_back(event(1.5, "at-location",
                           {{"task", int64_t{1}},
                            {"designator", nullptr},
                            {"resolved", std::vector<double>{1, 2.25, -0.5}},
                            {"reached", std::vector<double>{1.000001, 2.25, -0.5}}}));
  t.events.push_back(event(2, "task-status",
                           {{"task", int64_t{1}},
                            {"status", "failed"},
                            {"result", nullptr},
                            {"error", "said \"no\"\n\x01"},
                            {"error-type", "manipulation-failed"}}));
  return t;
}

const char* const kSmallTraceText =
    R"json({"arplan-trace": 1, "plan": "pick.rpl", "sandboxed": true, "seed": 42}
{"ev": "task-created", "name": "(top-level pick)", "parent": null, "path": "((top-level pick))", "t": 0.000000, "task": 1}
{"designator": null, "ev": "at-location", "reached": [1.000001, 2.250000, -0.500000], "resolved": [1.000000, 2.250000, -0.500000], "t": 1.500000, "task": 1}
{"error": "said \"no\"\n\u0001", "error-type": "manipulation-failed", "ev": "task-status", "result": null, "status": "failed", "t": 2.000000, "task": 1}
)json";

bool same_trace(const Trace& a, const Trace& b) {
  return a.header == b.header && a.events == b.events;
}

std::string load_error(std::string_view text) {
  try {
    trace_from_jsonl(text, "run.jsonl");
  } catch (const TraceFileError& e) {
    return e.what();
  }
  return "no error";
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class TraceFiles : public ::testing::Test {
 protected:
  TraceFiles() {
    std::string pattern = (fs::temp_directory_path() / "arplan-trace-io-XXXXXX").string();
    dir = mkdtemp(pattern.data());
  }
  ~TraceFiles() override { fs::remove_all(dir); }
  fs::path dir;
};

TEST(TraceJsonl, WritesSortedKeysAndFixedPrecisionFloats) {
  EXPECT_EQ(trace_to_jsonl(small_trace()), kSmallTraceText);
}

TEST(TraceJsonl, EmptyTraceIsTheHeaderAlone) {
  EXPECT_EQ(trace_to_jsonl(Trace{}), "{\"arplan-trace\": 1}\n");
}

TEST(TraceJsonl, LoadingGivesTheTraceThatWasSaved) {
  Trace t = small_trace();
  t.events.push_back(event(2.125, "world",
                           {{"event", "collision"},
                            {"subject", "left-arm"},
                            {"other", "table \u00e9"},
                            {"reason", ""},
                            {"pose", std::vector<double>{}},
                            {"covariance", std::vector<double>{0.001, -0.25, 1e6}}}));
  // Plan data may be recorded typed rather than printed.
  t.events.push_back(
      event(3, "task-status", {{"task", int64_t{1}}, {"status", "succeeded"}, {"result", 0.25}}));
  t.events.push_back(event(3, "fluent", {{"name", "speed"}, {"value", int64_t{-3}}}));
  t.events.push_back(event(3, "designator",
                           {{"designator", int64_t{2}}, {"solution", std::vector<double>{1, 2}}}));
  Trace loaded = trace_from_jsonl(trace_to_jsonl(t), "t.jsonl");
  EXPECT_TRUE(same_trace(loaded, t));
  EXPECT_EQ(std::get<std::string>(loaded.events[2].fields.at("error")), "said \"no\"\n\x01");
  EXPECT_TRUE(std::holds_alternative<int64_t>(loaded.header.at("seed")));
  EXPECT_EQ(loaded.header.count("arplan-trace"), 0u);
}

TEST(TraceJsonl, SavingALoadedTraceGivesTheSameBytes) {
  EXPECT_EQ(trace_to_jsonl(trace_from_jsonl(kSmallTraceText, "golden.jsonl")), kSmallTraceText);
}

TEST(TraceJsonl, IntegerTimesAndArraysLoadAsFloats) {
  Trace t = trace_from_jsonl(
      "{\"arplan-trace\": 1}\n"
      "{\"ev\": \"belief\", \"t\": 3, \"task\": 2, \"object\": \"cup\", \"position\": [1, 2, 0],"
      " \"covariance\": [0.5, 0, 0.5]}\n",
      "x.jsonl");
  ASSERT_EQ(t.events.size(), 1u);
  EXPECT_EQ(t.events[0].time, 3.0);
  EXPECT_EQ(std::get<std::vector<double>>(t.events[0].fields.at("position")),
            (std::vector<double>{1, 2, 0}));
  EXPECT_EQ(std::get<int64_t>(t.events[0].fields.at("task")), 2);
}

TEST(TraceJsonl, RefusesWhatTheFormatCannotHold) {
  Trace t = small_trace();
  t.events[1].fields["reached"] = std::vector<double>{1, NAN, 0};
  try {
    trace_to_jsonl(t);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "trace event 1 (at-location): \"reached\" holds a non-finite float, which JSON "
                 "cannot hold");
  }
  t = small_trace();
  t.events[0].fields["t"] = 1.0;
  EXPECT_THROW(trace_to_jsonl(t), std::invalid_argument);
}

TEST(TraceJsonl, LoadErrorsNameFileLineAndWhat) {
  const std::string header = "{\"arplan-trace\": 1}\n";
  EXPECT_EQ(load_error(""),
            "run.jsonl:1: empty: expected the header line {\"arplan-trace\": 1, ...}");
  EXPECT_EQ(load_error("{\"plan\": \"p\"}\n"),
            "run.jsonl:1: not an ARPlan trace: the first line has no \"arplan-trace\" key");
  EXPECT_EQ(load_error("{\"arplan-trace\": 2}\n"),
            "run.jsonl:1: unsupported trace schema version 2 (this build reads 1)");
  EXPECT_EQ(load_error("{\"arplan-trace\": \"1\"}\n"),
            "run.jsonl:1: unsupported trace schema version \"1\" (this build reads 1)");
  std::string not_json = load_error(header + "{\"ev\": \"goal\", \"t\": }\n");
  EXPECT_EQ(not_json.rfind("run.jsonl:2:21: not JSON: syntax error", 0), 0u) << not_json;
  EXPECT_EQ(load_error(header + "[1, 2]\n"), "run.jsonl:2: expected a JSON object, got array");
  EXPECT_EQ(load_error(header + "{\"t\": 1.0}\n"),
            "run.jsonl:2: the event has no \"ev\" key (its kind)");
  EXPECT_EQ(load_error(header + "{\"ev\": 7, \"t\": 1.0}\n"),
            "run.jsonl:2: \"ev\" must be a string, got 7");
  EXPECT_EQ(load_error(header + "{\"ev\": \"goal\"}\n"),
            "run.jsonl:2: the goal event has no \"t\" key (its time)");
  EXPECT_EQ(load_error(header + "{\"ev\": \"goal\", \"t\": \"soon\"}\n"),
            "run.jsonl:2: \"t\" must be a number, got \"soon\"");
  EXPECT_EQ(load_error(header + "{\"ev\": \"goal\", \"t\": 1.0, \"task\": \"one\"}\n"),
            "run.jsonl:2: \"task\" of a goal event must be an integer, got \"one\"");
  EXPECT_EQ(load_error(header + "{\"ev\": \"task-created\", \"t\": 0, \"parent\": 1.5}\n"),
            "run.jsonl:2: \"parent\" of a task-created event must be an integer or null, got 1.5");
  EXPECT_EQ(load_error(header + "{\"ev\": \"world\", \"t\": 0, \"pose\": [1, \"a\"]}\n"),
            "run.jsonl:2: \"pose\" must be an array of numbers, got [1,\"a\"]");
  EXPECT_EQ(load_error(header + "{\"ev\": \"fluent\", \"t\": 0, \"value\": {\"a\": 1}}\n"),
            "run.jsonl:2: \"value\" holds a JSON object, which a trace field cannot hold");
  // Blank lines are skipped but still counted.
  EXPECT_EQ(load_error(header + "\n\n{\"t\": 1.0}\n"),
            "run.jsonl:4: the event has no \"ev\" key (its kind)");
}

// Found writing fuzz/trace_fuzzer; its input is fuzz/regressions/trace/number-overflow.
TEST(TraceJsonl, ANumberBeyondADoubleIsALoadErrorAtItsLine) {
  EXPECT_EQ(load_error("{\"arplan-trace\": 1}\n{\"ev\": \"goal\", \"t\": 1e400}\n"),
            "run.jsonl:2: number overflow parsing '1e400'");
}

// Found writing fuzz/trace_fuzzer; its input is fuzz/regressions/trace/deeply-nested-array.
TEST(TraceJsonl, ErrorsNameDeeplyNestedValuesWithoutPrintingThem) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  EXPECT_EQ(
      load_error("{\"arplan-trace\": 1}\n{\"ev\": \"world\", \"t\": 0, \"pose\": " + deep + "}\n"),
      "run.jsonl:2: \"pose\" must be an array of numbers, got a nested JSON array");
  EXPECT_EQ(load_error("{\"arplan-trace\": 1}\n{\"ev\": " + deep + ", \"t\": 0}\n"),
            "run.jsonl:2: \"ev\" must be a string, got a nested JSON array");
  // Long flat values are cut short.
  const std::string line = load_error("{\"arplan-trace\": 1}\n{\"ev\": \"goal\", \"t\": \"" +
                                      std::string(500, 'x') + "\"}\n");
  EXPECT_EQ(line, "run.jsonl:2: \"t\" must be a number, got \"" + std::string(76, 'x') + "...");
}

TEST_F(TraceFiles, SaveThenLoadRoundTrips) {
  std::string path = (dir / "run.jsonl").string();
  save_trace_file(small_trace(), path);
  EXPECT_EQ(read_file(path), kSmallTraceText);
  EXPECT_TRUE(same_trace(load_trace_file(path), small_trace()));
}

TEST_F(TraceFiles, SaveReplacesTheFileWholeAndLeavesNoTemporary) {
  std::string path = (dir / "run.jsonl").string();
  save_trace_file(small_trace(), path);
  save_trace_file(Trace{}, path);
  EXPECT_EQ(read_file(path), "{\"arplan-trace\": 1}\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
}

TEST_F(TraceFiles, AFailedSaveKeepsTheOldFile) {
  std::string path = (dir / "run.jsonl").string();
  save_trace_file(small_trace(), path);
  Trace bad = small_trace();
  bad.events[0].time = INFINITY;
  EXPECT_THROW(save_trace_file(bad, path), std::invalid_argument);
  EXPECT_EQ(read_file(path), kSmallTraceText);
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);

  std::string nowhere = (dir / "missing" / "run.jsonl").string();
  try {
    save_trace_file(small_trace(), nowhere);
    FAIL() << "no error";
  } catch (const TraceFileError& e) {
    EXPECT_NE(std::string(e.what()).find(": cannot create: No such file or directory"),
              std::string::npos)
        << e.what();
  }
}

TEST_F(TraceFiles, LoadErrorsNameThePath) {
  std::string missing = (dir / "missing.jsonl").string();
  try {
    load_trace_file(missing);
    FAIL() << "no error";
  } catch (const TraceFileError& e) {
    EXPECT_EQ(std::string(e.what()), missing + ": cannot open: No such file or directory");
  }
  std::string path = (dir / "bad.jsonl").string();
  std::ofstream(path) << "{\"arplan-trace\": 1}\n{\"ev\": \"goal\"}\n";
  try {
    load_trace_file(path);
    FAIL() << "no error";
  } catch (const TraceFileError& e) {
    EXPECT_EQ(std::string(e.what()), path + ":2: the goal event has no \"t\" key (its time)");
  }
}

}  // namespace
}  // namespace arplan::plans
