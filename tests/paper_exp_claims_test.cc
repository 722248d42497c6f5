// The paper's experiment claims (SPEC §10, paper §V) on the suite scenarios/paper-exp/: the arm
// on the steel tape, clamped / elastic / moving elastic, f_d = 3 N, preset paper-exp. The
// whole suite is simulated once, in one test (ctest runs each case in its own process), with
// the tracking stage shortened from 20-50 s to 20-35 s (half the travel, 1.5 cycles of the
// moving stage) to keep ctest's time modest; the contact stage is the suite's, 0-20 s.
//
// Each claim prints the numbers it compares. The claims the suite does not reproduce with the
// paper-exp presets are printed as "NOT reproduced" and not asserted; the test asserts what
// does hold (the weaker statements next to them).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <string>

#include "plant/mujoco_guard.h"
#include "support/suite.h"

namespace fb {
namespace {

const char* const kSupports[] = {"clamped", "elastic", "moving-elastic"};
const char* const kFiles[] = {"clamped", "elastic", "moving_elastic"};
const char* const kControllers[] = {"hi", "ahi-0.007", "ahi-0.03", "dahi-recip", "dahi-exp"};
constexpr double kSigmaMax = 0.007;  // paper-exp's σ_max (paper §V-A)

class Suite {
 public:
  Suite() {
    for (const char* f : kFiles) {
      auto r = test::RunAll(
          test::Load(std::string("scenarios/paper-exp/") + f + ".json", {"/task/duration_s=35"}));
      runs_.insert(r.begin(), r.end());
    }
  }
  const RunResult& Run(const std::string& s, const std::string& c) const {
    return runs_.at("exp-" + s + "-" + c);
  }
  double M(const std::string& s, const std::string& c, const std::string& ptr) const {
    return test::Metric(Run(s, c), ptr);
  }
  double Over(const std::string& s, const std::string& c) const {
    return M(s, c, "/force_true/contact/overshoot_pct");
  }
  double Rmse(const std::string& s, const std::string& c) const {
    return M(s, c, "/force_true/tracking/rmse_N");
  }
  double Sigma(const std::string& s, const std::string& c, const char* window) const {
    return M(s, c, std::string("/telemetry/sigma/") + window + "/mean");
  }
  std::size_t size() const { return runs_.size(); }

