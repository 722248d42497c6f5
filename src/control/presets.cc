// Named parameter sets for the paper's two studies. The paper gives m_d, b_d, k_d and the σ
// range but never α, β or a usable U; the reasoning for the values chosen is stated beside
// each row and in README.md.
#include "control/registry.h"

namespace fb {
namespace {

// U = (m_d + b_d T) / (b_d T), the paper's "for simplicity" choice (eq. 43), at T = 4 ms.
constexpr double kUSim = (1.0 + 200.0 * 0.004) / (200.0 * 0.004);  // 2.25
constexpr double kUExp = (1.0 + 450.0 * 0.004) / (450.0 * 0.004);  // 1.556

const char* const kSimBase = "paper §IV-A: m_d = 1, b_d = 200, k_d = 0";
const char* const kExpBase = "paper §V-A: m_d = 1, b_d = 450, k_d = 0";

const char* const kRecipWhy =
    "In recip mode σ peaks at 1/U at zero error, so U = 1/σ_max makes the law itself top out at "
    "the study's σ_max (the paper: U must be larger than (m+bT)/(bT) in practice, trading some "
    "tracking accuracy for stability). 1/x decays slowly, so α must be large for σ to be small "
    "at contact: α·f_d = 600 gives σ ≈ 1/(600 + U) while the whole desired force is missing. "
    "β·f_d = 0.9 s: β|Δf'| ≈ 18 on an impact transient (f_d in 0.05 s), ≈ 0.4 for sensor noise.";
const char* const kExpWhy =
    "U = (m_d + b_d T)/(b_d T) as in eq. 43, σ capped at σ_max. e^x stays near 1 for small x "
    "and grows fast beyond, so a small α separates the stages: α·f_d = 6 gives e^{α|Δf|} ≈ 400 "
    "(σ ≈ 0.0025) while the whole desired force is missing, and σ = σ_max while "
    "e^{α|Δf|} + e^{β|Δf'|} < 1/σ_max − U (|Δf| up to about 0.45 f_d at rest). "
    "β·f_d = 0.9 s: e^{β|Δf'|} ≈ 6.6e7 on an impact transient (f_d in 0.05 s), ≈ 1.5 for noise.";

// The experiment's σ_max is 7 times smaller and f_d 10 times smaller than the simulation's.
const char* const kExpScaling =
    "the same U rules as paper-sim; β·f_d = 0.9 s as in paper-sim; α keeps σ during the "
    "approach (|Δf| = f_d) the same fraction of σ_max as in paper-sim: recip (α f_d + U) σ_max = "
    "31 gives α = 1430/N (σ ≈ 0.03 σ_max), exp e^{α f_d} σ_max = 20 gives α = 2.65/N "
    "(σ ≈ 0.05 σ_max). Scaling α by 30 N / 3 N alone would leave σ at 19 % (recip) and 34 % "
    "(exp) of σ_max during the approach, and the integral term would wind up.";

}  // namespace

const std::vector<Preset>& PresetTable() {
  static const std::vector<Preset> kPresets = {
      {"paper-sim",
       "hi",
       "",
       {{"m_d_kg", 1.0}, {"b_d_N_s_per_m", 200.0}, {"k_d_N_per_m", 0.0}},
       kSimBase},
      {"paper-sim",
       "ahi",
       "",
       {{"m_d_kg", 1.0}, {"b_d_N_s_per_m", 200.0}, {"k_d_N_per_m", 0.0}, {"sigma", 0.01}},
       std::string(kSimBase) + "; σ = 0.01 (the paper also runs 0.05)"},
      {"paper-sim",
       "dahi",
       "recip",
       {{"m_d_kg", 1.0},
        {"b_d_N_s_per_m", 200.0},
        {"k_d_N_per_m", 0.0},
        {"alpha_per_N", 20.0},
        {"beta_s_per_N", 0.03},
        {"U", 20.0},
        {"sigma_max", 0.05}},
       std::string(kSimBase) + "; σ in [0, 0.05] as in §IV-A; " + kRecipWhy},
      {"paper-sim",
       "dahi",
       "exp",
       {{"m_d_kg", 1.0},
        {"b_d_N_s_per_m", 200.0},
        {"k_d_N_per_m", 0.0},
        {"alpha_per_N", 0.2},
        {"beta_s_per_N", 0.03},
        {"U", kUSim},
        {"sigma_max", 0.05}},
       std::string(kSimBase) + "; σ in [0, 0.05] as in §IV-A; " + kExpWhy},
      {"paper-exp",
       "hi",
       "",
       {{"m_d_kg", 1.0}, {"b_d_N_s_per_m", 450.0}, {"k_d_N_per_m", 0.0}},
       kExpBase},
      {"paper-exp",
       "ahi",
       "",
       {{"m_d_kg", 1.0}, {"b_d_N_s_per_m", 450.0}, {"k_d_N_per_m", 0.0}, {"sigma", 0.007}},
       std::string(kExpBase) + "; σ = σ_max of the experiment, 0.007"},
      {"paper-exp",
       "dahi",
       "recip",
       {{"m_d_kg", 1.0},
        {"b_d_N_s_per_m", 450.0},
        {"k_d_N_per_m", 0.0},
        {"alpha_per_N", 1430.0},
        {"beta_s_per_N", 0.3},
        {"U", 1.0 / 0.007},
        {"sigma_max", 0.007}},
       std::string(kExpBase) + "; σ_max = 0.007 as in §V-A; " + kExpScaling},
      {"paper-exp",
       "dahi",
       "exp",
       {{"m_d_kg", 1.0},
        {"b_d_N_s_per_m", 450.0},
        {"k_d_N_per_m", 0.0},
        {"alpha_per_N", 2.65},
        {"beta_s_per_N", 0.3},
        {"U", kUExp},
        {"sigma_max", 0.007}},
       std::string(kExpBase) + "; σ_max = 0.007 as in §V-A; " + kExpScaling},
  };
  return kPresets;
}

}  // namespace fb
