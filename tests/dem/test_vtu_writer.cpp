// The VTU files of the engine (dem/engine/vtu_writer.hpp, dem/engine/vtu_output.hpp): binary arrays
// decode to the values written, the particle file carries every documented field per particle, the
// contact network one line per contact with its bond state, and an empty set (no contacts) is
// a valid file with the placeholder cell.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "dem/engine/simulation.hpp"
#include "dem/engine/vtu_output.hpp"
#include "dem/engine/vtu_writer.hpp"
#include "dem/laws/li_fjaer_law.hpp"
#include "dem_test_support.hpp"

using namespace grainwave::dem;
namespace gt = grainwave::dem::testing;

namespace {

std::string base64_decode(const std::string& text) {
  const std::string digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  unsigned buffer = 0;
  int bits = 0;
  for (char ch : text) {
    const auto at = digits.find(ch);
    if (at == std::string::npos) continue;  // '=', newlines
    buffer = (buffer << 6) | static_cast<unsigned>(at);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((buffer >> bits) & 0xff);
    }
  }
  return out;
}

// The values of the binary DataArray `name` (its byte-count header checked and dropped).
template <class T>
std::vector<T> binary_array(const std::string& vtu, const std::string& name) {
  const auto at = vtu.find("Name=\"" + name + "\"");
  EXPECT_NE(at, std::string::npos) << name;
  if (at == std::string::npos) return {};
  const auto start = vtu.find('>', at) + 1, end = vtu.find("</DataArray>", start);
  const std::string bytes = base64_decode(vtu.substr(start, end - start));
  std::uint64_t count = 0;
  std::memcpy(&count, bytes.data(), sizeof count);
  EXPECT_EQ(count, bytes.size() - sizeof count) << name;
  std::vector<T> values(count / sizeof(T));
  if (count > 0) std::memcpy(values.data(), bytes.data() + sizeof count, count);
  return values;
}

std::string file_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::filesystem::path temp_file(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("grainwave-test-vtu-" + name);
}

}  // namespace

TEST(VtuWriter, BinaryArraysDecodeToTheValuesWritten) {
  VtuWriter vtu;
  const std::vector<Vec3> points{Vec3(0.1, 0.2, 0.3), Vec3(-1.0, 2.5e-3, 7.0), Vec3::Zero()};
  vtu.set_points(points);
  const std::vector<std::int32_t> a{0, 1}, b{1, 2};
  vtu.set_line_cells(a, b);
  const std::vector<double> force{1.5, -2.25e-7};
  const std::vector<std::int32_t> state{1, 3};
  vtu.add_cell_array("normal_force_N", force);
  vtu.add_cell_array("state", state);
  const std::string text = vtu.text();
  EXPECT_NE(text.find("NumberOfPoints=\"3\" NumberOfCells=\"2\""), std::string::npos);
  EXPECT_NE(text.find("header_type=\"UInt64\""), std::string::npos);
  EXPECT_EQ(binary_array<double>(text, "Points"),
            (std::vector<double>{0.1, 0.2, 0.3, -1.0, 2.5e-3, 7.0, 0.0, 0.0, 0.0}));
  EXPECT_EQ(binary_array<std::int32_t>(text, "connectivity"),
            (std::vector<std::int32_t>{0, 1, 1, 2}));
  EXPECT_EQ(binary_array<std::int32_t>(text, "offsets"), (std::vector<std::int32_t>{2, 4}));
  EXPECT_EQ(binary_array<std::uint8_t>(text, "types"), (std::vector<std::uint8_t>{3, 3}));
  EXPECT_EQ(binary_array<double>(text, "normal_force_N"), force);
  EXPECT_EQ(binary_array<std::int32_t>(text, "state"), state);
}

TEST(VtuWriter, RefusesArraysOfAnotherLengthAndLinesToMissingPoints) {
  VtuWriter vtu;
  const std::vector<Vec3> points(2, Vec3::Zero());
  vtu.set_points(points);
  const std::vector<std::int32_t> a{0}, far{2};
  EXPECT_THROW(vtu.set_line_cells(a, far), std::invalid_argument);
  vtu.set_vertex_cells();
  const std::vector<double> three(3, 0.0);
  EXPECT_THROW(vtu.add_point_array("radius_m", three), std::invalid_argument);
  EXPECT_THROW(vtu.add_cell_array("radius_m", three), std::invalid_argument);
  EXPECT_THROW(VtuWriter().text(), std::logic_error);
}

