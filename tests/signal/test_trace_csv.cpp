// Trace CSV files: columns by name or position, and a clear FILE:LINE error for each bad file.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "signal/trace_csv.hpp"

using namespace grainwave::signal;

namespace {

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// The message of the TraceFileError that reading (and checking the time axis of) `text` throws.
std::string error_of(const std::string& name, const std::string& text) {
  const std::string path = write_file(name, text);
  try {
    const TraceTable table = read_trace_table(path);
    uniform_time_axis(table, 0);
  } catch (const TraceFileError& e) {
    return e.what();
  }
  return "no error";
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

TEST(SignalTraceCsv, ReadsColumnsSkippingCommentsBlankLinesAndCarriageReturns) {
  const std::string path = write_file(
      "good.csv", "# lab rig 3\r\n\"t\", src ,rcv\r\n0,0,0\r\n\r\n1e-7,1,0\n2e-7,0,+1\n3e-7,0,0\n");
  const TraceTable table = read_trace_table(path);
  ASSERT_EQ(table.names, (std::vector<std::string>{"t", "src", "rcv"}));
  ASSERT_EQ(table.rows(), 4u);
  EXPECT_EQ(table.lines, (std::vector<std::size_t>{3, 5, 6, 7}));
  EXPECT_EQ(table.columns[2][2], 1.0);
  EXPECT_EQ(table.column("rcv", "receiver"), 2u);
  EXPECT_EQ(table.column("2", "source"), 1u);
  const TimeAxis axis = uniform_time_axis(table, 0);
  EXPECT_DOUBLE_EQ(axis.start, 0.0);
  EXPECT_NEAR(axis.dt, 1e-7, 1e-20);
  try {
    table.column("time", "time");
    FAIL() << "no error";
  } catch (const TraceFileError& e) {
    EXPECT_TRUE(contains(e.what(), ":2: no time column 'time'")) << e.what();
    EXPECT_TRUE(contains(e.what(), "1 't', 2 'src', 3 'rcv'")) << e.what();
  }
}

TEST(SignalTraceCsv, BadFilesNameFileAndLine) {
  EXPECT_TRUE(contains(error_of("missing.csv", ""), "empty file"));
  std::string e = error_of("one_column.csv", "time\n0\n1\n2\n3\n");
  EXPECT_TRUE(contains(e, "one_column.csv:1: the header has one column")) << e;
  e = error_of("no_header.csv", "0,1\n1,2\n");
  EXPECT_TRUE(contains(e, "no_header.csv:1: the first row is numbers")) << e;
  e = error_of("backwards.csv", "t,x\n0,0\n1e-7,1\n0.5e-7,2\n3e-7,0\n");
  EXPECT_TRUE(contains(e, "backwards.csv:4: time column 't' is not increasing")) << e;
  e = error_of("nan.csv", "t,x\n0,0\n1e-7,nan\n2e-7,0\n3e-7,0\n");
  EXPECT_TRUE(contains(e, "nan.csv:3: column 'x': 'nan' is not a finite number")) << e;
  e = error_of("text.csv", "t,x\n0,0\n1e-7,1.2.3\n2e-7,0\n3e-7,0\n");
  EXPECT_TRUE(contains(e, "text.csv:3: column 'x': '1.2.3'")) << e;
  e = error_of("one_sample.csv", "t,x\n0,1\n");
  EXPECT_TRUE(contains(e, "one_sample.csv:2: only 1 sample;")) << e;
  e = error_of("ragged.csv", "t,x,y\n0,0,0\n1e-7,1\n");
  EXPECT_TRUE(contains(e, "ragged.csv:3: 2 fields, but the header has 3")) << e;
  e = error_of("twice.csv", "t,x,x\n0,0,0\n");
  EXPECT_TRUE(contains(e, "twice.csv:1: column name 'x' appears twice")) << e;
  e = error_of("uneven.csv", "t,x\n0,0\n1e-7,1\n3e-7,2\n4e-7,0\n5e-7,0\n");
  EXPECT_TRUE(contains(e, "uneven.csv:4: time step")) << e;
  EXPECT_THROW(read_trace_table(::testing::TempDir() + "/does_not_exist.csv"), TraceFileError);
}

// "# key: value unit" lines before the header row are the trace's metadata; other comments are
// not, and a trace without any stays readable (the test above).
TEST(SignalTraceCsv, HeaderLinesBeforeTheColumnsAreMetadata) {
  const std::string path = write_file("header.csv",
                                      "# grainwave probe trace\n# pulse: S_zx\n"
                                      "# distance: 0.0125 m\n#  frequency :  400000 Hz \n"
                                      "time_s,source,receiver\n# late: 1 m\n0,0,0\n1,1,0\n"
                                      "2,0,1\n3,0,0\n");
  const TraceTable t = read_trace_table(path);
  ASSERT_EQ(t.header.size(), 3u);
  EXPECT_EQ(t.header_entry("pulse")->value, "S_zx");
  EXPECT_EQ(t.header_entry("pulse")->line, 2u);
  EXPECT_EQ(t.header_number("distance", "m"), 0.0125);
  EXPECT_EQ(t.header_number("frequency", "Hz"), 400000.0);
  EXPECT_FALSE(t.header_number("late", "m"));  // after the column names: a plain comment
  EXPECT_FALSE(t.header_number("amplitude", "m/s"));
  EXPECT_EQ(t.rows(), 4u);
}

TEST(SignalTraceCsv, BadHeaderValuesNameTheirLine) {
  const std::string path = write_file(
      "bad_header.csv", "# distance: 12 mm\n# dt: fast s\ntime_s,r\n0,0\n1,0\n2,1\n3,0\n");
  const TraceTable t = read_trace_table(path);
  auto message = [&](const char* key, const char* unit) {
    try {
      (void)t.header_number(key, unit);
    } catch (const TraceFileError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_TRUE(contains(message("distance", "m"),
                       "bad_header.csv:1: header 'distance': unit 'mm', "
                       "expected 'm'"))
      << message("distance", "m");
  EXPECT_TRUE(contains(message("dt", "s"), "bad_header.csv:2: header 'dt': 'fast' is not a finite"))
      << message("dt", "s");
  EXPECT_TRUE(contains(error_of("twice.csv", "# dt: 1 s\n# dt: 2 s\nt,r\n0,0\n1,0\n2,1\n3,0\n"),
                       "twice.csv:2: header key 'dt' appears twice (first on line 1)"));
}

// A trace in microseconds read as seconds gave 0.0 m/s and exit 0 (issue 24): the time column's
// suffix is its unit, and a suffix that is no time unit is refused.
TEST(SignalTraceCsv, TimeColumnSuffixIsItsUnit) {
  const std::string us = write_file("us.csv", "time_us,rcv\n0,0\n0.2,1\n0.4,0\n0.6,0\n");
  const TimeAxis axis = uniform_time_axis(read_trace_table(us), 0);
  EXPECT_NEAR(axis.dt, 0.2e-6, 1e-18);
  EXPECT_DOUBLE_EQ(axis.seconds_per_unit, 1e-6);
  const std::string ms = write_file("ms.csv", "time_ms,rcv\n1,0\n2,1\n3,0\n4,0\n");
  EXPECT_NEAR(uniform_time_axis(read_trace_table(ms), 0).start, 1e-3, 1e-15);
  const std::string e = error_of("min.csv", "time_min,rcv\n0,0\n1,1\n2,0\n3,0\n");
  EXPECT_TRUE(contains(e, "min.csv:1: time column 'time_min': unknown unit suffix 'min'")) << e;
  EXPECT_TRUE(contains(e, "_us")) << e;
}
