// One source, six plugins forcebench must refuse with a clear error, and one whose controller
// aborts in Update() (check_plugin.sh).
#include <cstdlib>
#include <stdexcept>

#include "control/pi.h"
#include "control/plugin.h"

namespace {

[[maybe_unused]] void PiAgain(std::vector<fb::ControllerEntry>& rows) {
  rows.push_back(
      fb::ControllerRow<fb::PiController, fb::PiParams>("pi", "a second pi", nullptr, nullptr));
}
[[maybe_unused]] void Throws(std::vector<fb::ControllerEntry>&) {
  throw std::runtime_error("cannot open the calibration file");
}
[[maybe_unused]] void NoRows(std::vector<fb::ControllerEntry>&) {}

// A controller that passes construction and Reset() and aborts on its first Update().
class Aborts final : public fb::Controller {
 public:
  Aborts(const fb::PiParams&, double) {}
  void Reset() override {}
  fb::ControlOutput Update(const fb::ControlInput&) noexcept override { std::abort(); }
  const std::vector<std::string>& TelemetryNames() const override { return names_; }
  const double* Telemetry() const override { return &value_; }

 private:
  std::vector<std::string> names_{"e_m"};
  double value_ = 0.0;
};
[[maybe_unused]] void AbortsRow(std::vector<fb::ControllerEntry>& rows) {
  rows.push_back(
      fb::ControllerRow<Aborts, fb::PiParams>("aborts", "aborts in Update()", nullptr, nullptr));
}

}  // namespace

#if defined(BAD_NOT_A_PLUGIN)
extern "C" int some_other_library() { return 1; }
#elif defined(BAD_WRONG_ABI)
FB_PLUGIN_EXPORT int forcebench_plugin_abi_version() { return fb::kPluginAbiVersion + 1; }
#elif defined(BAD_WRONG_TAG)
FB_PLUGIN_EXPORT int forcebench_plugin_abi_version() { return fb::kPluginAbiVersion; }
FB_PLUGIN_EXPORT const char* forcebench_plugin_build_tag() { return "forcebench 0.0.0, other"; }
#elif defined(BAD_DUPLICATE_NAME)
FORCEBENCH_PLUGIN(PiAgain)
#elif defined(BAD_THROWS)
FORCEBENCH_PLUGIN(Throws)
#elif defined(BAD_NO_ROWS)
FORCEBENCH_PLUGIN(NoRows)
#elif defined(BAD_ABORTS)
FORCEBENCH_PLUGIN(AbortsRow)
#endif
