// `grainwave emt` and `grainwave fjaer`: numbers agree with the library, --json has the
// documented keys, bad input exits 2 with a message naming the problem.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "analytic/effective_medium.hpp"

#include "tests/cli_support.hpp"

namespace ga = grainwave::analytic;

namespace {

using Result = grainwave::testing::CliResult;

Result run(const std::string& args, bool merge_stderr = true) {
  return grainwave::testing::run_grainwave(args, merge_stderr);
}

const std::string kPack =
    " --porosity 0.39 --coordination 6 --grain-shear '41 GPa' --grain-poisson 0.1";

}  // namespace

TEST(CliEmt, JsonMatchesTheLibrary) {
  const Result r = run("emt --model hertz-mindlin" + kPack +
                           " --pressure '1 MPa' --pressure-to '30 MPa' --points 4 --json",
                       false);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json doc = nlohmann::json::parse(r.output);
  EXPECT_EQ(doc["schema_version"], 2);
  EXPECT_EQ(doc["inputs"]["porosity"], 0.39);
  const nlohmann::json& j = doc["rows"];
  ASSERT_EQ(j.size(), 4u);
  const ga::GrainProperties grain{41e9, 0.1, 2650.0};  // the documented default density
  const ga::PackProperties pack{0.39, ga::Coordination::constant(6.0)};
  for (const auto& row : j) {
    for (const char* key :
         {"pressure_Pa", "coordination", "K_Pa", "G_Pa", "nu", "Vp_m_s", "Vs_m_s"}) {
      ASSERT_TRUE(row.contains(key)) << key;
    }
    const double p = row["pressure_Pa"].get<double>();
    const auto m = ga::effective_moduli(ga::HertzMindlin{}, grain, pack, p);
    EXPECT_NEAR(row["K_Pa"].get<double>(), m.bulk_modulus, 1e-9 * m.bulk_modulus);
    EXPECT_NEAR(row["G_Pa"].get<double>(), m.shear_modulus, 1e-9 * m.shear_modulus);
    EXPECT_NEAR(row["Vp_m_s"].get<double>(), m.vp, 1e-9 * m.vp);
  }
  EXPECT_DOUBLE_EQ(j[3]["pressure_Pa"].get<double>(), 30e6);
}

TEST(CliEmt, EveryModelRunsAndPrintsATable) {
  for (const char* model :
       {"hertz-mindlin", "walton-rough", "walton-smooth", "power2", "power2-bonded"}) {
    const Result r = run(std::string("emt --model ") + model + kPack +
                         " --grain-density '3310 kg/m3' --pressure '10 MPa' --exponents");
    EXPECT_EQ(r.exit_code, 0) << model << r.output;
    EXPECT_NE(r.output.find("Vp_m_s"), std::string::npos) << r.output;
  }
  const Result digby =
      run("emt --model digby" + kPack + " --bond-radius-ratio 0.02 --pressure '10 MPa'");
  EXPECT_EQ(digby.exit_code, 0) << digby.output;
  // Grain bulk modulus instead of the Poisson ratio (quartz 37 / 44 GPa).
  const Result quartz =
      run("emt --model walton-smooth --porosity 0.36 --coordination 9 --grain-bulk '37 GPa' "
          "--grain-shear '44 GPa' --pressure '20 MPa'");
  EXPECT_EQ(quartz.exit_code, 0) << quartz.output;
}

