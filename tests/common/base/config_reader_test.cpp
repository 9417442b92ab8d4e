#include "common/base/config_reader.hpp"
#include "support/input_error.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/base/errors.hpp"

namespace snakebot {
namespace {

using ::testing::HasSubstr;

using testing::input_error_of;

TEST(ConfigReader, ReadsTypedValuesAndFillsDefaults) {
  const toml::table t = parse_toml_text("a = 1.5\nb = 3\n[gp]\nname = \"gt\"\n", "x.toml");
  TableReader r(t, "x.toml");
  EXPECT_DOUBLE_EQ(r.real("a", 0, 0, 10), 1.5);
  EXPECT_EQ(r.integer("b", 0, 0, 10), 3);
  EXPECT_DOUBLE_EQ(r.real("missing", 2.5, 0, 10), 2.5);
  TableReader gp = r.sub("gp");
  EXPECT_EQ(gp.string("name", ""), "gt");
  gp.finish();
  r.finish();
  EXPECT_EQ(r.effective().at_path("gp.name").value<std::string>(), "gt");
  EXPECT_EQ(r.effective().at_path("missing").value<double>(), 2.5);
}

TEST(ConfigReader, OutOfRangeNamesFileLineAndKey) {
  const toml::table t = parse_toml_text("\n\nrate = 7.0\n", "cfg.toml");
  TableReader r(t, "cfg.toml");
  const std::string e = input_error_of([&] { r.real("rate", 0, 0, 1); });
  EXPECT_THAT(e, HasSubstr("cfg.toml:3"));
  EXPECT_THAT(e, HasSubstr("\"rate\""));
  EXPECT_THAT(e, HasSubstr("out of range"));
}

TEST(ConfigReader, WrongTypeIsAnError) {
  const toml::table t = parse_toml_text("n = \"ten\"\n", "cfg.toml");
  TableReader r(t, "cfg.toml");
  EXPECT_THAT(input_error_of([&] { r.integer("n", 0, 0, 100); }), HasSubstr("must be an integer"));
}

TEST(ConfigReader, UnknownKeysAreReportedWithTheirLine) {
  const toml::table t = parse_toml_text("[gp]\nsize = 3\ntypo = 1\n", "cfg.toml");
  TableReader r(t, "cfg.toml");
  TableReader gp = r.sub("gp");
  gp.integer("size", 0, 0, 10);
  const std::string e = input_error_of([&] { gp.finish(); });
  EXPECT_THAT(e, HasSubstr("cfg.toml:3"));
  EXPECT_THAT(e, HasSubstr("gp.typo"));
}

TEST(ConfigReader, SyntaxErrorNamesTheLine) {
  const std::string e = input_error_of([] { parse_toml_text("a = 1\nb = = 2\n", "bad.toml"); });
  EXPECT_THAT(e, HasSubstr("bad.toml:2"));
}

TEST(ConfigReader, ChoiceAcceptsOnlyItsNames) {
  enum class Mode { Plain, Corridor };
  const toml::table t = parse_toml_text("scene = \"tunnel\"\n", "c.toml");
  TableReader r(t, "c.toml");
  const std::string e = input_error_of([&] {
    r.choice("scene", Mode::Plain, {{"plain", Mode::Plain}, {"corridor", Mode::Corridor}});
  });
  EXPECT_THAT(e, HasSubstr("must be one of plain, corridor"));
}

TEST(ConfigReader, OverridesSetNestedValues) {
  toml::table t = parse_toml_text("[gp]\nsize = 3\n", "c.toml");
  apply_override(t, "gp.size=5");
  apply_override(t, "run.approach=gt");
  apply_override(t, "run.rate = 0.25");
  EXPECT_EQ(t.at_path("gp.size").value<std::int64_t>(), 5);
  EXPECT_EQ(t.at_path("run.approach").value<std::string>(), "gt");
  EXPECT_EQ(t.at_path("run.rate").value<double>(), 0.25);
  EXPECT_THROW(apply_override(t, "novalue"), InputError);
}

TEST(ConfigReader, OverrideKeysAreTomlKeysWithQuotedParts) {
  toml::table t;
  // A part holding a dot is quoted, as in TOML: the experiment's [set] table takes such keys.
  apply_override(t, R"(set."gp.population_size"=50)");
  apply_override(t, R"( set . 'run.approach' = gt)");
  const toml::table* set = t["set"].as_table();
  ASSERT_NE(set, nullptr);
  EXPECT_EQ((*set)["gp.population_size"].value<std::int64_t>(), 50);
  EXPECT_EQ((*set)["run.approach"].value<std::string>(), "gt");
  EXPECT_THAT(input_error_of([&] { apply_override(t, "gp..size=1"); }),
              ::testing::StartsWith("--set gp..size=1: malformed key"));
  EXPECT_THAT(input_error_of([&] { apply_override(t, R"(set."gp=1)"); }),
              ::testing::StartsWith("--set set.\"gp=1: malformed key"));
  apply_override(t, "a=1");
  EXPECT_THAT(input_error_of([&] { apply_override(t, "a.b=2"); }),
              HasSubstr("--set a.b=2: \"a\" is not a table"));
}

TEST(ConfigReader, ErrorsInOverridesNameTheOverride) {
  toml::table t = parse_toml_text("[gp]\nsize = 3\n", "c.toml");
  apply_override(t, "gp.bogus=1");
  apply_override(t, "gp.rate=7");
  TableReader r(t, "c.toml");
  TableReader gp = r.sub("gp");
  gp.integer("size", 0, 0, 10);
  EXPECT_THAT(input_error_of([&] { gp.real("rate", 0, 0, 1); }),
              ::testing::StartsWith("--set gp.rate=7: key \"gp.rate\" = 7 is out of range"));
  gp.real("rate", 0, 0, 10);
  EXPECT_EQ(input_error_of([&] { gp.finish(); }),
            "--set gp.bogus=1: unknown key \"gp.bogus\" (the keys here are size, rate)");
}

// A root with the tables of a small run config, each asked for its keys, as read_run_config does.
void read_tables(TableReader& root) {
  TableReader physics = root.sub("physics");
  physics.real("gravity_m_s2", 9.81, 0, 100);
  physics.finish();
  TableReader gp = root.sub("gp");
  gp.integer("population_size", 200, 2, 1000);
  gp.finish();
}

TEST(ConfigReader, AnUnknownTableFromASetNamesTheSetAndTheKeyMeant) {
  toml::table t = parse_toml_text("[gp]\npopulation_size = 10\n", "base.toml");
  apply_override(t, "phys.gravity_m_s2=1");
  TableReader root(t, "base.toml");
  read_tables(root);
  // Blamed on the --set, not on base.toml; "phys" begins only "physics".
  EXPECT_EQ(input_error_of([&] { root.finish(); }),
            "--set phys.gravity_m_s2=1: unknown table \"phys\"; did you mean "
            "\"physics.gravity_m_s2\"?");
}

TEST(ConfigReader, UnknownTablesGetSuggestionsByCaseSpellingAndKey) {
  const auto error = [](const std::string& text, const std::string& set) {
    toml::table t = parse_toml_text(text, "base.toml");
    if (!set.empty()) apply_override(t, set);
    TableReader root(t, "base.toml");
    read_tables(root);
    return input_error_of([&] { root.finish(); });
  };
  EXPECT_EQ(error("", "GP.population_size=20"),
            "--set GP.population_size=20: unknown table \"GP\"; did you mean "
            "\"gp.population_size\"?");
  // A table whose name is far from every table's, holding a key that one of them has.
  EXPECT_EQ(error("", "world.gravity_m_s2=3"),
            "--set world.gravity_m_s2=3: unknown table \"world\"; did you mean "
            "\"physics.gravity_m_s2\"?");
  // In the file: the table's line, and the table to write when it holds several keys.
  EXPECT_EQ(error("[physcs]\na = 1\nb = 2\n", ""),
            "base.toml:1: unknown table \"physcs\"; did you mean [physics]?");
  EXPECT_EQ(error("[zzz]\na = 1\n", ""),
            "base.toml:1: unknown table \"zzz\" (the keys here are physics, gp)");
}

TEST(ConfigReader, ARuleBetweenKeysSaysEachValueItsOriginAndTheFix) {
  toml::table t = parse_toml_text("[gp]\nelitism = 2\n", "base.toml");
  apply_override(t, "gp.population_size=2");
  TableReader root(t, "base.toml");
  TableReader gp = root.sub("gp");
  gp.integer("population_size", 200, 2, 1000);
  gp.integer("elitism", 4, 0, 1000);
  gp.real("rate", 0.5, 0, 1);
  EXPECT_EQ(gp.origin("population_size"), ValueOrigin::Override);
  EXPECT_EQ(gp.origin("elitism"), ValueOrigin::File);
  EXPECT_EQ(gp.origin("rate"), ValueOrigin::Default);
  EXPECT_EQ(gp.fix_by_setting("rate", "0.25"), "add --set gp.rate=0.25");
  EXPECT_EQ(gp.fix_by_setting("population_size", "3"), "give --set gp.population_size=3 instead");
  EXPECT_EQ(gp.fix_by_setting("elitism", "1"),
            "set gp.elitism = 1 (base.toml:2) or add --set gp.elitism=1");
  // Located at the --set (the most recent word), every value with where it came from.
  EXPECT_EQ(input_error_of([&] {
              gp.fail_keys({"elitism", "population_size", "rate"}, "gp.elitism must be below it",
                           "lower it");
            }),
            "--set gp.population_size=2: gp.elitism must be below it: gp.elitism = 2 "
            "(base.toml:2), gp.population_size = 2 (--set), gp.rate = 0.5 (default); lower it");
  // Without a --set: at the file's value.
  EXPECT_THAT(input_error_of([&] {
                gp.fail_keys({"rate", "elitism"}, "w", "f");
              }),
              ::testing::StartsWith("base.toml:2: w: gp.rate = 0.5 (default)"));
}

TEST(FormatToml, FloatsAreShortestAndEverythingReadsBackExactly) {
  toml::table t;
  t.insert("name", "a \"quoted\" word");
  t.insert("count", std::int64_t{3});
  t.insert("flag", true);
  toml::table sub;
  sub.insert("ratio", 0.55);
  sub.insert("whole", 2.0);
  sub.insert("tiny", 1e-300);
  sub.insert("third", 1.0 / 3.0);
  toml::table deeper;
  deeper.insert("step", 0.04);
  sub.insert("deeper", deeper);
  t.insert("gp", sub);
  const std::string text = format_toml(t);
  EXPECT_THAT(text, ::testing::HasSubstr("ratio = 0.55\n"));
  EXPECT_THAT(text, ::testing::HasSubstr("whole = 2.0\n"));
  EXPECT_THAT(text, ::testing::HasSubstr("[gp.deeper]\nstep = 0.04\n"));
  const toml::table back = parse_toml_text(text, "formatted");
  EXPECT_EQ(back, t) << text;
  EXPECT_TRUE(back["gp"]["whole"].is_floating_point());
}

// A 20 MB value, key or override gives a message of a readable length, still naming the key.
TEST(ConfigReader, HugeValuesAreCutInMessages) {
  const std::string huge(20'000'000, 'x');
  const toml::table t =
      parse_toml_text("[run]\napproach = \"" + huge + "\"\n" + huge + " = 1\n", "c.toml");
  TableReader r(t, "c.toml");
  TableReader run = r.sub("run");
  const std::string choice = input_error_of([&] {
    run.choice("approach", 0, {{"gt", 0}, {"canonical", 1}});
  });
  EXPECT_THAT(choice, HasSubstr("c.toml:2: key \"run.approach\" must be one of gt, canonical"));
  EXPECT_THAT(choice, HasSubstr("... (20000000 characters)"));
  EXPECT_LT(choice.size(), 300u);
  const std::string unknown = input_error_of([&] { run.finish(); });
  EXPECT_THAT(unknown, HasSubstr("c.toml:3: unknown key \"run.xxx"));
  EXPECT_LT(unknown.size(), 400u);
  toml::table o;
  const std::string key = input_error_of([&] { apply_override(o, "a..b=" + huge); });
  EXPECT_THAT(key, HasSubstr("--set a..b=xxx"));
  EXPECT_LT(key.size(), 500u);
  apply_override(o, "n=" + huge);
  TableReader from_set(o, "c.toml");
  const std::string value = input_error_of([&] { from_set.integer("n", 0, 0, 1); });
  EXPECT_THAT(value, HasSubstr("... (20000002 characters): key \"n\" must be an integer"));
  EXPECT_LT(value.size(), 300u);
  const std::string syntax = input_error_of([&] { parse_toml_text("v = " + huge, "c.toml"); });
  EXPECT_THAT(syntax, HasSubstr("c.toml:1:"));
  EXPECT_LT(syntax.size(), 300u);
}

// A folder or a device is not a config file, though toml++ would read either as an empty one.
TEST(ConfigReader, OnlyARegularFileIsAConfigFile) {
  const std::string dir = ::testing::TempDir();
  EXPECT_THAT(input_error_of([&] { parse_toml_file(dir); }), HasSubstr("not a regular file"));
  EXPECT_THAT(input_error_of([&] { parse_toml_file("/dev/null"); }),
              HasSubstr("/dev/null: not a regular file"));
  EXPECT_THAT(input_error_of([&] { parse_toml_file(dir + "/no-such-config.toml"); }),
              HasSubstr("no-such-config.toml: cannot open:"));
}

}  // namespace
}  // namespace snakebot
