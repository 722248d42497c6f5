// The relations of a claims file: arithmetic over metrics of runs, compared in a chain.
//
//   relation := sum (op sum)+        op: <  <=  >  >=
//   sum      := product (('+' | '-') product)*
//   product  := unary (('*' | '/') unary)*
//   unary    := '-' unary | number | '(' sum ')' | abs(sum) | min(sum, sum…) | max(sum, sum…)
//             | METRIC '[' RUN ']'   a metric alias of the file, of the run named inside [ ]
//             | CONSTANT             a constant of the file
//
// e.g. "overshoot[sim-slider-plane-hi] < overshoot[sim-slider-plane-ahi-0.01]" or
// "abs(rmse[a] - rmse[b]) <= 0.1 * rmse[b]".
#pragma once

#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "gate/results.h"

namespace fb::gate {

struct ExprNode {
  enum Op { kNumber, kMetric, kNeg, kAdd, kSub, kMul, kDiv, kAbs, kMin, kMax } op = kNumber;
  double number = 0.0;
  std::string run, pointer;  // kMetric
  std::vector<ExprNode> args;
};

struct Relation {
  std::vector<ExprNode> sides;
  std::vector<std::string> ops;  // sides.size() - 1 of them
};

// A syntax error or an unknown name, at a 0-based character position of the text.
class ExprError : public std::runtime_error {
 public:
  ExprError(size_t pos, const std::string& what) : std::runtime_error(what), pos(pos) {}
  size_t pos;
};

Relation ParseRelation(const std::string& text, const std::map<std::string, std::string>& metrics,
                       const std::map<std::string, double>& constants);

// The runs and pointers a relation reads.
std::vector<std::pair<std::string, std::string>> References(const Relation& r);

struct RelationResult {
  bool holds = false;
  std::vector<double> values;  // one per side
  std::string missing;         // non-empty when a run or metric could not be read
};
RelationResult Evaluate(const Relation& r, const RunSet& runs);

// "0.32 < 20.85 < 57.48"
std::string RelationValues(const Relation& r, const RelationResult& res);

}  // namespace fb::gate