TEST(CliEmt, BadInputExitsTwoWithAClearMessage) {
  struct Case {
    std::string args, expect;
  };
  const std::vector<Case> cases{
      {"emt --model hertz-mindlin --porosity 1.2 --coordination 6 --grain-shear '41 GPa' "
       "--grain-poisson 0.1 --pressure '1 MPa'",
       "porosity"},
      {"emt --model hertz-mindlin" + kPack + " --pressure '-1 MPa'", "negative"},
      {"emt --model hertz-mindlin --porosity 0.39 --coordination 6 --grain-shear '41 GPa' "
       "--grain-poisson 0.5 --pressure '1 MPa'",
       "Poisson"},
      {"emt --model hertz" + kPack + " --pressure '1 MPa'", "hertz"},
      {"emt --model hertz-mindlin --porosity 0.39 --coordination 6 --pressure '1 MPa' "
       "--grain-poisson 0.1",
       "--grain-shear"},
      {"emt --model hertz-mindlin --porosity 0.39 --coordination 6 --grain-shear '41 GPa' "
       "--pressure '1 MPa'",
       "--grain-bulk"},
      {"emt --model digby" + kPack + " --pressure '1 MPa'", "--bond-radius-ratio"},
      {"emt --model hertz-mindlin" + kPack + " --pressure '10 mm'", "pressure"},
      {"emt --model hertz-mindlin" + kPack + " --pressure '1 MPa' --a-k '1e5 1/m'", "--a-k"},
  };
  for (const Case& c : cases) {
    const Result r = run(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.expect), std::string::npos) << c.args << "\n" << r.output;
  }
}

TEST(CliFjaer, TriaxialJsonHasPeakAndSummary) {
  const Result r = run(
      "fjaer --path triaxial --confining '5 MPa' --to 2% --stop-at-peak --points 20 --json", false);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(r.output);
  ASSERT_EQ(j["peaks"].size(), 1u);
  EXPECT_GT(j["peaks"][0]["sigma_z_Pa"].get<double>(), 5e6);
  EXPECT_GT(j["summary"]["E50_Pa"].get<double>(), 0.0);
  const auto& last = j["rows"].back();
  EXPECT_EQ(last["event"], "peak");
  EXPECT_NEAR(last["q"].get<double>(), 1.0, 1e-6);
  EXPECT_TRUE(j["rows"][0]["K_static_Pa"].is_null());  // not defined on a triaxial leg
}

TEST(CliFjaer, HydrostaticCycleTextAndEmtTable) {
  const Result r =
      run("fjaer --path hydrostatic --initial-stress '0.5 MPa' "
          "--to '15 MPa,8 MPa,20 MPa' --points 5");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("reversal"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("virgin"), std::string::npos) << r.output;
  // E_d, ν_d from the JSON that `grainwave emt` prints.
  const std::string table = testing::TempDir() + "emt_table.json";
  const Result emt =
      run("emt --model power2-bonded --porosity 0.39 --coordination 5 "
          "--grain-shear '41 GPa' --grain-poisson 0.1 --pressure 0 "
          "--pressure-to '30 MPa' --points 31 --json > '" +
              table + "'",
          false);
  ASSERT_EQ(emt.exit_code, 0);
  const Result f =
      run("fjaer --path uniaxial-strain --initial-stress '5 MPa' --to 0.5% "
          "--dynamic-table '" +
              table + "' --json",
          false);
  ASSERT_EQ(f.exit_code, 0) << f.output;
  const nlohmann::json j = nlohmann::json::parse(f.output);
  EXPECT_EQ(j["rows"].back()["eps_x"].get<double>(), 0.0);
}

TEST(CliFjaer, BadInputExitsTwo) {
  struct Case {
    std::string args, expect;
  };
  const std::vector<Case> cases{
      {"fjaer --path shear --initial-stress '1 MPa' --to '10 MPa'", "shear"},
      {"fjaer --path hydrostatic --to '10 MPa'", "--initial-stress"},
      {"fjaer --path hydrostatic --initial-stress '1 MPa' --to '10 mm'", "pressure"},
      {"fjaer --path triaxial --initial-stress '5 MPa' --to 5%", "stress fell to zero"},
      {"fjaer --path triaxial --initial-stress '5 MPa' --to 1% --dynamic-table /no/such/file",
       "cannot open"},
      {"fjaer --path hydrostatic --initial-stress '1 MPa' --to '10 MPa' --stop-at-peak", "strain"},
  };
  for (const Case& c : cases) {
    const Result r = run(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.expect), std::string::npos) << c.args << "\n" << r.output;
  }
}

