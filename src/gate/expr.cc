#include "gate/expr.h"

#include <cctype>
#include <cmath>
#include <cstdlib>

#include "core/text.h"

namespace fb::gate {
namespace {

class Parser {
 public:
  Parser(const std::string& text, const std::map<std::string, std::string>& metrics,
         const std::map<std::string, double>& constants)
      : s_(text), metrics_(metrics), constants_(constants) {}

  Relation ParseAll() {
    Relation r;
    r.sides.push_back(Sum());
    while (true) {
      Skip();
      std::string op;
      if (Peek('<') || Peek('>')) {
        op = s_[i_++];
        if (Peek('=')) op += s_[i_++];
      } else {
        break;
      }
      r.ops.push_back(op);
      r.sides.push_back(Sum());
    }
    Skip();
    if (i_ != s_.size()) throw ExprError(i_, "unexpected '" + s_.substr(i_, 1) + "'");
    if (r.ops.empty()) throw ExprError(i_, "expected a comparison (<, <=, >, >=)");
    return r;
  }

 private:
  void Skip() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool Peek(char c) {
    Skip();
    return i_ < s_.size() && s_[i_] == c;
  }
  void Expect(char c) {
    if (!Peek(c)) throw ExprError(i_, std::string("expected '") + c + "'");
    ++i_;
  }
  static ExprNode Binary(ExprNode::Op op, ExprNode a, ExprNode b) {
    ExprNode n;
    n.op = op;
    n.args.push_back(std::move(a));
    n.args.push_back(std::move(b));
    return n;
  }
  ExprNode Sum() {
    ExprNode n = Product();
    while (Peek('+') || Peek('-')) {
      const char c = s_[i_++];
      n = Binary(c == '+' ? ExprNode::kAdd : ExprNode::kSub, std::move(n), Product());
    }
    return n;
  }
  ExprNode Product() {
    ExprNode n = Unary();
    while (Peek('*') || Peek('/')) {
      const char c = s_[i_++];
      n = Binary(c == '*' ? ExprNode::kMul : ExprNode::kDiv, std::move(n), Unary());
    }
    return n;
  }
  ExprNode Unary() {
    Skip();
    if (i_ >= s_.size()) throw ExprError(i_, "unexpected end");
    const char c = s_[i_];
    if (c == '-') {
      ++i_;
      ExprNode n;
      n.op = ExprNode::kNeg;
      n.args.push_back(Unary());
      return n;
    }
    if (c == '(') {
      ++i_;
      ExprNode n = Sum();
      Expect(')');
      return n;
    }
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
      const char* begin = s_.c_str() + i_;
      char* end = nullptr;
      const double v = std::strtod(begin, &end);
      if (end == begin) throw ExprError(i_, "bad number");
      i_ += static_cast<size_t>(end - begin);
      ExprNode n;
      n.number = v;
      return n;
    }
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      const size_t at = i_;
      std::string id;
      while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_'))
        id += s_[i_++];
      if (Peek('[')) {
        const auto m = metrics_.find(id);
        if (m == metrics_.end())
          throw ExprError(at, "unknown metric \"" + id + "\" (not in the file's metrics)");
        ++i_;
        const size_t close = s_.find(']', i_);
        if (close == std::string::npos) throw ExprError(i_, "expected ']'");
        std::string run = s_.substr(i_, close - i_);
        while (!run.empty() && std::isspace(static_cast<unsigned char>(run.back()))) run.pop_back();
        while (!run.empty() && std::isspace(static_cast<unsigned char>(run.front())))
          run.erase(run.begin());
        if (run.empty()) throw ExprError(i_, "expected a run name inside [ ]");
        i_ = close + 1;
        ExprNode n;
        n.op = ExprNode::kMetric;
        n.run = run;
        n.pointer = m->second;
        return n;
      }
      if (Peek('(')) {
        ExprNode n;
        if (id == "abs")
          n.op = ExprNode::kAbs;
        else if (id == "min")
          n.op = ExprNode::kMin;
        else if (id == "max")
          n.op = ExprNode::kMax;
        else
          throw ExprError(at, "unknown function \"" + id + "\" (abs, min, max)");
        ++i_;
        n.args.push_back(Sum());
        while (Peek(',')) {
          ++i_;
          n.args.push_back(Sum());
        }
        Expect(')');
        if (n.op == ExprNode::kAbs && n.args.size() != 1)
          throw ExprError(at, "abs takes one argument");
        return n;
      }
      const auto k = constants_.find(id);
      if (k == constants_.end())
        throw ExprError(at, "unknown name \"" + id +
                                "\" (a constant of the file, or METRIC[RUN] for a metric)");
      ExprNode n;
      n.number = k->second;
      return n;
    }
    throw ExprError(i_, std::string("unexpected '") + c + "'");
  }

