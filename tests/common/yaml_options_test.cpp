#include "common/yaml_options.h"

#include <array>
#include <utility>

#include <gtest/gtest.h>

namespace navbench {
namespace {

struct Inner {
  double gain = 1.0;
  template <class V> void visit(V& v) { v("gain", gain, "a gain (1)", 0.0, 10.0); }
};
struct Outer {
  int count = 3;
  std::string label = "x";
  Vec3 where = Vec3::Zero();
  Inner inner;
  template <class V> void visit(V& v) {
    v("count", count, "how many", 0, 100);
    v("label", label, "a label");
    v("where", where, "a point (m)");
    v("inner", inner, "nested options");
  }
};

std::string error_of(const std::string& yaml) {
  Outer o;
  try {
    load_options(YAML::Load(yaml), "opts.yaml", "", o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(YamlOptions, LoadsValuesAndKeepsDefaults) {
  Outer o;
  load_options(YAML::Load("count: 7\nwhere: [1, 2, 3]\ninner: {gain: 2.5}\n"), "opts.yaml", "", o);
  EXPECT_EQ(o.count, 7);
  EXPECT_EQ(o.label, "x");
  EXPECT_EQ(o.where, Vec3(1, 2, 3));
  EXPECT_EQ(o.inner.gain, 2.5);
}

TEST(YamlOptions, UnknownKeyNamesFileLineAndKey) {
  const std::string e = error_of("count: 7\ninner:\n  gain: 2\n  gian: 3\n");
  EXPECT_NE(e.find("opts.yaml:4: field 'inner.gian': unknown key"), std::string::npos) << e;
}

TEST(YamlOptions, DuplicateKeyIsRejected) {
  EXPECT_NE(error_of("count: 1\nlabel: a\ncount: 2\n").find("opts.yaml:3: field 'count': key given twice"), std::string::npos)
      << error_of("count: 1\nlabel: a\ncount: 2\n");
}

TEST(YamlOptions, OutOfRangeAndWrongTypeAreRejected) {
  EXPECT_NE(error_of("count: 700\n").find("opts.yaml:1: field 'count': value 700 outside"), std::string::npos);
  EXPECT_NE(error_of("count: seven\n").find("wrong type"), std::string::npos);
  EXPECT_NE(error_of("where: [1, 2]\n").find("expected [x, y, z]"), std::string::npos);
}

// NaN passes every comparison, so a range check alone would let it through
TEST(YamlOptions, NonFiniteNumbersAreRejected) {
  EXPECT_NE(error_of("inner: {gain: .nan}").find("opts.yaml:1: field 'inner.gain': value nan is not a finite number"), std::string::npos)
      << error_of("inner: {gain: .nan}");
  EXPECT_NE(error_of("inner: {gain: .inf}").find("not a finite number"), std::string::npos);
  EXPECT_NE(error_of("where: [0, .nan, 1]").find("field 'where': component 1 is not a finite number"), std::string::npos);
}

// Named enums: read by name, an unknown name lists the known ones
enum class Colour { kRed, kBlue };
constexpr std::array<std::pair<const char*, Colour>, 2> enum_names(Colour) { return {{{"red", Colour::kRed}, {"blue", Colour::kBlue}}}; }
struct Paint {
  Colour colour = Colour::kRed;
  template <class V> void visit(V& v) { v("colour", colour, "the colour"); }
};

TEST(YamlOptions, NamedEnumsAreReadByName) {
  Paint p;
  load_options(YAML::Load("colour: blue"), "p.yaml", "", p);
  EXPECT_EQ(p.colour, Colour::kBlue);
  try {
    load_options(YAML::Load("colour: green"), "p.yaml", "", p);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("field 'colour': unknown value 'green' (known: red, blue)"), std::string::npos) << e.what();
  }
  EXPECT_NE(describe_options_markdown(Paint{}).find("the colour; one of: red, blue"), std::string::npos);
}

TEST(YamlOptions, DescribeListsEveryKey) {
  const std::string doc = describe_options(Outer{});
  EXPECT_NE(doc.find("count:  # how many"), std::string::npos);
  EXPECT_NE(doc.find("  gain:  # a gain (1)"), std::string::npos);
}

}  // namespace
}  // namespace navbench
