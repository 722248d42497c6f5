// One declaration per parameter (core/config.h): the table, the defaults and the typed struct
// all come from a struct's Visit(), and every registered section obeys the conventions.
#include "core/config.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "runner/schema.h"
#include "scenario/preset_file.h"

namespace fb {
namespace {

enum class Colour { kRed, kGreen };

struct Example {
  double length_m = 0.25;
  int count = 3;
  bool enabled = true;
  std::string mode = "b";
  Colour colour = Colour::kGreen;

  template <class V>
  void Visit(V& v) {
    v(length_m, Positive("length_m", "a length"));
    v(count, Integer("count", 1, 10, "a count"));
    v(enabled, Flag("enabled", "a flag"));
    v(mode, Choice("mode", {"a", "b"}, "a mode"));
    v(colour,
      ChoiceOf<Colour>("colour", {{"red", Colour::kRed}, {"green", Colour::kGreen}}, "a colour"));
  }
};

TEST(Config, TableTakesItsDefaultsFromTheFieldInitialisers) {
  const ParamTable t = TableOf<Example>();
  ASSERT_EQ(t.size(), 5u);
  EXPECT_EQ(t[0].name, "length_m");
  EXPECT_EQ(t[0].default_value, 0.25);
  EXPECT_EQ(t[0].RangeText(), "(0, inf)");
  EXPECT_EQ(t[1].kind, ParamKind::kInteger);
  EXPECT_EQ(t[1].default_value, 3.0);
  EXPECT_EQ(t[2].kind, ParamKind::kBool);
  EXPECT_EQ(t[2].default_value, 1.0);
  EXPECT_EQ(t[3].default_choice, "b");
  EXPECT_EQ(t[4].default_choice, "green");
  EXPECT_EQ(t[4].RangeText(), "one of: red, green");
}

TEST(Config, ValuesBindToTheTypedStruct) {
  ParamValues v = ParamValues::Defaults(TableOf<Example>());
  v.SetNum("length_m", 0.5);
  v.SetNum("count", 7);
  v.SetNum("enabled", 0);
  v.SetChoice("mode", "a");
  v.SetChoice("colour", "red");
  const Example e = FromValues<Example>(v);
  EXPECT_EQ(e.length_m, 0.5);
  EXPECT_EQ(e.count, 7);
  EXPECT_FALSE(e.enabled);
  EXPECT_EQ(e.mode, "a");
  EXPECT_EQ(e.colour, Colour::kRed);
}

// Every section the shipped schema registers: keys unique within the section, every key
// described, every default inside its own range, and the defaults bind.
TEST(Config, EveryRegisteredSectionIsWellDeclared) {
  const ScenarioSchema& s = DefaultSchema();
  std::vector<const SectionType*> all = {&s.physics, &s.control, &s.task,
                                         &s.sensor,  &s.metrics, &s.outputs};
  for (const auto* list : {&s.plants, &s.workpieces, &s.controllers})
    for (const SectionType& t : *list) all.push_back(&t);
  EXPECT_EQ(all.size(), 6u + 2u + 2u + 3u);
  for (const SectionType* t : all) {
    std::set<std::string> keys;
    for (const ParamSpec& p : t->table) {
      EXPECT_TRUE(keys.insert(p.name).second) << t->name << ": " << p.name << " twice";
      EXPECT_FALSE(p.description.empty()) << t->name << ": " << p.name;
      if (p.kind == ParamKind::kChoice) {
        EXPECT_NE(std::find(p.choices.begin(), p.choices.end(), p.default_choice), p.choices.end())
            << t->name << ": " << p.name;
      } else if (p.kind != ParamKind::kString) {
        EXPECT_TRUE(p.InRange(p.default_value)) << t->name << ": " << p.name;
      }
    }
    EXPECT_NO_THROW(t->bind(ParamValues::Defaults(t->table))) << t->name;
  }
}

// The shipped preset files name parameters their controller declares (a misspelt one would
// fail to load), and there are the eight of the two studies and the two tuned on the tape.
TEST(Config, PresetsNameDeclaredParameters) {
  const ScenarioSchema& s = DefaultSchema();
  const PresetListing l = ListPresets(s.controllers);
  ASSERT_EQ(l.presets.size(), 10u);
  for (const Preset& p : l.presets) {
    const SectionType* c = FindType(s.controllers, p.controller);
    ASSERT_NE(c, nullptr) << p.controller;
    for (const PresetValue& v : p.values)
      EXPECT_NE(FindParam(c->table, v.name), nullptr) << p.name << ": " << v.name;
  }
}

}  // namespace
}  // namespace fb
