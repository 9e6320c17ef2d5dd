#pragma once
// The crack log: every bond failure of a run (Li & Fjær 2012, eq 9), as the engine saw it.
//
// A law reports a failure through ContactResponse::failure and the stresses at failure; the engine
// adds what only it knows (time, step, pair, position) with CrackLog::record. Counts by mode are
// the measurement N_crack of the paper's Figs 12c-15c. write_cracks_vtu writes the log as VTK
// XML UnstructuredGrid vertices for ParaView. Stresses: compression positive, in Pa.
//
// Determinism: record in the engine's fixed gather order (or merge per-thread logs with append in
// thread order and call sort), so that the log is identical for any thread count.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "dem/contact/contact_law.hpp"

namespace grainwave::dem {

struct Crack {
  double time = 0.0;      // s
  std::int64_t step = 0;  // engine step on which the bond failed
  BondFailure mode = BondFailure::none;
  Vec3 position = Vec3::Zero();  // contact point, m
  Vec3 normal = Vec3::Zero();    // unit contact normal from particle i to particle j
  std::uint64_t particle_i = 0;  // global ids of the pair
  std::uint64_t particle_j = 0;
  double radius = 0.0;         // bond radius r_s = min(r_i, r_j), m (glyph size)
  double normal_stress = 0.0;  // σ_n = F_n/A_b at failure, Pa
  double shear_stress = 0.0;   // τ = |F_s|/A_b at failure, Pa
};

// Number of cracks by mode.
struct CrackCounts {
  std::size_t tensile = 0;
  std::size_t compressive = 0;
  std::size_t shear = 0;
  std::size_t total() const { return tensile + compressive + shear; }
};

// "tensile", "compressive", "shear" ("none" for BondFailure::none).
const char* failure_mode_name(BondFailure mode);

class CrackLog {
 public:
  // Records the failure reported in `response`; does nothing if it reports none.
  void record(double time, std::int64_t step, std::uint64_t particle_i, std::uint64_t particle_j,
              const Vec3& position, const Vec3& normal, double radius,
              const ContactResponse& response);
  void record(const Crack& crack);

  // Appends another log (e.g. a thread's) in order.
  void append(const CrackLog& other);
  // Orders the log by (step, particle_i, particle_j): independent of the recording order.
  void sort();
  void clear();

  std::span<const Crack> cracks() const { return cracks_; }
  std::size_t size() const { return cracks_.size(); }
  CrackCounts counts() const { return counts_; }

 private:
  std::vector<Crack> cracks_;
  CrackCounts counts_;
};

// Writes the cracks as VTK XML UnstructuredGrid vertices with point data (mode, step, time, pair,
// stresses, normal, radius). The file is written atomically (temporary file, then rename).
// Throws std::runtime_error if the file cannot be written.
void write_cracks_vtu(const CrackLog& log, const std::string& path);

}  // namespace grainwave::dem
