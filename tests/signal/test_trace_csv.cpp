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
