// Parameter specs: name with unit, default, bounds, description. Config structs declare them
// once, in Visit() (core/config.h); loading, validation, `forcebench list` and the resolved
// scenario echo read the tables collected from there.
#pragma once

#include <limits>
#include <map>
#include <string>
#include <vector>

namespace fb {

enum class ParamKind { kNumber, kInteger, kBool, kChoice, kString };

struct ParamSpec {
  std::string name;  // JSON key; carries its unit, e.g. "b_d_N_s_per_m"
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

// Spec builders for config structs (core/config.h): the default comes from the field.
ParamSpec Number(std::string name, double min, double max, std::string desc);
ParamSpec Positive(std::string name, std::string desc);     // (0, inf)
ParamSpec NonNegative(std::string name, std::string desc);  // [0, inf)
ParamSpec Integer(std::string name, double min, double max, std::string desc);
ParamSpec Flag(std::string name, std::string desc);
ParamSpec Choice(std::string name, std::vector<std::string> choices, std::string desc);
ParamSpec Text(std::string name, std::string desc);  // a free, non-empty name

using ParamTable = std::vector<ParamSpec>;

const ParamSpec* FindParam(const ParamTable& table, const std::string& name);

// Validated values of one table, as the loader reads them before binding them to their struct
// (FromValues in core/config.h). Reading a name the table does not declare is a programming
// error (std::logic_error).
class ParamValues {
 public:
  double Num(const std::string& name) const;
  int Int(const std::string& name) const { return static_cast<int>(Num(name)); }
  bool Bool(const std::string& name) const { return Num(name) != 0.0; }
  // The value of a choice or string parameter.
  const std::string& Choice(const std::string& name) const;

  void SetNum(const std::string& name, double v) { numbers_[name] = v; }
  void SetChoice(const std::string& name, std::string v) { choices_[name] = std::move(v); }

  // Every value filled from the table's defaults.
  static ParamValues Defaults(const ParamTable& table);

 private:
  std::map<std::string, double> numbers_;
  std::map<std::string, std::string> choices_;
};

}  // namespace fb