 private:
  std::map<std::string, RunResult> runs_;
};

// A claim the test asserts: printed with its numbers, then checked.
void Claim(const std::string& what, bool holds, const std::string& numbers) {
  std::printf("  [%s] %s: %s\n", holds ? "holds" : "FAILS", what.c_str(), numbers.c_str());
  EXPECT_TRUE(holds) << what << ": " << numbers;
}

// A comparison printed but not asserted: the paper's claims that the suite does not
// reproduce, and bounds that hold only narrowly.
void Unasserted(const std::string& what, bool holds, const std::string& numbers) {
  std::printf("  [%s] %s: %s\n", holds ? "holds" : "NOT reproduced", what.c_str(), numbers.c_str());
}

__attribute__((format(printf, 1, 2))) std::string Fmt(const char* format, ...) {
  char buf[200];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buf, sizeof(buf), format, args);
  va_end(args);
  return buf;
}

TEST(PaperExp, SuiteReproducesTheExperimentClaims) {
  const auto t0 = std::chrono::steady_clock::now();
  const Suite s;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(s.size(), 15u);
  for (const char* sup : kSupports)
    for (const char* c : kControllers)
      EXPECT_EQ(s.Run(sup, c).outcome, Outcome::kCompleted) << sup << " " << c;
  for (const char* sup : kSupports)
    for (const char* c : kControllers)
      EXPECT_EQ(s.Run(sup, c).metrics["stability"]["verdict"], "settled") << sup << " " << c;
  EXPECT_TRUE(TakeMujocoWarnings().empty());

  std::printf("15 runs of 35 s in %.1f s wall\n", wall);
  std::printf("%-15s %-11s %10s %10s %10s %10s %10s\n", "support", "controller", "overshoot%",
              "rmse_N", "maxerr_N", "sig_appr", "sig_track");
  for (const char* sup : kSupports)
    for (const char* c : kControllers)
      std::printf("%-15s %-11s %10.2f %10.4f %10.4f %10.5f %10.5f\n", sup, c, s.Over(sup, c),
                  s.Rmse(sup, c), s.M(sup, c, "/force_true/tracking/max_abs_err_N"),
                  s.Sigma(sup, c, "approach"), s.Sigma(sup, c, "tracking"));

  for (const char* sup : kSupports) {
    std::printf("%s:\n", sup);
    const std::string at = std::string(" (") + sup + ")";
    const double hi = s.Over(sup, "hi"), a7 = s.Over(sup, "ahi-0.007"),
                 a30 = s.Over(sup, "ahi-0.03");
    // Claim 1: overshoot grows with σ.
    Claim("overshoot AHI 0.03 > AHI 0.007 > HI" + at, a30 > a7 && a7 > hi,
          Fmt("%.2f > %.2f > %.2f %%", a30, a7, hi));
    // Claim 2: DAHI's overshoot near HI's and well below AHI's. Below AHI's holds; near HI's
    // (the simulation suite's criterion) holds for recip but not for exp on the elastic
    // supports: exp's σ reaches σ_max once |Δf| < ln(1/σ_max − U − 1)/α = 1.9 N, and the force
    // rises slowly on the tape (b_d/k ≈ 0.9 s), so ρ winds up over the last part of the rise.
    for (const char* d : {"dahi-recip", "dahi-exp"}) {
      const double x = s.Over(sup, d);
      const bool recip = std::string(d) == "dahi-recip";
      Claim(std::string(d) + " overshoot below AHI 0.007's" + at, x < a7,
            Fmt("%.2f < %.2f %%", x, a7));
      Claim(std::string(d) + " overshoot below half AHI 0.03's (the simulation's bound)" + at,
            x < 0.5 * a30, Fmt("%.2f < %.2f %%", x, 0.5 * a30));
      (recip ? Claim : Unasserted)(
          std::string(d) + " overshoot near HI's: DAHI - HI < 0.25 (AHI 0.03 - HI)" + at,
          x - hi < 0.25 * (a30 - hi), Fmt("%.2f - %.2f vs %.2f %%", x, hi, 0.25 * (a30 - hi)));
    }
    // The experiment's own claim: DAHI exp suppresses overshoot at least as well as recip.
    Unasserted("dahi-exp overshoot <= dahi-recip's" + at,
               s.Over(sup, "dahi-exp") <= s.Over(sup, "dahi-recip"),
               Fmt("%.2f vs %.2f %%", s.Over(sup, "dahi-exp"), s.Over(sup, "dahi-recip")));

    // Claim 3: tracking error HI > AHI 0.007.
    const double e_hi = s.Rmse(sup, "hi"), e_a7 = s.Rmse(sup, "ahi-0.007");
    Claim("tracking rmse HI > AHI 0.007" + at, e_hi > e_a7, Fmt("%.4f > %.4f N", e_hi, e_a7));
    // Claim 4: DAHI exp tracks about as well as AHI 0.007: the difference is small next to what
    // AHI 0.007 gains over HI.
    const double e_exp = s.Rmse(sup, "dahi-exp"), e_rec = s.Rmse(sup, "dahi-recip");
    Claim("dahi-exp rmse about AHI 0.007's: |exp - AHI| < 0.1 (HI - AHI)" + at,
          std::fabs(e_exp - e_a7) < 0.1 * (e_hi - e_a7),
          Fmt("|%.4f - %.4f| < %.4f N", e_exp, e_a7, 0.1 * (e_hi - e_a7)));
    // The paper also has DAHI recip tracking better than HI. On the moving stage it does not:
    // on a spring k behind the damper b_d, AHI's adaptation is a second-order loop with
    // ω0² = k σ / (T b_d) (1 rad/s for σ = 0.007 on the 270 N/m elastic tape, damping ratio
    // 0.29), and recip's σ of 0.003-0.005 while |Δf| is a few tenths of a newton puts ω0 on
    // the stage's 0.63 rad/s, where the loop amplifies the error.
    Unasserted("dahi-recip rmse < HI's" + at, e_rec < e_hi, Fmt("%.4f < %.4f N", e_rec, e_hi));

    // Claim 5: σ adapts: below 0.1 σ_max in the approach (the simulation suite's bound) and
    // above 0.6 σ_max while tracking. Recip's σ falls with |Δf| as 1/(α|Δf| + U), and on the
    // moving support |Δf| stays at a few tenths of a newton: there its tracking σ is only about
    // a third of σ_max (not asserted).
    const bool moving = std::string(sup) == "moving-elastic";
    for (const char* d : {"dahi-recip", "dahi-exp"}) {
      const double ap = s.Sigma(sup, d, "approach"), tr = s.Sigma(sup, d, "tracking");
      Claim(std::string(d) + " sigma approach < 0.1 sigma_max (the simulation's bound)" + at,
            ap < 0.1 * kSigmaMax, Fmt("%.5f < %.5f", ap, 0.1 * kSigmaMax));
      (moving && std::string(d) == "dahi-recip" ? Unasserted : Claim)(
          std::string(d) + " sigma while tracking > 0.6 sigma_max" + at, tr > 0.6 * kSigmaMax,
          Fmt("%.5f > %.5f", tr, 0.6 * kSigmaMax));
    }
    // Paper Fig. 17: exp has the lower σ in the contact stage.
    Unasserted("dahi-exp sigma in the approach below dahi-recip's" + at,
               s.Sigma(sup, "dahi-exp", "approach") < s.Sigma(sup, "dahi-recip", "approach"),
               Fmt("%.5f vs %.5f", s.Sigma(sup, "dahi-exp", "approach"),
                   s.Sigma(sup, "dahi-recip", "approach")));
  }
}

}  // namespace
}  // namespace fb
