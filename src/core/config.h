// One declaration per parameter. A config struct names each of its fields once, in Visit():
//
//   struct SensorParams {
//     double bias_N = 0.0;  // the in-class initialiser is the default
//     template <class V> void Visit(V& v) {
//       v(bias_N, Number("bias_N", -1e3, 1e3, "constant offset added to the force"));
//     }
//   };
//
// The spec names the JSON key (carrying its unit: docs/design/conventions.md), the bounds and
// the description.
// Loading, validation, the resolved echo, `forcebench list`, the scenario reference and the
// typed struct all come from that one line (TableOf, FromValues below): a misspelt field is a
// compile error, and the JSON key exists nowhere else.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/params.h"

namespace fb {

// A choice field stored as an enum: the names in the order of the spec's choices.
template <class E>
struct EnumChoice {
  ParamSpec spec;
  std::vector<std::pair<std::string, E>> values;
};
template <class E>
EnumChoice<E> ChoiceOf(std::string name, std::vector<std::pair<std::string, E>> values,
                       std::string desc) {
  std::vector<std::string> names;
  for (const auto& [n, e] : values) names.push_back(n);
  return EnumChoice<E>{Choice(std::move(name), std::move(names), std::move(desc)),
                       std::move(values)};
}
template <class E>
const std::string& EnumName(const EnumChoice<E>& c, E e) {
  for (const auto& [n, v] : c.values)
    if (v == e) return n;
  throw std::logic_error(c.spec.name + ": a value with no name");
}

namespace config_internal {

// Collects the declaration: each spec with the field's current value as its default.
struct TableCollector {
  ParamTable table;
  void Add(ParamSpec s) { table.push_back(std::move(s)); }
  void operator()(const double& f, ParamSpec s) {
    s.default_value = f;
    Add(std::move(s));
  }
  void operator()(const int& f, ParamSpec s) {
    s.default_value = f;
    Add(std::move(s));
  }
  void operator()(const bool& f, ParamSpec s) {
    s.default_value = f ? 1.0 : 0.0;
    Add(std::move(s));
  }
  void operator()(const std::string& f, ParamSpec s) {
    s.default_choice = f;
    Add(std::move(s));
  }
  template <class E>
  void operator()(const E& f, const EnumChoice<E>& c) {
    ParamSpec s = c.spec;
    s.default_choice = EnumName(c, f);
    Add(std::move(s));
  }
};

// Fills the fields from validated values (every key of the table present).
struct Binder {
  const ParamValues& v;
  void operator()(double& f, const ParamSpec& s) { f = v.Num(s.name); }
  void operator()(int& f, const ParamSpec& s) { f = v.Int(s.name); }
  void operator()(bool& f, const ParamSpec& s) { f = v.Bool(s.name); }
  void operator()(std::string& f, const ParamSpec& s) { f = v.Choice(s.name); }
  template <class E>
  void operator()(E& f, const EnumChoice<E>& c) {
    const std::string& name = v.Choice(c.spec.name);
    for (const auto& [n, e] : c.values)
      if (n == name) {
        f = e;
        return;
      }
    throw std::logic_error(c.spec.name + ": \"" + name + "\" was not validated");
  }
};

}  // namespace config_internal

// The parameter table of T, defaults from a default-constructed T.
template <class T>
ParamTable TableOf() {
  T t;
  config_internal::TableCollector c;
  t.Visit(c);
  return c.table;
}

// T filled from values validated against TableOf<T>().
template <class T>
T FromValues(const ParamValues& values) {
  T t;
  config_internal::Binder b{values};
  t.Visit(b);
  return t;
}

}  // namespace fb