// No cells: one poly-vertex without points (meshio skips it, VTK draws nothing), and each cell
// array with one placeholder tuple.
TEST(VtuWriter, EmptySetHasThePlaceholderCell) {
  VtuWriter vtu;
  const std::vector<Vec3> points(4, Vec3::Ones());
  vtu.set_points(points);
  vtu.set_line_cells({}, {});
  vtu.add_cell_array("normal_force_N", std::vector<double>{});
  vtu.add_cell_array("state", std::vector<std::int32_t>{});
  EXPECT_EQ(vtu.cell_count(), 0u);
  const std::string text = vtu.text();
  EXPECT_NE(text.find("NumberOfPoints=\"4\" NumberOfCells=\"1\""), std::string::npos);
  EXPECT_TRUE(binary_array<std::int32_t>(text, "connectivity").empty());
  EXPECT_EQ(binary_array<std::int32_t>(text, "offsets"), (std::vector<std::int32_t>{0}));
  EXPECT_EQ(binary_array<std::uint8_t>(text, "types"), (std::vector<std::uint8_t>{2}));
  const std::vector<double> fn = binary_array<double>(text, "normal_force_N");
  ASSERT_EQ(fn.size(), 1u);
  EXPECT_TRUE(std::isnan(fn[0]));
  EXPECT_EQ(binary_array<std::int32_t>(text, "state"), (std::vector<std::int32_t>{-1}));
}

TEST(VtuOutput, ParticlesCarryEveryFieldByIdAndContactsOneLineEach) {
  gt::Pack p = gt::jittered_lattice(3, 1.99e-3, 1e-3, 1e-3, 0.0, 1, 0.0);
  Simulation sim(p.model, p.positions);
  sim.run(3);
  const auto particles = temp_file("particles.vtu"), contacts = temp_file("contacts.vtu");
  sim.write_particles_vtu(particles);
  sim.write_contacts_vtu(contacts);
  const std::string pv = file_text(particles);
  EXPECT_NE(pv.find("NumberOfPoints=\"27\" NumberOfCells=\"27\""), std::string::npos);
  EXPECT_EQ(binary_array<double>(pv, "radius_m"), std::vector<double>(27, 1e-3));
  const std::vector<double> force = binary_array<double>(pv, "force_N");
  ASSERT_EQ(force.size(), 81u);
  EXPECT_EQ(force[3 * 13 + 2], sim.force(13)[2]);
  EXPECT_EQ(binary_array<double>(pv, "velocity_m_per_s").size(), 81u);
  EXPECT_EQ(binary_array<double>(pv, "spin_rad_per_s").size(), 81u);
  EXPECT_EQ(binary_array<std::int32_t>(pv, "id")[26], 26);
  const std::vector<ContactInfo> all = sim.contacts();
  int pair_ends = 0, wall_contacts = 0;
  for (const ContactInfo& c : all) {
    if (c.id_j >= 0)
      pair_ends += 2;
    else
      ++wall_contacts;
  }
  const auto sum = [&](const char* name) {
    int s = 0;
    for (std::int32_t v : binary_array<std::int32_t>(pv, name)) s += v;
    return s;
  };
  EXPECT_EQ(sum("contacts_unbonded"), pair_ends);  // an unbonded law: every pair contact
  EXPECT_EQ(sum("contacts_wall"), wall_contacts);
  EXPECT_EQ(sum("bonds_intact"), 0);
  EXPECT_EQ(sum("bonds_broken"), 0);
  EXPECT_GT(sum("contacts_load_bearing"), 0);

  const std::string cv = file_text(contacts);
  const std::size_t points = 27 + static_cast<std::size_t>(wall_contacts);
  EXPECT_NE(cv.find("NumberOfPoints=\"" + std::to_string(points) + "\" NumberOfCells=\"" +
                    std::to_string(all.size()) + "\""),
            std::string::npos);
  const std::vector<double> fn = binary_array<double>(cv, "normal_force_N");
  ASSERT_EQ(fn.size(), all.size());
  EXPECT_EQ(fn[0], all[0].normal_force);
  EXPECT_EQ(binary_array<double>(cv, "shear_force_N").size(), all.size());
  EXPECT_EQ(binary_array<double>(cv, "overlap_m")[0], all[0].overlap);
  const std::vector<std::int32_t> state = binary_array<std::int32_t>(cv, "state");
  const std::vector<std::int32_t> ends = binary_array<std::int32_t>(cv, "connectivity");
  for (std::size_t c = 0; c < all.size(); ++c) {
    EXPECT_EQ(state[c], all[c].id_j >= 0 ? 0 : 3) << c;
    EXPECT_EQ(ends[2 * c], all[c].id_i);
    if (all[c].id_j >= 0) {
      EXPECT_EQ(ends[2 * c + 1], all[c].id_j);
    }
  }
  std::filesystem::remove(particles);
  std::filesystem::remove(contacts);
}

