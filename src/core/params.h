// Parameter declarations: one row per parameter (name with unit, default, bounds, description).
// Loading, validation, `forcebench list` and the resolved scenario echo all read these rows,
// so a parameter is declared exactly once.
#pragma once

#include <limits>
#include <map>
#include <string>
#include <vector>

namespace fb {

enum class ParamKind { kNumber, kInteger, kBool, kChoice, kString };

struct ParamSpec {
  std::string name;  // JSON key; carries its unit (SPEC §2), e.g. "b_d_N_s_per_m"
  ParamKind kind = ParamKind::kNumber;
  double default_value = 0.0;  // numbers, integers; bools as 0/1
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;
  bool max_exclusive = false;
  std::vector<std::string> choices;  // kChoice only
  std::string default_choice;        // kChoice and kString
  std::string description;

  // "[0, 1]", "(0, inf)", "one of: a, b"
  std::string RangeText() const;
  bool InRange(double v) const;
};

// Builders that keep declaration tables short and readable.
ParamSpec NumberParam(std::string name, double def, double min, double max, std::string desc);
ParamSpec PositiveParam(std::string name, double def, std::string desc);     // (0, inf)
ParamSpec NonNegativeParam(std::string name, double def, std::string desc);  // [0, inf)
ParamSpec IntegerParam(std::string name, double def, double min, double max, std::string desc);
ParamSpec BoolParam(std::string name, bool def, std::string desc);
ParamSpec ChoiceParam(std::string name, std::vector<std::string> choices, std::string def,
                      std::string desc);
// Free text (a non-empty name checked later against something only known at run time, e.g.
// a camera of the model).
ParamSpec StringParam(std::string name, std::string def, std::string desc);

using ParamTable = std::vector<ParamSpec>;

const ParamSpec* FindParam(const ParamTable& table, const std::string& name);

// Validated values of one table. Reading a name the table does not declare is a programming
// error (std::logic_error), caught by the first test that touches it.
class ParamValues {
 public:
  double Num(const std::string& name) const;
  int Int(const std::string& name) const { return static_cast<int>(Num(name)); }
  bool Bool(const std::string& name) const { return Num(name) != 0.0; }
  // The value of a choice or string parameter.
  const std::string& Choice(const std::string& name) const;

  void SetNum(const std::string& name, double v) { numbers_[name] = v; }
  void SetChoice(const std::string& name, std::string v) { choices_[name] = std::move(v); }
  bool Has(const std::string& name) const {
    return numbers_.count(name) != 0 || choices_.count(name) != 0;
  }

  // Every value filled from the table's defaults.
  static ParamValues Defaults(const ParamTable& table);

 private:
  std::map<std::string, double> numbers_;
  std::map<std::string, std::string> choices_;
};

}  // namespace fb
