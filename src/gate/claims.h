// Claims files: the paper's claims as data (docs/reference/claims.md) — relations between metrics
// of runs (gate/expr.h), each with an id, the section it comes from and its statement in words. A
// claim may be marked expected-to-fail with the reason: it is then evaluated and reported
// (xfail, or XPASS when it holds after all) but never fails the check.
//
// { "schema_version": 1, "kind": "forcebench-claims", "suite": "paper-sim",
//   "description": "…",
//   "metrics":   {"overshoot": "/force_true/contact/overshoot_pct", …},   alias -> pointer
//   "constants": {"sigma_max": 0.05},
//   "claims": [ {"id": "overshoot-grows-${s}", "section": "paper §IV-B, claim 1",
//                "text": "…", "foreach": {"s": ["plane", "slope", "sine"]},
//                "relation": "overshoot[sim-slider-${s}-hi] < overshoot[sim-slider-${s}-ahi-0.01]",
//                "expected_to_fail": "why (optional)"}, … ] }
//
// foreach expands a claim once per combination of its variables (in name order, the last
// varying fastest), replacing ${name} in id, text, relation and the reason.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "gate/expr.h"
#include "gate/results.h"
#include "gate/verdict.h"

namespace fb::gate {

struct Claim {
  std::string id, section, text, relation_text;
  Relation relation;
  bool expected_to_fail = false;
  std::string reason;  // why it is expected to fail
  std::string where;   // JSON pointer of the claim in its file
};

struct Claims {
  std::string source, suite, description;
  std::vector<Claim> claims;  // expanded
};

// Parses a claims document (foreach variables combine in name order). Throws InputError "<source>:
// <pointer>: …" for anything unknown, missing, mistyped, an unknown ${name}, a duplicate id, a
// metric under /timing or /context, or a relation that does not parse ("position N: …").
Claims ParseClaims(const nlohmann::json& doc, const std::string& source);

std::vector<ClaimRow> EvaluateClaims(const Claims& c, const RunSet& runs);

}  // namespace fb::gate
