#include "common/yaml_options.h"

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

TEST(YamlOptions, DescribeListsEveryKey) {
  const std::string doc = describe_options(Outer{});
  EXPECT_NE(doc.find("count:  # how many"), std::string::npos);
  EXPECT_NE(doc.find("  gain:  # a gain (1)"), std::string::npos);
}

}  // namespace
}  // namespace navbench
