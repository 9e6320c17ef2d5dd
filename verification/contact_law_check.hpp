#pragma once
// Cross-check 1 of the verification suites: the DEM's Li–Fjær law (dem/laws/li_fjaer_law.hpp, an
// incremental update per time step) driven through load / unload / reload loops and bond failure
// on one contact, against an exact reference of the same equations built from the analytic
// module (CVODE solution of eq 3 / eq 7 on plastic loading, closed forms elsewhere). This is the
// paper's Fig 6 (normal force vs normal displacement in the three states) made quantitative.
#include <string>
#include <vector>

#include "dem/laws/li_fjaer_law.hpp"

namespace grainwave::verification {

struct ContactLoopSample {
  double displacement;  // u_n (normal loops) or u_s (shear loops), m
  double force;         // F_n or F_s·e_x from the DEM law, N
  double reference_force;
  double plastic_overlap;            // u_n,p of the DEM law
  double reference_plastic_overlap;  // (normal loops)
  int state;                         // LiFjaerLaw::State of the DEM contact (0, 1, 2)
  int reference_state;
};

struct ContactLoop {
  std::string name;
  std::vector<ContactLoopSample> samples;
  double max_relative_force_error = 0.0;  // max |F − F_ref| / max |F_ref| over the loop
  int state_mismatches = 0;               // samples where the two state machines disagree
  double force_scale = 0.0;               // max |F_ref|
};

// Normal loop: u_n follows straight segments between `turning_points` (m), each cut into
// `steps_per_segment` increments. The contact starts in `initial` with u_n,p = turning_points[0]
// (bonded: the bonding step at that overlap; unbonded: a fresh contact needs u_n,p = 0 and
// turning_points[0] = 0). No shear, no rotation.
ContactLoop run_normal_loop(const std::string& name, const dem::LiFjaerLaw::Params& params,
                            dem::LiFjaerLaw::State initial, double radius,
                            const std::vector<double>& turning_points, int steps_per_segment);

// Shear loop at constant elastic overlap `overlap` (m, set first by a normal step with
// plasticity frozen): u_s along x between `turning_points` (m). Covers the Coulomb limits
// (eqs 5, 13), the h_p reduction of growing bonded shear (eq 8a/8b) and shear failure (eq 9).
ContactLoop run_shear_loop(const std::string& name, const dem::LiFjaerLaw::Params& params,
                           dem::LiFjaerLaw::State initial, double radius, double overlap,
                           const std::vector<double>& turning_points, int steps_per_segment);

// The default programme of the contact-laws suite: every state, load/unload/reload, tension
// and shear failure, re-contact as a fresh unbonded contact.
std::vector<ContactLoop> standard_contact_loops(const dem::LiFjaerLaw::Params& params,
                                                double radius, int steps_per_segment);

}  // namespace grainwave::verification
