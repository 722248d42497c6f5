#include "scenario/tables.h"

#include <cmath>

#include "plant/tape_params.h"

namespace fb {

ParamTable PhysicsTable() {
  return {
      NumberParam("timestep_s", 0.0005, 1e-6, 0.01,
                  "MuJoCo timestep; period_s / timestep_s must be a whole number"),
      ChoiceParam("integrator", {"Euler", "RK4", "implicit"}, "Euler", "MuJoCo integrator"),
  };
}

ParamTable ControlTable() {
  return {NumberParam("period_s", 0.004, 1e-4, 1.0, "control period T")};
}

ParamTable TaskTable() {
  return {
      NumberParam("force_N", 30.0, 1e-3, 1e4, "desired normal force f_d"),
      ChoiceParam("force_profile", {"step", "ramp"}, "step",
                  "step: f_d from t = 0; ramp: f_d rises linearly over force_ramp_s"),
      NonNegativeParam("force_ramp_s", 0.5, "rise time of the ramp profile"),
      NumberParam("initial_gap_m", 0.01, 0.0, 0.5,
                  "distance between roller and surface at t = 0 (approach along z)"),
      NumberParam("duration_s", 5.0, 1e-3, 36000.0, "length of the run"),
      NonNegativeParam("tracking_start_s", 1.0,
                       "when the reference x starts moving along the path (end of contact stage)"),
      NumberParam("path_speed_m_per_s", 0.05, 0.0, 10.0, "speed of the reference x in tracking"),
      NumberParam("path_start_x_m", 0.0, -10.0, 10.0, "reference x during the contact stage"),
  };
}

ParamTable MetricsTable() {
  return {
      PositiveParam("contact_threshold_N", 0.5, "force above which the tool is in contact"),
      NumberParam("settling_band_pct", 5.0, 0.01, 100.0, "settling band around f_d, % of f_d"),
      NonNegativeParam("settling_allowance_s", 0.5,
                       "tracking window starts this long after tracking_start_s"),
      PositiveParam("stability_detrend_s", 0.25,
                    "stability: moving-average window; the force error minus its average is "
                    "what the loop does by itself"),
      NumberParam("stability_segment_fraction", 0.25, 0.01, 0.5,
                  "stability: start and end segments compared, fraction of the tracking window"),
      PositiveParam("stability_oscillation_pct", 1.0,
                    "stability: oscillation amplitude that counts, % of f_d"),
      IntegerParam("stability_min_cycles", 3, 1, 1000,
                   "stability: full cycles in the end segment that make an oscillation"),
      NumberParam("stability_growth_ratio", 2.0, 1.0, 1e6,
                  "stability: end/start oscillation amplitude beyond which it grows (unstable)"),
      IntegerParam("stability_contact_losses", 2, 1, 1000000,
                   "stability: contact losses while tracking that make a run unstable"),
  };
}

ParamTable OutputsTable() {
  return {
      BoolParam("frames", false, "write rendered PNG frames (also: forcebench run --frames)"),
      NumberParam("frames_per_s", 20.0, 0.01, 1000.0,
                  "frames per second of simulated time; at most one per control tick"),
      IntegerParam("frames_width_px", 640, 16, 8192,
                   "frame width; at most the model's off-screen buffer (visual/global offwidth)"),
      IntegerParam("frames_height_px", 480, 16, 8192,
                   "frame height; at most the model's off-screen buffer (visual/global offheight)"),
      StringParam("frames_camera", "side",
                  "a camera of the model by name; every model has side (workpiece and tool) and "
                  "contact (close-up); free is MuJoCo's default view"),
      BoolParam("frames_overlay", true, "print time, true and desired force, controller and σ"),
      BoolParam("frames_contact_forces", true, "draw MuJoCo's contact points and force arrows"),
      BoolParam("video", false,
                "frames, then video.mp4 assembled by ffmpeg when it is installed (also: forcebench "
                "run --video)"),
  };
}

const std::map<std::string, ParamTable>& PlantTables() {
  static const std::map<std::string, ParamTable> kTables = {
      {"slider",
       {
           ChoiceParam("model", {"slider.xml"}, "slider.xml", "MJCF file in models/"),
           NumberParam("tool_mass_kg", 1.0, 0.01, 100.0,
                       "mass m of the moving tool (slide, sensor, roller)"),
           NumberParam("estimated_mass_kg", 0.8, 0.01, 100.0,
                       "mass m'' the servo believes (model mismatch, paper §IV-A)"),
           NonNegativeParam("viscous_friction_N_s_per_m", 1.0, "c_v of eq. 48"),
           NonNegativeParam("coulomb_friction_N", 3.0, "F_c of eq. 48"),
           NumberParam("servo_frequency_Hz", 40.0, 0.1, 1000.0,
                       "natural frequency of the PD position servo (high gain)"),
           NumberParam("servo_damping_ratio", 1.0, 0.01, 10.0, "damping ratio of the servo"),
       }},
      // The 2-DOF planar arm (src/plant/arm_plant.h explains the servo and the friction map).
      {"arm",
       {
           ChoiceParam("model", {"arm.xml"}, "arm.xml",
                       "MJCF file in models/ (the arm; the workpiece is pasted in at load)"),
           NumberParam("link1_mass_kg", 3.0, 0.01, 100.0, "mass of link 1 with its motor"),
           NumberParam("link2_mass_kg", 2.0, 0.01, 100.0, "mass of link 2 with its motor"),
           NumberParam("tool_mass_kg", 1.0, 0.01, 100.0,
                       "mass of the tool: flange, sensor and roller (as the slider's tool)"),
           NumberParam("link1_estimated_mass_kg", 2.4, 0.01, 100.0,
                       "link 1 mass the servo's gains and gravity compensation believe"),
           NumberParam("link2_estimated_mass_kg", 1.6, 0.01, 100.0,
                       "link 2 mass the servo believes (model mismatch, paper §IV-A)"),
           NumberParam("tool_estimated_mass_kg", 0.8, 0.01, 100.0,
                       "tool mass the servo believes (the slider's m'' = 0.8 m)"),
           NonNegativeParam("viscous_friction_N_s_per_m", 1.0,
                            "c_v of eq. 48 at the tool; joint i gets c_v r_i^2, r_i its "
                            "distance to the contact point at the start of the path"),
           NonNegativeParam("coulomb_friction_N", 3.0,
                            "F_c of eq. 48 at the tool; joint i gets F_c r_i [N m]"),
           NumberParam("servo_frequency_Hz", 40.0, 0.1, 1000.0,
                       "natural frequency of each joint's PD servo on its estimated inertia"),
           NumberParam("servo_damping_ratio", 1.0, 0.01, 10.0, "damping ratio of the servos"),
           ChoiceParam("servo_gains", {"per_joint", "inertia_matrix"}, "per_joint",
                       "per_joint: K_ii = M''_ii ω² (decentralised drives); inertia_matrix: "
                       "K = ω² M'' (the slider's servo in every direction)"),
           NumberParam("elbow_margin_rad", 0.2, 0.0, 1.5,
                       "least angle between the elbow and its stretched or folded singularity"),
           NumberParam("max_tool_tilt_rad", 0.35, 0.0, 1.5,
                       "largest tilt of the tool from the vertical (it follows the links)"),
           NonNegativeParam("reach_margin_m", 0.05,
                            "band above and below the expected command heights that must be "
                            "reachable along the whole path (checked when the plant is built)"),
       }},
  };
  return kTables;
}

const std::map<std::string, ParamTable>& WorkpieceTables() {
  static const std::map<std::string, ParamTable> kTables = {
      {"spring_plate",
       {
           NumberParam("stiffness_N_per_m", 4000.0, 1.0, 1e7, "mean k_e of eq. 47"),
           NonNegativeParam("stiffness_amplitude_N_per_m", 200.0,
                            "amplitude of the k_e variation (eq. 47)"),
           NonNegativeParam("stiffness_frequency_rad_per_s", M_PI / 2.0,
                            "angular frequency of the k_e variation (eq. 47: π/2)"),
           NumberParam(
               "plate_mass_kg", 0.05, 1e-3, 100.0,
               "mass of the plate on its spring (light: the paper's environment is a pure spring)"),
           NonNegativeParam("plate_damping_N_s_per_m", 5.0, "damping of the plate's mount"),
           ChoiceParam("profile", {"plane", "slope", "sine"}, "plane",
                       "surface under the path: flat, rising linearly, or sinusoidal"),
           NumberParam("slope_grade", 0.1, -1.0, 1.0, "rise of the slope per metre of path"),
           NumberParam("sine_amplitude_m", 0.003, 0.0, 0.1, "amplitude of the sine profile"),
           NumberParam("sine_wavelength_m", 0.1, 1e-3, 100.0, "wavelength of the sine profile"),
           NumberParam("profile_segment_m", 0.001, 1e-4, 0.1,
                       "arm: length of the flat boxes the sine plate is built of (chord error "
                       "A (2π/λ)² s² / 8)"),
           NumberParam("plate_overhang_m", 0.05, 0.0, 1.0,
                       "arm: how far the plate reaches beyond both ends of the path"),
           NumberParam("contact_timeconst_s", 0.002, 1e-5, 1.0,
                       "MuJoCo solref time constant of the roller-plate contact; >= 2 timestep_s"),
           NumberParam("contact_impedance", 0.99, 0.5, 0.9999,
                       "MuJoCo solimp d of the roller-plate contact (stiffer towards 1)"),
       }},
      // The steel tape of paper §V; declared next to its model in src/plant/tape_params.h.
      {"tape", TapeParamTable()},
  };
  return kTables;
}

}  // namespace fb