TEST(VtuOutput, ContactsOfSeparatedParticlesAreAValidEmptyNetwork) {
  gt::Pack p = gt::jittered_lattice(2, 3e-3, 1e-3, 1e-3, 0.0, 1, 1e-3);
  Simulation sim(p.model, p.positions);
  sim.evaluate_forces();
  ASSERT_TRUE(sim.contacts().empty());
  const auto file = temp_file("no-contacts.vtu");
  sim.write_contacts_vtu(file);
  const std::string cv = file_text(file);
  EXPECT_NE(cv.find("NumberOfPoints=\"8\" NumberOfCells=\"1\""), std::string::npos);
  EXPECT_EQ(binary_array<std::uint8_t>(cv, "types"), (std::vector<std::uint8_t>{2}));
  EXPECT_EQ(binary_array<std::int32_t>(cv, "state"), (std::vector<std::int32_t>{-1}));
  std::filesystem::remove(file);
}

// A Li–Fjær bond: intact in the network (state 1) and per particle, then, pulled apart, counted
// as broken on both particles.
TEST(VtuOutput, BondStatesFollowTheBondThroughItsFailure) {
  constexpr double kRadius = 0.5e-3;  // the crack-log test's pair: fails within 2 µm
  Model m;
  m.radius = {kRadius, kRadius};
  m.density = {2650.0, 2650.0};
  m.box.lo = Vec3::Constant(-1.0);
  m.box.hi = Vec3::Constant(1.0);
  m.wall_present.fill(false);
  m.pair_law = LawChoice<LiFjaerLaw>{LiFjaerLaw::Params{}};
  m.skin = 0.1 * kRadius;
  std::vector<Vec3> x = {Vec3::Zero(), Vec3(0.0, 0.0, 2.0 * kRadius)};
  Simulation sim(m, x);
  sim.controls().fixed_timestep = 1e-8;
  ASSERT_EQ(sim.bond_touching_pairs(1e-12), 1);
  sim.evaluate_forces();
  const auto particles = temp_file("bond-particles.vtu"), contacts = temp_file("bond-contacts.vtu");
  sim.write_particles_vtu(particles);
  sim.write_contacts_vtu(contacts);
  EXPECT_EQ(binary_array<std::int32_t>(file_text(contacts), "state"),
            (std::vector<std::int32_t>{1}));
  EXPECT_EQ(binary_array<std::int32_t>(file_text(particles), "bonds_intact"),
            (std::vector<std::int32_t>{1, 1}));
  for (int s = 1; s <= 20000 && sim.crack_log().size() == 0; ++s) {
    x[1].z() += 1e-9;
    sim.set_position(1, x[1]);
    sim.set_velocity(1, Vec3(0.0, 0.0, 1e-9 / 1e-8));
    sim.evaluate_forces();
  }
  ASSERT_EQ(sim.crack_log().size(), 1u);
  sim.write_particles_vtu(particles);
  const std::string pv = file_text(particles);
  EXPECT_EQ(binary_array<std::int32_t>(pv, "bonds_broken"), (std::vector<std::int32_t>{1, 1}));
  EXPECT_EQ(binary_array<std::int32_t>(pv, "bonds_intact"), (std::vector<std::int32_t>{0, 0}));
  std::filesystem::remove(particles);
  std::filesystem::remove(contacts);
}

TEST(VtuOutput, PvdListsTheFilesByTime) {
  const auto pvd = temp_file("series.pvd");
  write_pvd(pvd, {{0.5, "paraview/particles_0000.vtu"}, {1.25e-3, "paraview/particles_0001.vtu"}});
  const std::string text = file_text(pvd);
  EXPECT_NE(text.find("<DataSet timestep=\"0.5\" group=\"\" part=\"0\" "
                      "file=\"paraview/particles_0000.vtu\"/>"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("timestep=\"0.00125\""), std::string::npos) << text;
  std::filesystem::remove(pvd);
}