TEST(CliFjaer, CsvTableOfDynamicModuli) {
  // The indicative formula written as a CSV table gives the same path as the formula itself.
  const std::string csv = testing::TempDir() + "dynamic.csv";
  {
    std::ofstream out(csv);
    out << "sigma_m_MPa,E_dynamic_GPa,nu_dynamic\n";
    for (int i = 0; i <= 160; ++i) {
      const double s = 0.25 * i;
      out << s << "," << 3.0 + 2.2 * std::sqrt(s) << ",0.18\n";
    }
  }
  const Result tabled =
      run("fjaer --path triaxial --confining '5 MPa' --to 0.5% --points 5 "
          "--dynamic-table '" +
              csv + "' --json",
          false);
  const Result formula =
      run("fjaer --path triaxial --confining '5 MPa' --to 0.5% --points 5 --json", false);
  ASSERT_EQ(tabled.exit_code, 0) << tabled.output;
  ASSERT_EQ(formula.exit_code, 0) << formula.output;
  const double a = nlohmann::json::parse(tabled.output)["rows"].back()["sigma_z_Pa"];
  const double b = nlohmann::json::parse(formula.output)["rows"].back()["sigma_z_Pa"];
  EXPECT_NEAR(a, b, 1e-4 * b);
  // A header without the needed columns is rejected, naming them.
  const std::string bad = testing::TempDir() + "bad.csv";
  std::ofstream(bad) << "stress,E\n1,2\n";
  const Result r =
      run("fjaer --path triaxial --confining '5 MPa' --to 0.5% --dynamic-table '" + bad + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("nu_dynamic"), std::string::npos) << r.output;
}

// A table cell is a plain number in its column's unit, and every row has the header's fields
// (issue 25: "5 kPa" was read as 5 MPa, "10abc" as 10, an extra field ignored).
TEST(CliFjaer, TableCellsThatAreNotPlainNumbersOrRowsOfAnotherWidthAreRefused) {
  struct Bad {
    const char* row;
    const char* expect;
  };
  for (const Bad& b : {Bad{"5 kPa,10,0.2", "column 'sigma_m_MPa' is '5 kPa', not a plain number"},
                       Bad{"10abc,10,0.2", "column 'sigma_m_MPa' is '10abc'"},
                       Bad{"10,10,0.2,7", "line 2: 4 fields, the header has 3"}}) {
    const std::string csv = testing::TempDir() + "bad_cell.csv";
    std::ofstream(csv) << "sigma_m_MPa,E_dynamic_GPa,nu_dynamic\n" << b.row << "\n12,11,0.2\n";
    const Result r =
        run("fjaer --path hydrostatic --initial-stress '5 MPa' --to '10 MPa' "
            "--dynamic-table '" +
            csv + "'");
    EXPECT_EQ(r.exit_code, 2) << b.row << "\n" << r.output;
    EXPECT_NE(r.output.find(b.expect), std::string::npos) << b.row << "\n" << r.output;
  }
}

