// The controller interface. Controllers know nothing of MuJoCo: plain structs in, plain structs
// out, so every control law can be tested against an analytic plant.
//
// Frames: world frame, x along the workpiece (position-controlled), z up (force-controlled).
// The tool presses downwards (-z); forces are magnitudes of the normal contact force.
#pragma once

#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <variant>
#include <vector>

namespace fb {

struct ControlInput {
  double t_s = 0.0;    // t_k = k*T [s]
  double f_e_N = 0.0;  // measured normal contact force, >= 0 [N]
  double f_d_N = 0.0;  // desired normal contact force, > 0 [N]
  double x_d_m = 0.0;  // reference position along the path, world x [m]
  double z_d_m = 0.0;  // reference position along the normal, world z [m]
};

enum class ControlStatus : std::uint8_t {
  kOk = 0,
  kInputNotFinite = 1,  // an input was NaN/inf: the previous command is held
  kStateNotFinite = 2,  // the internal state went non-finite: the previous command is held
};

struct ControlOutput {
  double x_c_m = 0.0;  // commanded tool position, world x [m]
  double z_c_m = 0.0;  // commanded tool position, world z [m]
  ControlStatus status = ControlStatus::kOk;
};

// The policy for an input that is NaN or infinite: Update returns its last output again (before
// its first output, the reference where that is finite, else 0), flagged kInputNotFinite.
// Returns true and sets *held when an input is not finite; false (and *held untouched) when all
// are finite.
inline bool HoldOnNonFiniteInput(const ControlInput& in, const ControlOutput& last, bool first,
                                 ControlOutput* held) noexcept {
  if (std::isfinite(in.t_s) && std::isfinite(in.f_e_N) && std::isfinite(in.f_d_N) &&
      std::isfinite(in.x_d_m) && std::isfinite(in.z_d_m))
    return false;
  *held = last;
  if (first) {
    held->x_c_m = std::isfinite(in.x_d_m) ? in.x_d_m : 0.0;
    held->z_c_m = std::isfinite(in.z_d_m) ? in.z_d_m : 0.0;
  }
  held->status = ControlStatus::kInputNotFinite;
  return true;
}

// Values a controller reports in metrics.json beside its parameters (numbers or flags), e.g.
// the σ used and the bound it is judged against.
using DerivedValues = std::map<std::string, std::variant<double, bool>>;

// Lifecycle: construct from validated parameters -> Reset() -> Update() once per tick.
// Update() allocates nothing and never throws.
class Controller {
 public:
  virtual ~Controller() = default;

  // Reassigns all mutable state; Reset() followed by the same inputs gives the same outputs.
  virtual void Reset() = 0;

  virtual ControlOutput Update(const ControlInput& in) noexcept = 0;

  // Names of the telemetry scalars with units (e.g. "sigma", "rho_m_per_s"), fixed at
  // construction; Telemetry() points at as many values, valid after each Update().
  virtual const std::vector<std::string>& TelemetryNames() const = 0;
  virtual const double* Telemetry() const = 0;
};

}  // namespace fb
