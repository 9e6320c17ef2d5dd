#include "verification/specimen_cache.hpp"

#include <cstdio>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/atomic_file.hpp"
#include "common/hash.hpp"
#include "verification/sphere_file.hpp"

namespace grainwave::verification {

namespace {

std::string g17(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

nlohmann::json vec(const dem::Vec3& v) {
  return {v[0], v[1], v[2]};
}
dem::Vec3 vec(const nlohmann::json& j) {
  return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()};
}

std::string checksum(const std::string& text) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx",
                static_cast<unsigned long long>(common::fnv1a(common::kStoredHashBasis, text)));
  return buf;
}

}  // namespace

std::filesystem::path specimen_cache_entry(const std::filesystem::path& cache, std::uint64_t hash) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(hash));
  return cache / buf;
}

void store_cached_specimen(const std::filesystem::path& cache, std::uint64_t hash,
                           const std::string& description, const lab::Specimen& s) {
  const auto dir = specimen_cache_entry(cache, hash);
  std::ostringstream spheres;
  spheres << "# grainwave specimen: x y z r (m); box lo " << g17(s.box.lo[0]) << ' '
          << g17(s.box.lo[1]) << ' ' << g17(s.box.lo[2]) << " hi " << g17(s.box.hi[0]) << ' '
          << g17(s.box.hi[1]) << ' ' << g17(s.box.hi[2]) << '\n';
  for (std::size_t i = 0; i < s.radius.size(); ++i)
    spheres << g17(s.position[i][0]) << ' ' << g17(s.position[i][1]) << ' ' << g17(s.position[i][2])
            << ' ' << g17(s.radius[i]) << '\n';
  const lab::GenesisStats& st = s.stats;
  nlohmann::json j = {{"description", description},
                      {"count", s.radius.size()},
                      {"density", s.density},
                      {"box_lo", vec(s.box.lo)},
                      {"box_hi", vec(s.box.hi)},
                      {"porosity", st.porosity},
                      {"coordination", st.coordination},
                      {"mechanical_coordination", st.mechanical_coordination},
                      {"floaters", st.floaters},
                      {"floaters_before_reduction", st.floaters_before_reduction},
                      {"locked_in_stress_Pa", st.locked_in_stress},
                      {"wall_stress_Pa", vec(st.wall_stress)},
                      {"unbalanced_force_ratio", st.unbalanced_force_ratio},
                      {"friction_used", st.friction_used},
                      {"steps", st.steps},
                      {"phase_steps",
                       {{"expansion", st.expansion_steps},
                        {"compaction", st.compaction_steps},
                        {"isotropic_stress", st.isotropic_stress_steps},
                        {"friction_tuning", st.friction_tuning_steps},
                        {"floater_reduction", st.floater_steps}}},
                      {"size_m", vec(st.size)},
                      {"spheres_fnv1a", checksum(spheres.str())}};
  // Spheres first: an entry counts as present only once its genesis.json exists.
  common::write_file_atomically(dir / "specimen.txt", spheres.str());
  common::write_file_atomically(dir / "genesis.json", j.dump(2) + "\n");
}

std::optional<lab::Specimen> load_cached_specimen(const std::filesystem::path& cache,
                                                  std::uint64_t hash,
                                                  const std::string& description,
                                                  std::string* why) {
  const auto dir = specimen_cache_entry(cache, hash);
  std::ifstream meta(dir / "genesis.json");
  std::ifstream spheres_file(dir / "specimen.txt", std::ios::binary);
  if (!meta || !spheres_file) return std::nullopt;
  auto unusable = [&](const std::string& what) -> std::optional<lab::Specimen> {
    if (why) *why = "specimen cache entry " + dir.string() + " " + what;
    return std::nullopt;
  };
  const std::string text{std::istreambuf_iterator<char>(spheres_file), {}};
  try {
    const nlohmann::json j = nlohmann::json::parse(meta);
    if (j.at("description").get<std::string>() != description)
      return unusable("was made by another description (a hash collision)");
    if (j.value("spheres_fnv1a", std::string()) != checksum(text))
      return unusable("does not match its checksum (edited or damaged, or of an older build)");
    lab::Specimen s;
    s.density = j.at("density").get<double>();
    s.box.lo = vec(j.at("box_lo"));
    s.box.hi = vec(j.at("box_hi"));
    lab::GenesisStats& st = s.stats;
    st.porosity = j.at("porosity").get<double>();
    st.coordination = j.at("coordination").get<double>();
    st.mechanical_coordination = j.at("mechanical_coordination").get<double>();
    st.floaters = j.at("floaters").get<int>();
    st.floaters_before_reduction = j.at("floaters_before_reduction").get<int>();
    st.locked_in_stress = j.at("locked_in_stress_Pa").get<double>();
    st.wall_stress = vec(j.at("wall_stress_Pa"));
    st.unbalanced_force_ratio = j.at("unbalanced_force_ratio").get<double>();
    st.friction_used = j.at("friction_used").get<double>();
    st.steps = j.at("steps").get<std::int64_t>();
    const nlohmann::json& phases = j.at("phase_steps");
    st.expansion_steps = phases.at("expansion").get<std::int64_t>();
    st.compaction_steps = phases.at("compaction").get<std::int64_t>();
    st.isotropic_stress_steps = phases.at("isotropic_stress").get<std::int64_t>();
    st.friction_tuning_steps = phases.at("friction_tuning").get<std::int64_t>();
    st.floater_steps = phases.at("floater_reduction").get<std::int64_t>();
    st.size = vec(j.at("size_m"));
    // The spheres as any imported packing is read (SphereFileError names the line).
    const SphereSet set = read_sphere_file((dir / "specimen.txt").string());
    for (std::size_t i = 0; i < set.size(); ++i) {
      s.position.emplace_back(set.x[i], set.y[i], set.z[i]);
      s.radius.push_back(set.r[i]);
    }
    if (s.radius.size() != j.at("count").get<std::size_t>())
      return unusable("holds another number of spheres than its genesis.json says");
    return s;
  } catch (const std::exception& e) {
    return unusable(std::string("cannot be read: ") + e.what());
  }
}

lab::Specimen cached_specimen(const std::filesystem::path& cache, std::uint64_t hash,
                              const std::string& description, const lab::GenesisParams& params,
                              bool* generated,
                              const std::function<void(const std::string&)>& announce) {
  std::string why;
  if (auto s = load_cached_specimen(cache, hash, description, &why)) {
    if (generated) *generated = false;
    return *s;
  }
  if (!why.empty() && announce) announce(why + ": generating it again");
  lab::Specimen s = lab::generate_specimen(params);
  store_cached_specimen(cache, hash, description, s);
  if (generated) *generated = true;
  return s;
}

}  // namespace grainwave::verification