// Huge point counts are refused in range words, not after std::bad_alloc (issue 25).
TEST(CliModels, PointCountsBeyondAMillionAreRefused) {
  for (const char* args :
       {"emt --model hertz-mindlin --porosity 0.39 --coordination 5 --grain-shear '41 GPa' "
        "--grain-poisson 0.1 --pressure '1 MPa' --pressure-to '30 MPa' --points 2000000000",
        "fjaer --path hydrostatic --initial-stress '1 MPa' --to '10 MPa' --points 2000000000"}) {
    const Result r = run(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find("--points"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("1000000"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("bad_alloc"), std::string::npos) << r.output;
  }
}

// A bare number once meant SI silently: `--pressure 10` was 10 Pa, `--E0 3` 3 Pa (issue 24).
TEST(CliModels, BareDimensionalNumbersAndOldSpellingsAreRefused) {
  struct Case {
    std::string args, expect;
  };
  const std::vector<Case> cases{
      {"emt --model hertz-mindlin --porosity 0.39 --coordination 6 --pressure 10 "
       "--grain-shear 45 --grain-bulk 36.6",
       "'45' needs a unit, e.g. '45 MPa'"},
      {"emt --model hertz-mindlin" + kPack + " --pressure 10", "'10' needs a unit"},
      {"fjaer --path triaxial --confining '5 MPa' --to 1% --e0 3", "'3' needs a unit"},
      {"fjaer --path triaxial --confining '5 MPa' --to 1% --d 350", "e.g. '350 sqrt(MPa)'"},
      {"fjaer --path triaxial --confining '5 MPa' --to 1% --E0 '3 GPa'", "renamed: use --e0"},
      {"fjaer --path triaxial --confining '5 MPa' --to 1% --inv-P0 '1 GPa'",
       "renamed: use --inv-p0"},
      {"fjaer --path triaxial --confining '5 MPa' --to 1% --json --csv", "excludes"},
  };
  for (const Case& c : cases) {
    const Result r = run(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.expect), std::string::npos) << c.args << "\n" << r.output;
  }
  // The same D in its two spellings gives the same model.
  const Result a =
      run("fjaer --path triaxial --confining '5 MPa' --to 0.5% --d '350 sqrt(MPa)' --csv");
  const Result b =
      run("fjaer --path triaxial --confining '5 MPa' --to 0.5% --d '3.5e5 sqrt(Pa)' --csv");
  ASSERT_EQ(a.exit_code, 0) << a.output;
  EXPECT_EQ(a.output, b.output);
}

namespace {

std::vector<std::string> words(const std::string& line, char separator) {
  std::vector<std::string> out;
  std::string word;
  for (char ch : line + separator) {
    if (ch == separator || (separator == ' ' && ch == ' ')) {
      if (!word.empty() || separator != ' ') out.push_back(word);
      word.clear();
    } else {
      word += ch;
    }
  }
  return out;
}

// The first line of `text` that is not a comment.
std::vector<std::string> header_of(const std::string& text, char separator) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#') return words(line, separator);
  return {};
}

}  // namespace

// The text, the CSV and the JSON of one command name a column the same way, with the same SI
// value; every text row has a field per column (a blank event field misaligned pandas).
TEST(CliModels, TextCsvAndJsonShareColumnNames) {
  const std::string fjaer = "fjaer --path triaxial --confining '5 MPa' --to 1% --points 4";
  const std::string emt = "emt --model hertz-mindlin" + kPack + " --pressure '10 MPa'";
  for (const std::string& command : {fjaer, emt}) {
    const Result text = run(command, false), csv = run(command + " --csv", false),
                 json = run(command + " --json", false);
    ASSERT_EQ(text.exit_code + csv.exit_code + json.exit_code, 0) << command;
    const std::vector<std::string> csv_columns = header_of(csv.output, ',');
    const nlohmann::json rows = nlohmann::json::parse(json.output)["rows"];
    ASSERT_FALSE(rows.empty());
    ASSERT_EQ(rows[0].size(), csv_columns.size()) << command;
    for (const std::string& c : csv_columns) EXPECT_TRUE(rows[0].contains(c)) << command << c;
    const std::vector<std::string> text_columns = header_of(text.output, ' ');
    for (const std::string& c : text_columns)
      EXPECT_NE(std::find(csv_columns.begin(), csv_columns.end(), c), csv_columns.end()) << c;
    std::istringstream lines(text.output);
    int rows_seen = -1;  // the header is the first non-comment line
    for (std::string line; std::getline(lines, line);) {
      if (line.empty() || line[0] == '#') continue;
      EXPECT_EQ(words(line, ' ').size(), text_columns.size()) << command << "\n" << line;
      ++rows_seen;
    }
    EXPECT_EQ(rows_seen, static_cast<int>(rows.size())) << command;
  }
}
