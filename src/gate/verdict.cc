#include "gate/verdict.h"

namespace fb::gate {

const char* VerdictName(Verdict v) {
  switch (v) {
    case Verdict::kPass:
      return "pass";
    case Verdict::kImproved:
      return "improved";
    case Verdict::kFail:
      return "FAIL";
    case Verdict::kNew:
      return "new";
    case Verdict::kExpectedFail:
      return "xfail";
    case Verdict::kUnexpectedPass:
      return "XPASS";
    case Verdict::kInputChanged:
      return "input-changed";
  }
  return "?";
}

bool CheckReport::Fails(Verdict v) const {
  return v == Verdict::kFail || (strict && v == Verdict::kNew) ||
         (!allow_input_change && v == Verdict::kInputChanged);
}

Counts CheckReport::Count() const {
  Counts c;
  auto add = [&](Verdict v) {
    if (v == Verdict::kInputChanged) ++c.input_changed;
    if (Fails(v)) {
      ++c.failed;
      if (v == Verdict::kNew) ++c.fresh;
      return;
    }
    switch (v) {
      case Verdict::kPass:
        ++c.passed;
        break;
      case Verdict::kImproved:
        ++c.passed;
        ++c.improved;
        break;
      case Verdict::kUnexpectedPass:
        ++c.passed;
        ++c.unexpected_passes;
        break;
      case Verdict::kNew:
        ++c.fresh;
        break;
      case Verdict::kExpectedFail:
        ++c.expected_failures;
        break;
      case Verdict::kInputChanged:  // allowed
        ++c.passed;
        break;
      case Verdict::kFail:
        break;
    }
  };
  for (const BaselineRow& r : baseline) add(r.verdict);
  for (const ClaimRow& r : claims) add(r.verdict);
  return c;
}

}  // namespace fb::gate