  const std::string& s_;
  const std::map<std::string, std::string>& metrics_;
  const std::map<std::string, double>& constants_;
  size_t i_ = 0;
};

struct Missing {
  std::string what;
};

double Eval(const ExprNode& n, const RunSet& runs) {
  switch (n.op) {
    case ExprNode::kNumber:
      return n.number;
    case ExprNode::kMetric: {
      const auto r = runs.find(n.run);
      if (r == runs.end()) throw Missing{"run " + n.run + " is not in the results"};
      const MetricValue v = Lookup(r->second, n.pointer);
      if (v.kind != MetricValue::kNumber)
        throw Missing{n.run + " " + n.pointer + " is " + ValueText(v)};
      return v.number;
    }
    case ExprNode::kNeg:
      return -Eval(n.args[0], runs);
    case ExprNode::kAdd:
      return Eval(n.args[0], runs) + Eval(n.args[1], runs);
    case ExprNode::kSub:
      return Eval(n.args[0], runs) - Eval(n.args[1], runs);
    case ExprNode::kMul:
      return Eval(n.args[0], runs) * Eval(n.args[1], runs);
    case ExprNode::kDiv:
      return Eval(n.args[0], runs) / Eval(n.args[1], runs);
    case ExprNode::kAbs:
      return std::fabs(Eval(n.args[0], runs));
    case ExprNode::kMin:
    case ExprNode::kMax: {
      double v = Eval(n.args[0], runs);
      for (size_t i = 1; i < n.args.size(); ++i) {
        const double x = Eval(n.args[i], runs);
        v = n.op == ExprNode::kMin ? std::min(v, x) : std::max(v, x);
      }
      return v;
    }
  }
  return NAN;
}

void Collect(const ExprNode& n, std::vector<std::pair<std::string, std::string>>& out) {
  if (n.op == ExprNode::kMetric) out.emplace_back(n.run, n.pointer);
  for (const ExprNode& a : n.args) Collect(a, out);
}

}  // namespace

Relation ParseRelation(const std::string& text, const std::map<std::string, std::string>& metrics,
                       const std::map<std::string, double>& constants) {
  return Parser(text, metrics, constants).ParseAll();
}

std::vector<std::pair<std::string, std::string>> References(const Relation& r) {
  std::vector<std::pair<std::string, std::string>> out;
  for (const ExprNode& s : r.sides) Collect(s, out);
  return out;
}

RelationResult Evaluate(const Relation& r, const RunSet& runs) {
  RelationResult res;
  try {
    for (const ExprNode& s : r.sides) res.values.push_back(Eval(s, runs));
  } catch (const Missing& m) {
    res.missing = m.what;
    res.values.clear();
    return res;
  }
  res.holds = true;
  for (size_t i = 0; i < r.ops.size(); ++i) {
    const double a = res.values[i], b = res.values[i + 1];
    const std::string& op = r.ops[i];
    const bool ok = op == "<" ? a < b : op == "<=" ? a <= b : op == ">" ? a > b : a >= b;
    res.holds = res.holds && ok;  // NaN compares false
  }
  return res;
}

std::string RelationValues(const Relation& r, const RelationResult& res) {
  if (!res.missing.empty()) return res.missing;
  std::string out;
  for (size_t i = 0; i < res.values.size(); ++i) {
    if (i > 0) out += " " + r.ops[i - 1] + " ";
    out += NumberText(res.values[i], 4);
  }
  return out;
}

}  // namespace fb::gate
