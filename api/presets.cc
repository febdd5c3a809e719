#include "api/presets.h"

#include <string>

namespace aeroel::api {

namespace {

struct Preset {
  PresetInfo info;
  std::string_view json;
};

// Method notes sec. 7. Keys left out take their documented defaults.
const Preset kPresets[] = {
    {{"cantilever-gravity",
      "Problem 1: cantilever, L = 1 m, 4 elements, released from rest under gravity, 0-2 s"},
     R"({
  "kind": "structure",
  "name": "cantilever-gravity",
  "integrator": "icec",
  "time": {"dt_s": 0.001, "t_end_s": 2.0},
  "members": [{"start_m": [0, 0], "end_m": [1, 0], "elements": 4,
               "EA_N": 1e6, "EI_N_m2": 1, "rhoA_kg_per_m": 1, "rhoI_kg_m": 0}],
  "supports": [{"at_m": [0, 0], "u": true, "v": true, "theta": true}],
  "gravity_m_per_s2": [0, -9.81]
})"},
    {{"free-chain",
      "Problem 2: free-free chain of 4 elements, moving at 1 m/s and spinning at 1 rad/s, 0-20 s"},
     R"({
  "kind": "structure",
  "name": "free-chain",
  "integrator": "icec",
  "time": {"dt_s": 0.1, "t_end_s": 20.0},
  "members": [{"start_m": [0, 0], "end_m": [4, 0], "elements": 4,
               "EA_N": 1e4, "EI_N_m2": 10, "rhoA_kg_per_m": 1, "rhoI_kg_m": 0}],
  "initial_velocity": {"translation_m_per_s": [1, 0], "angular_rad_per_s": 1, "about_m": [2, 0]}
})"},
    {{"flying-beam",
      "Simo & Vu-Quoc flying beam: free beam of length 10 pushed and twisted for 2.5 s, 0-15 s"},
     R"({
  "kind": "structure",
  "name": "flying-beam",
  "integrator": "icec",
  "time": {"dt_s": 0.1, "t_end_s": 15.0},
  "members": [{"start_m": [0, 8], "end_m": [6, 0], "elements": 10,
               "EA_N": 1e4, "EI_N_m2": 100, "rhoA_kg_per_m": 1, "rhoI_kg_m": 10}],
  "loads": [{"at_m": [6, 0], "fx_N": 8, "fy_N": 0, "moment_N_m": 80,
             "t_start_s": 0, "t_end_s": 2.5}]
})"},
    // AGARD-AR-211 test cases 1 and 2, on the default 148 x 51 O-grid.
    {{"naca0012-subsonic", "Steady Euler, NACA 0012, M = 0.63, alpha = 2 deg, 148 x 51 O-grid"},
     R"({
  "kind": "flow",
  "name": "naca0012-subsonic",
  "airfoil": {"naca": "0012"},
  "flow": {"mach": 0.63, "alpha_deg": 2.0},
  "motion": {"type": "steady"}
})"},
    {{"naca0012-transonic",
      "Steady Euler, NACA 0012, M = 0.80, alpha = 1.25 deg, 148 x 51 O-grid, two shocks"},
     R"({
  "kind": "flow",
  "name": "naca0012-transonic",
  "airfoil": {"naca": "0012"},
  "flow": {"mach": 0.80, "alpha_deg": 1.25},
  "motion": {"type": "steady"},
  "numerics": {"residual_drop_orders": 8}
})"},
    // The paper's Table 1 (prescribed pitching about the quarter chord), after Landon,
    // AGARD-R-702 (1982), on the default 148 x 51 O-grid, three cycles; alpha(t) =
    // alpha_mean + alpha_amplitude sin(varpi t), varpi = 2 M k.
    {{"agard-ct3",
      "Pitching NACA 0012 (AGARD CT3, Table 1 row 2): M = 0.6, alpha = 4.86 + 2.44 sin(varpi t) "
      "deg, k = 0.081 about x/c = 0.25, 3 cycles"},
     R"({
  "kind": "flow",
  "name": "agard-ct3",
  "airfoil": {"naca": "0012"},
  "flow": {"mach": 0.6, "alpha_deg": 4.86},
  "motion": {"type": "pitch", "alpha_mean_deg": 4.86, "alpha_amplitude_deg": 2.44,
             "reduced_frequency": 0.081, "pivot_x": 0.25, "cycles": 3,
             "snapshot_phases_deg": [0, 90, 180, 270]}
})"},
    // agard-ct5 on a 40-chord far field: at the default 20 chords this transonic case's C_l
    // amplitude is 4% below its 60-80-chord value and the response is not periodic by the
    // third cycle (0.80%); at 40 chords: 1.5% above, 0.34% (README, far-field study).
    {{"agard-ct5",
      "Pitching NACA 0012 (AGARD CT5, Table 1 row 1): M = 0.755, alpha = 0.016 + 2.51 "
      "sin(varpi t) deg, k = 0.0814 about x/c = 0.25, 40-chord far field, 3 cycles"},
     R"({
  "kind": "flow",
  "name": "agard-ct5",
  "airfoil": {"naca": "0012"},
  "flow": {"mach": 0.755, "alpha_deg": 0.016},
  "grid": {"far_field_chords": 40},
  "motion": {"type": "pitch", "alpha_mean_deg": 0.016, "alpha_amplitude_deg": 2.51,
             "reduced_frequency": 0.0814, "pivot_x": 0.25, "cycles": 3,
             "snapshot_phases_deg": [0, 90, 180, 270]}
})"},
    // The paper's sec. VI.B (Fig. 18): the typical section of method notes sec. 5 (Lee,
    // Price & Wong's a_h = -0.5, x_alpha = 0.25, r_alpha^2 = 0.25; M = 0.5 our choice), held
    // at 5 deg until the flow is steady, then released; 10 uncoupled pitch periods.
    {{"pitch-plunge-u4",
      "Pitch/plunge typical section released from 5 deg (paper sec. VI.B): mu = 100, "
      "omega_h/omega_alpha = 0.2, U* = 4, NACA 0012, M = 0.5, 10 periods; damped"},
     R"({
  "kind": "aeroelastic",
  "name": "pitch-plunge-u4",
  "airfoil": {"naca": "0012"},
  "structure": {"type": "typical_section", "mu": 100, "x_alpha": 0.25, "r_alpha_sq": 0.25,
                "omega_ratio": 0.2, "u_star": 4, "elastic_axis": 0.25, "alpha0_deg": 5},
  "flow": {"mach": 0.5, "alpha_deg": 0},
  "time": {"periods": 10}
})"},
    {{"pitch-plunge-u8",
      "Pitch/plunge typical section released from 5 deg (paper sec. VI.B): mu = 100, "
      "omega_h/omega_alpha = 0.2, U* = 8, NACA 0012, M = 0.5, 10 periods; grows"},
     R"({
  "kind": "aeroelastic",
  "name": "pitch-plunge-u8",
  "airfoil": {"naca": "0012"},
  "structure": {"type": "typical_section", "mu": 100, "x_alpha": 0.25, "r_alpha_sq": 0.25,
                "omega_ratio": 0.2, "u_star": 8, "elastic_axis": 0.25, "alpha0_deg": 5},
  "flow": {"mach": 0.5, "alpha_deg": 0},
  "time": {"periods": 10}
})"},
    {{"flutter-search-m05",
      "Flutter search of the pitch-plunge section at M = 0.5 over U* in [4, 8] (bisection on "
      "the sign of sigma, tolerance 0.05)"},
     R"({
  "kind": "flutter_search",
  "name": "flutter-search-m05",
  "airfoil": {"naca": "0012"},
  "structure": {"type": "typical_section", "mu": 100, "x_alpha": 0.25, "r_alpha_sq": 0.25,
                "omega_ratio": 0.2, "elastic_axis": 0.25, "alpha0_deg": 5},
  "flow": {"mach": 0.5, "alpha_deg": 0},
  "time": {"periods": 10},
  "search": {"u_star_min": 4, "u_star_max": 8, "tolerance": 0.05, "max_runs": 12}
})"},
    // The flexible airfoil of paper sec. VII in the units of api/flexible_case.h (in, lbm, s;
    // E = 1e5 psi = 3.861e7 lbm/(in s^2)); Lin's original coupling, because the integrated
    // one diverges within the first two coupled steps on these loads (docs/flexible-airfoil.md).
    // flexible-fixed-a5's steady start ramps its time step over 300 iterations: with the
    // default 50 the M 0.8, 5 deg flow diverges at the trailing edge (iteration 115).
    {{"flexible-fixed-a0",
      "Flexible NACA 0012 skin held as a body by stiff springs (paper sec. VII.A, Fig. 19): "
      "M = 0.8, alpha = 0 deg, U = 7.96 in/s, steady flow then the transient deformation, 0.5 s"},
     R"({
  "kind": "flexible",
  "name": "flexible-fixed-a0",
  "airfoil": {"naca": "0012"},
  "structure": {"type": "flexible", "skin_elements": 64, "chord_in": 1, "skin_thickness_in": 0.01,
                "youngs_modulus_psi": 1e5, "skin_mass_lbm_per_in": 1,
                "k_alpha_lbm_in_per_s2": 1e6, "k_h_lbm_per_in_s2": 1e6, "k_s_lbm_per_in_s2": 1e6,
                "elastic_axis": 0.25, "alpha0_deg": 0},
  "flow": {"mach": 0.8, "alpha_deg": 0, "speed_in_per_s": 7.96, "rho_inf_lbm_per_in3": 1},
  "coupling": {"method": "original"},
  "time": {"dt_s": 0.002, "t_end_s": 0.5}
})"},
    {{"flexible-fixed-a5",
      "Flexible NACA 0012 skin held as a body by stiff springs (paper sec. VII.A, Fig. 20-21): "
      "M = 0.8, alpha = 5 deg, U = 7.96 in/s, steady flow then the transient deformation, 0.5 s"},
     R"({
  "kind": "flexible",
  "name": "flexible-fixed-a5",
  "airfoil": {"naca": "0012"},
  "structure": {"type": "flexible", "skin_elements": 64, "chord_in": 1, "skin_thickness_in": 0.01,
                "youngs_modulus_psi": 1e5, "skin_mass_lbm_per_in": 1,
                "k_alpha_lbm_in_per_s2": 1e6, "k_h_lbm_per_in_s2": 1e6, "k_s_lbm_per_in_s2": 1e6,
                "elastic_axis": 0.25, "alpha0_deg": 0},
  "flow": {"mach": 0.8, "alpha_deg": 5, "speed_in_per_s": 7.96, "rho_inf_lbm_per_in3": 1},
  "coupling": {"method": "original"},
  "time": {"dt_s": 0.002, "t_end_s": 0.5},
  "numerics": {"startup_iterations": 300}
})"},
    {{"flexible-pp-u1.19",
      "Flexible NACA 0012 on pitch/plunge springs released from 1.15 deg (paper sec. VII.B, "
      "Fig. 22-25): K_alpha = 37.167, K_h = 253.3, M = 0.8, U* = 1.19, 20 pitch periods"},
     R"({
  "kind": "flexible",
  "name": "flexible-pp-u1.19",
  "airfoil": {"naca": "0012"},
  "structure": {"type": "flexible", "skin_elements": 64, "chord_in": 1, "skin_thickness_in": 0.01,
                "youngs_modulus_psi": 1e5, "skin_mass_lbm_per_in": 1,
                "k_alpha_lbm_in_per_s2": 37.167, "k_h_lbm_per_in_s2": 253.3,
                "k_s_lbm_per_in_s2": 1e6, "elastic_axis": 0.25, "alpha0_deg": 1.15},
  "flow": {"mach": 0.8, "alpha_deg": 0, "u_star": 1.19, "rho_inf_lbm_per_in3": 1},
  "coupling": {"method": "original"},
  "time": {"steps_per_period": 100, "periods": 20}
})"},
    {{"flexible-pp-u1.81",
      "Flexible NACA 0012 on pitch/plunge springs released from 1.15 deg (paper sec. VII.B, "
      "Fig. 22-25): K_alpha = 37.167, K_h = 253.3, M = 0.8, U* = 1.81, 20 pitch periods"},
     R"({
  "kind": "flexible",
  "name": "flexible-pp-u1.81",
  "airfoil": {"naca": "0012"},
  "structure": {"type": "flexible", "skin_elements": 64, "chord_in": 1, "skin_thickness_in": 0.01,
                "youngs_modulus_psi": 1e5, "skin_mass_lbm_per_in": 1,
                "k_alpha_lbm_in_per_s2": 37.167, "k_h_lbm_per_in_s2": 253.3,
                "k_s_lbm_per_in_s2": 1e6, "elastic_axis": 0.25, "alpha0_deg": 1.15},
  "flow": {"mach": 0.8, "alpha_deg": 0, "u_star": 1.81, "rho_inf_lbm_per_in3": 1},
  "coupling": {"method": "original"},
  "time": {"steps_per_period": 100, "periods": 20}
})"},
    {{"flexible-pp-u2.42",
      "Flexible NACA 0012 on pitch/plunge springs released from 1.15 deg (paper sec. VII.B, "
      "Fig. 22-25): K_alpha = 37.167, K_h = 253.3, M = 0.8, U* = 2.42, 20 pitch periods"},
     R"({
  "kind": "flexible",
  "name": "flexible-pp-u2.42",
  "airfoil": {"naca": "0012"},
  "structure": {"type": "flexible", "skin_elements": 64, "chord_in": 1, "skin_thickness_in": 0.01,
                "youngs_modulus_psi": 1e5, "skin_mass_lbm_per_in": 1,
                "k_alpha_lbm_in_per_s2": 37.167, "k_h_lbm_per_in_s2": 253.3,
                "k_s_lbm_per_in_s2": 1e6, "elastic_axis": 0.25, "alpha0_deg": 1.15},
  "flow": {"mach": 0.8, "alpha_deg": 0, "u_star": 2.42, "rho_inf_lbm_per_in3": 1},
  "coupling": {"method": "original"},
  "time": {"steps_per_period": 100, "periods": 20}
})"},
    {{"flexible-pp-u2.51",
      "Flexible NACA 0012 on pitch/plunge springs released from 1.15 deg (paper sec. VII.B, "
      "Fig. 22-25): K_alpha = 37.167, K_h = 253.3, M = 0.8, U* = 2.51, 20 pitch periods"},
     R"({
  "kind": "flexible",
  "name": "flexible-pp-u2.51",
  "airfoil": {"naca": "0012"},
  "structure": {"type": "flexible", "skin_elements": 64, "chord_in": 1, "skin_thickness_in": 0.01,
                "youngs_modulus_psi": 1e5, "skin_mass_lbm_per_in": 1,
                "k_alpha_lbm_in_per_s2": 37.167, "k_h_lbm_per_in_s2": 253.3,
                "k_s_lbm_per_in_s2": 1e6, "elastic_axis": 0.25, "alpha0_deg": 1.15},
  "flow": {"mach": 0.8, "alpha_deg": 0, "u_star": 2.51, "rho_inf_lbm_per_in3": 1},
  "coupling": {"method": "original"},
  "time": {"steps_per_period": 100, "periods": 20}
})"},
    {{"flexible-pp-u2.42-d10",
      "Flexible NACA 0012 on pitch/plunge springs released from 10 deg (paper sec. VII.B, "
      "Fig. 22-26): K_alpha = 37.167, K_h = 253.3, M = 0.8, U* = 2.42, 20 pitch periods"},
     R"({
  "kind": "flexible",
  "name": "flexible-pp-u2.42-d10",
  "airfoil": {"naca": "0012"},
  "structure": {"type": "flexible", "skin_elements": 64, "chord_in": 1, "skin_thickness_in": 0.01,
                "youngs_modulus_psi": 1e5, "skin_mass_lbm_per_in": 1,
                "k_alpha_lbm_in_per_s2": 37.167, "k_h_lbm_per_in_s2": 253.3,
                "k_s_lbm_per_in_s2": 1e6, "elastic_axis": 0.25, "alpha0_deg": 10},
  "flow": {"mach": 0.8, "alpha_deg": 0, "u_star": 2.42, "rho_inf_lbm_per_in3": 1},
  "coupling": {"method": "original"},
  "time": {"steps_per_period": 100, "periods": 20}
})"},
};

}  // namespace

std::vector<PresetInfo> presets() {
  std::vector<PresetInfo> list;
  for (const Preset& p : kPresets) list.push_back(p.info);
  return list;
}

Result<Json> preset(std::string_view name) {
  std::string valid;
  for (const Preset& p : kPresets) {
    if (p.info.name == name) return Json::parse(p.json);
    valid += (valid.empty() ? "" : ", ") + std::string(p.info.name);
  }
  return FieldError{"preset", std::string(name), "unknown preset; valid presets: " + valid};
}

}  // namespace aeroel::api
