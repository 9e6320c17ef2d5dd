// `grainwave pick` on the hand-written tests/signal/data/hand_trace.csv (500 kHz single-cycle
// sine, receiver 30 samples = 6 us later over 12 mm: 2000 m/s) and on bad files.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/cli_support.hpp"

namespace {

using Result = grainwave::testing::CliResult;

Result run(const std::string& args) {
  return grainwave::testing::run_grainwave("pick " + args);
}

const std::string kHandTrace =
    std::string(GRAINWAVE_SOURCE_DIR) + "/tests/signal/data/hand_trace.csv";

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

TEST(SignalPickCli, PrintsEveryMethodOnAHandWrittenTrace) {
  const Result r = run("'" + kHandTrace + "' --distance '12 mm'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* name : {"first-peak", "threshold", "aic", "sta-lta", "cross-correlation",
                           "envelope-peak", "distance 0.012 m", "source 'source'"}) {
    EXPECT_TRUE(contains(r.output, name)) << name << " missing in:\n" << r.output;
  }
}

TEST(SignalPickCli, JsonGivesTravelTimeVelocityAndQualityPerMethod) {
  const Result r = run("'" + kHandTrace + "' --distance '12 mm' --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json doc = nlohmann::json::parse(r.output);
  EXPECT_EQ(doc["schema_version"], 2);
  EXPECT_DOUBLE_EQ(doc["inputs"]["distance_m"].get<double>(), 0.012);
  const nlohmann::json& picks = doc["rows"];
  ASSERT_EQ(picks.size(), 6u);
  for (const nlohmann::json& p : picks) {
    ASSERT_TRUE(p.contains("method") && p.contains("travel_time_s") && p.contains("quality"));
    EXPECT_NEAR(p["velocity_m_s"].get<double>(), 2000.0, 20.0) << p.dump();
    EXPECT_NEAR(p["travel_time_s"].get<double>() * p["velocity_m_s"].get<double>(), 0.012, 1e-9);
  }
  EXPECT_EQ(picks[0]["method"], "first-peak");
}

TEST(SignalPickCli, SpectralAddsThePhaseVelocityCurve) {
  const Result r = run("'" + kHandTrace +
                       "' --distance '1.2 cm' --json --spectral --method "
                       "first-peak,cross-correlation");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json out = nlohmann::json::parse(r.output);
  ASSERT_EQ(out["rows"].size(), 2u);
  ASSERT_GT(out["phase_velocity"].size(), 10u);
  for (const nlohmann::json& p : out["phase_velocity"]) {
    EXPECT_NEAR(p["phase_velocity_m_s"].get<double>(), 2000.0, 10.0) << p.dump();
    EXPECT_GE(p["coherence"].get<double>(), 0.9);
    EXPECT_GT(p["frequency_Hz"].get<double>(), 0.0);
  }
}

TEST(SignalPickCli, ReceiverAloneGivesArrivalTimesWithoutVelocities) {
  const Result r = run("'" + kHandTrace + "' --source none --receiver receiver --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json picks = nlohmann::json::parse(r.output)["rows"];
  EXPECT_NEAR(picks[0]["travel_time_s"].get<double>(), 6.5e-6, 0.02e-6);  // 6 us + 1/(4f)
  EXPECT_TRUE(picks[0]["velocity_m_s"].is_null());
  EXPECT_TRUE(picks[4]["travel_time_s"].is_null());  // cross-correlation needs a source
}

TEST(SignalPickCli, BadInputExitsTwoWithAClearMessage) {
  struct Case {
    std::string args;
    std::string message;
  };
  const std::string backwards =
      write_file("cli_backwards.csv", "t,s,r\n0,0,0\n2e-7,1,0\n1e-7,0,1\n3e-7,0,0\n");
  const std::string nan =
      write_file("cli_nan.csv", "t,s,r\n0,0,0\n1e-7,1,NaN\n2e-7,0,1\n3e-7,0,0\n");
  const std::string one = write_file("cli_one.csv", "t,s,r\n0,0,0\n");
  const std::string no_signal = write_file("cli_time_only.csv", "time_s\n0\n1e-7\n2e-7\n3e-7\n");
  const Case cases[] = {
      {"/no/such/file.csv", "/no/such/file.csv: cannot open"},
      {"'" + kHandTrace + "' --time clock", "hand_trace.csv:4: no time column 'clock'"},
      {"'" + kHandTrace + "' --receiver 7", "no receiver column '7'"},
      {"'" + backwards + "'", "cli_backwards.csv:4: time column 't' is not increasing"},
      {"'" + nan + "'", "cli_nan.csv:3: column 'r': 'NaN' is not a finite number"},
      {"'" + one + "'", "cli_one.csv:2: only 1 sample"},
      {"'" + no_signal + "'", "cli_time_only.csv:1: the header has one column"},
      {"'" + kHandTrace + "' --distance '12 parsec'", "--distance"},
      {"'" + kHandTrace + "' --distance '-1 mm'", "--distance must be positive"},
      {"'" + kHandTrace + "' --method peak", "unknown method 'peak'; allowed: first-peak"},
      {"'" + kHandTrace + "' --spectral", "--spectral needs a source column and --distance"},
  };
  for (const Case& c : cases) {
    const Result r = run(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.output;
    EXPECT_TRUE(contains(r.output, c.message)) << c.args << "\n" << r.output;
    EXPECT_TRUE(contains(r.output, "grainwave pick: ")) << r.output;
  }
}

// A trace with a probe header: the header's distance is used, and the verdicts follow from its
// context (here a grain speed of 1900 m/s, below the trace's 2000 m/s: nothing is admissible).
TEST(SignalPickCli, HeaderGivesTheDistanceAndTheVerdicts) {
  std::ifstream in(kHandTrace);
  const std::string body((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string header =
      "# stage: stage004\n# pulse: P_zz\n# distance: 0.012 m\n# frequency: 500000 Hz\n"
      "# amplitude: 0.951 m/s\n";
  const std::string fast =
      write_file("header_fast.csv", header + "# grain_speed: 1900 m/s\n" + body);
  const Result r = run("'" + fast + "' --json");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json doc = nlohmann::json::parse(r.output);  // outlives the loop
  for (const nlohmann::json& p : doc["rows"]) {
    EXPECT_NEAR(p["velocity_m_s"].get<double>(), 2000.0, 20.0) << p.dump();
    EXPECT_FALSE(p["admissible"].get<bool>()) << p.dump();
    EXPECT_TRUE(contains(p["reason"].get<std::string>(), "above_grain_speed")) << p.dump();
    EXPECT_EQ(p["quality"].get<double>(), 0.0) << p.dump();
  }
  const std::string slow =
      write_file("header_slow.csv", header + "# grain_speed: 5000 m/s\n" + body);
  const Result ok = run("'" + slow + "'");
  ASSERT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_TRUE(contains(ok.output, "distance 0.012 m (header)")) << ok.output;
  EXPECT_TRUE(contains(ok.output, "stage stage004, pulse P_zz")) << ok.output;
  EXPECT_TRUE(contains(ok.output, " true ") && contains(ok.output, " ok\n")) << ok.output;
  const std::string bad = write_file("header_bad.csv", "# pulse: Q_zz\n" + body);
  const Result e = run("'" + bad + "'");
  EXPECT_NE(e.exit_code, 0);
  EXPECT_TRUE(contains(e.output, "header_bad.csv:1: header 'pulse': 'Q_zz'; allowed:")) << e.output;
}

// A trace in microseconds, named so, gives the same velocities as the same trace in seconds; the
// CSV has the JSON's columns (issue 24: time_us was read as seconds, 0.0 m/s and exit 0).
TEST(SignalPickCli, MicrosecondTraceAndCsvOutput) {
  std::ifstream in(kHandTrace);
  std::string line, us_text;
  bool header = false;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      us_text += "time_us,source,receiver\n";
      header = true;
      continue;
    }
    const std::size_t comma = line.find(',');
    us_text += std::to_string(std::stod(line.substr(0, comma)) * 1e6) + line.substr(comma) + "\n";
  }
  const std::string us = write_file("cli_us.csv", us_text);
  const Result r = run("'" + us + "' --distance '12 mm' --csv");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.rfind("method,travel_time_s,velocity_m_s,quality,admissible,reason\n", 0), 0u)
      << r.output;
  EXPECT_TRUE(contains(r.output, "\nfirst-peak,6")) << r.output;  // 6 us + a quarter period
  EXPECT_TRUE(contains(r.output, "e-06,")) << r.output;           // written in seconds
  const Result s = run("'" + kHandTrace + "' --distance '12 mm' --csv");
  EXPECT_EQ(r.output, s.output);
}
