#include "gate/claims.h"

#include <algorithm>
#include <map>
#include <set>

#include "core/errors.h"
#include "gate/json_read.h"

namespace fb::gate {
namespace {

using nlohmann::json;

constexpr const char* kClaimsKind = "forcebench-claims";

std::string String(const json& j, const std::string& key, bool required, const std::string& src,
                   const std::string& at) {
  if (!j.contains(key)) {
    if (required) throw InputErrorAt(src, at + "/" + key, "missing (a string)");
    return "";
  }
  if (!j[key].is_string() || (required && j[key].get<std::string>().empty()))
    throw InputErrorAt(src, at + "/" + key, "expected a non-empty string, got " + j[key].dump());
  return j[key].get<std::string>();
}

using Binding = std::vector<std::pair<std::string, std::string>>;

std::string Substitute(std::string s, const Binding& b, const std::string& src,
                       const std::string& at) {
  for (const auto& [name, value] : b) {
    const std::string key = "${" + name + "}";
    for (size_t p = s.find(key); p != std::string::npos; p = s.find(key, p + value.size()))
      s.replace(p, key.size(), value);
  }
  const size_t left = s.find("${");
  if (left != std::string::npos) {
    const size_t end = s.find('}', left);
    throw InputErrorAt(
        src, at,
        "unknown variable " +
            s.substr(left, end == std::string::npos ? std::string::npos : end - left + 1) +
            " (not in foreach)");
  }
  return s;
}

std::vector<Binding> Expand(const json& foreach, const std::string& src, const std::string& at) {
  std::vector<Binding> out{Binding{}};
  if (!foreach.is_object() || foreach.empty())
    throw InputErrorAt(src, at, "expected {name: [values…]}");
  for (const auto& [name, values] : foreach.items()) {
    if (!values.is_array() || values.empty())
      throw InputErrorAt(src, at + "/" + name, "expected a non-empty list of strings");
    std::vector<Binding> next;
    for (const Binding& b : out)
      for (size_t i = 0; i < values.size(); ++i) {
        if (!values[i].is_string())
          throw InputErrorAt(src, at + "/" + name + "/" + std::to_string(i), "expected a string");
        Binding nb = b;
        nb.emplace_back(name, values[i].get<std::string>());
        next.push_back(nb);
      }
    out = next;
  }
  return out;
}

}  // namespace

Claims ParseClaims(const json& doc, const std::string& src) {
  if (!doc.is_object()) throw InputError(src + ": a claims file is a JSON object");
  OnlyKeys(doc,
           {"schema_version", "kind", "suite", "description", "metrics", "constants", "claims"},
           src, "");
  if (!doc.contains("schema_version") || doc["schema_version"] != 1)
    throw InputErrorAt(src, "/schema_version", "expected claims schema_version 1");
  if (!doc.contains("kind") || doc["kind"] != kClaimsKind)
    throw InputErrorAt(src, "/kind", std::string("expected \"") + kClaimsKind + "\"");
  Claims c;
  c.source = src;
  c.suite = String(doc, "suite", true, src, "");
  c.description = String(doc, "description", false, src, "");

  std::map<std::string, std::string> metrics;
  if (!doc.contains("metrics") || !doc["metrics"].is_object())
    throw InputErrorAt(src, "/metrics", "expected {alias: \"/json/pointer\"}");
  for (const auto& [alias, ptr] : doc["metrics"].items()) {
    if (!ptr.is_string()) throw InputErrorAt(src, "/metrics/" + alias, "expected a JSON pointer");
    CheckGatedPointer(ptr.get<std::string>(), src, "/metrics/" + alias);
    metrics[alias] = ptr.get<std::string>();
  }
  std::map<std::string, double> constants;
  if (doc.contains("constants")) {
    if (!doc["constants"].is_object())
      throw InputErrorAt(src, "/constants", "expected {name: number}");
    for (const auto& [name, v] : doc["constants"].items()) {
      if (!v.is_number()) throw InputErrorAt(src, "/constants/" + name, "expected a number");
      if (metrics.count(name))
        throw InputErrorAt(src, "/constants/" + name, "is also a metric alias");
      constants[name] = v.get<double>();
    }
  }

  if (!doc.contains("claims") || !doc["claims"].is_array() || doc["claims"].empty())
    throw InputErrorAt(src, "/claims", "expected a non-empty list of claims");
  std::set<std::string> ids;
  for (size_t i = 0; i < doc["claims"].size(); ++i) {
    const json& j = doc["claims"][i];
    const std::string at = "/claims/" + std::to_string(i);
    if (!j.is_object()) throw InputErrorAt(src, at, "expected an object");
    OnlyKeys(j, {"id", "section", "text", "relation", "foreach", "expected_to_fail"}, src, at);
    const std::string id = String(j, "id", true, src, at);
    const std::string section = String(j, "section", true, src, at);
    const std::string text = String(j, "text", true, src, at);
    const std::string rel = String(j, "relation", true, src, at);
    const std::string reason = String(j, "expected_to_fail", false, src, at);
    if (j.contains("expected_to_fail") && reason.empty())
      throw InputErrorAt(src, at + "/expected_to_fail", "expected the reason (a non-empty string)");
    const std::vector<Binding> bindings = j.contains("foreach")
                                              ? Expand(j["foreach"], src, at + "/foreach")
                                              : std::vector<Binding>{{}};
    for (const Binding& b : bindings) {
      Claim cl;
      cl.where = at;
      cl.id = Substitute(id, b, src, at + "/id");
      cl.section = section;
      cl.text = Substitute(text, b, src, at + "/text");
      cl.relation_text = Substitute(rel, b, src, at + "/relation");
      cl.expected_to_fail = j.contains("expected_to_fail");
      cl.reason = Substitute(reason, b, src, at + "/expected_to_fail");
      try {
        cl.relation = ParseRelation(cl.relation_text, metrics, constants);
      } catch (const ExprError& e) {
        throw InputErrorAt(src, at + "/relation",
                           "\"" + cl.relation_text + "\": position " + std::to_string(e.pos + 1) +
                               ": " + e.what());
      }
      if (!ids.insert(cl.id).second)
        throw InputErrorAt(src, at + "/id", "duplicate claim id \"" + cl.id + "\"");
      c.claims.push_back(cl);
    }
  }
  return c;
}

std::vector<ClaimRow> EvaluateClaims(const Claims& c, const RunSet& runs) {
  std::vector<ClaimRow> rows;
  for (const Claim& cl : c.claims) {
    ClaimRow r;
    r.source = c.source;
    r.id = cl.id;
    r.section = cl.section;
    r.text = cl.text;
    r.expr = cl.relation_text;
    for (const auto& [run, pointer] : References(cl.relation))
      if (std::find(r.runs.begin(), r.runs.end(), run) == r.runs.end()) r.runs.push_back(run);
    const RelationResult res = Evaluate(cl.relation, runs);
    r.values = RelationValues(cl.relation, res);
    if (cl.expected_to_fail) {
      r.verdict = res.holds ? Verdict::kUnexpectedPass : Verdict::kExpectedFail;
      r.note = res.holds ? "marked expected-to-fail but holds: " + cl.reason
                         : "expected to fail: " + cl.reason;
    } else {
      r.verdict = res.holds ? Verdict::kPass : Verdict::kFail;
      if (!res.missing.empty()) r.note = "cannot evaluate: " + res.missing;
    }
    rows.push_back(r);
  }
  return rows;
}

}  // namespace fb::gate
