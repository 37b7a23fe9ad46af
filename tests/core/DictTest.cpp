// Every kind of dictionary error names file, line, column, key path and, for a name, the
// valid choices; a good dictionary reads with its defaults.
#include "core/Dict.h"
#include "core/Error.h"

#include <gtest/gtest.h>

#include <functional>

using namespace tabletsim;

namespace {

const char* defaults = R"(format: 1
rpm: 50
medium:
  density: 993.3
collision:
  type: trt
  magicParameter: 0.1875
points: [1, 2, 3]
)";

// The message of the InputError `f` throws, or "" when it throws none.
std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

void readAll(const Dict& d) {
    d.number("rpm", Range::between(0, 1000));
    d.sub("medium").number("density", Range::positive());
    d.sub("collision").word("type", {"bgk", "trt", "regularized"});
    d.vector("points", 3);
    d.checkUnknown();
}

} // namespace

TEST(Dict, ReadsValuesOverDefaults) {
    const Dict d = Dict::parse("format: 1\nrpm: 75\n", "system/fluid.yaml", defaults, "etc/fluid.yaml");
    EXPECT_EQ(d.number("rpm"), 75);
    EXPECT_DOUBLE_EQ(d.sub("medium").number("density"), 993.3);
    EXPECT_EQ(d.sub("collision").word("type", {"bgk", "trt"}), "trt");
    EXPECT_EQ(d.vector("points", 3)[2], 3);
    EXPECT_NO_THROW(d.checkUnknown());
}

TEST(Dict, UnknownKeyNamesLineColumnPathAndValidKeys) {
    const Dict d =
        Dict::parse("format: 1\nrpm: 75\nmedium:\n  densty: 1000\n", "system/fluid.yaml", defaults, "etc/fluid.yaml");
    const std::string m = errorOf([&] { readAll(d); });
    EXPECT_NE(m.find("system/fluid.yaml:4:3"), std::string::npos) << m;
    EXPECT_NE(m.find("unknown key 'medium.densty'"), std::string::npos) << m;
    EXPECT_NE(m.find("valid keys here: density"), std::string::npos) << m;
}

TEST(Dict, UnknownTopLevelKeyListsValidKeys) {
    const Dict d = Dict::parse("format: 1\nrmp: 75\n", "system/fluid.yaml", defaults, "etc/fluid.yaml");
    const std::string m = errorOf([&] { readAll(d); });
    EXPECT_NE(m.find("system/fluid.yaml:2:1"), std::string::npos) << m;
    EXPECT_NE(m.find("'rmp'"), std::string::npos) << m;
    EXPECT_NE(m.find("collision, format, medium, points, rpm"), std::string::npos) << m;
}

TEST(Dict, WrongTypeNamesKeyAndExpectation) {
    const Dict d = Dict::parse("format: 1\nrpm: fifty\n", "f.yaml", defaults, "etc/fluid.yaml");
    const std::string m = errorOf([&] { d.number("rpm"); });
    EXPECT_NE(m.find("f.yaml:2:6"), std::string::npos) << m;
    EXPECT_NE(m.find("key 'rpm': expected a number, got 'fifty'"), std::string::npos) << m;
    const Dict l = Dict::parse("format: 1\npoints: 7\n", "f.yaml", defaults, "etc/fluid.yaml");
    EXPECT_NE(errorOf([&] { l.vector("points", 3); }).find("expected a list of numbers"), std::string::npos);
    const Dict s = Dict::parse("format: 1\nmedium: 3\n", "f.yaml", defaults, "etc/fluid.yaml");
    EXPECT_NE(errorOf([&] { s.sub("medium"); }).find("f.yaml:2:9: error: key 'medium': expected a dictionary"),
              std::string::npos);
    const Dict i = Dict::parse("format: 1\nn: 2.5\n", "f.yaml");
    EXPECT_NE(errorOf([&] { i.integer("n"); }).find("expected an integer, got '2.5'"), std::string::npos);
    const Dict b = Dict::parse("format: 1\nlubricated: maybe\n", "f.yaml");
    EXPECT_NE(errorOf([&] { b.flag("lubricated"); }).find("expected true or false"), std::string::npos);
}

TEST(Dict, OutOfRangeGivesTheRange) {
    const Dict d = Dict::parse("format: 1\nrpm: -5\n", "f.yaml", defaults, "etc/fluid.yaml");
    const std::string m = errorOf([&] { d.number("rpm", Range::between(0, 1000)); });
    EXPECT_NE(m.find("f.yaml:2:6"), std::string::npos) << m;
    EXPECT_NE(m.find("value -5 is out of range: expected [0, 1000]"), std::string::npos) << m;
    const Dict v = Dict::parse("format: 1\npoints: [1, -2, 3]\n", "f.yaml", defaults, "etc/fluid.yaml");
    const std::string mv = errorOf([&] { v.vector("points", 3, Range::positive()); });
    EXPECT_NE(mv.find("f.yaml:2:13"), std::string::npos) << mv;
    EXPECT_NE(mv.find("entry 2"), std::string::npos) << mv;
}

TEST(Dict, UnknownTypeNameListsChoices) {
    const Dict d =
        Dict::parse("format: 1\ncollision:\n  type: bgkk\n", "system/fluid.yaml", defaults, "etc/fluid.yaml");
    const std::string m = errorOf([&] { d.sub("collision").word("type", {"bgk", "trt", "regularized"}); });
    EXPECT_NE(m.find("system/fluid.yaml:3:9"), std::string::npos) << m;
    EXPECT_NE(m.find("key 'collision.type': unknown name 'bgkk'; valid choices: bgk, trt, regularized"),
              std::string::npos)
        << m;
}

TEST(Dict, KeysOfAnotherModelAreUnknown) {
    // magicParameter belongs to trt: given with bgk it is an error, not silently ignored.
    const Dict d = Dict::parse("format: 1\ncollision:\n  type: bgk\n  magicParameter: 0.25\n", "f.yaml", defaults,
                               "etc/fluid.yaml");
    const Dict c = d.sub("collision");
    c.word("type", {"bgk", "trt"});
    const std::string m = errorOf([&] { d.checkUnknown(); });
    EXPECT_NE(m.find("f.yaml:4:3: error: unknown key 'collision.magicParameter'"), std::string::npos) << m;
    EXPECT_NE(m.find("valid keys here: type"), std::string::npos) << m;
}

TEST(Dict, MissingKeyWithoutDefault) {
    const Dict d = Dict::parse("format: 1\n", "f.yaml");
    EXPECT_NE(errorOf([&] { d.number("rpm"); }).find("missing key 'rpm'"), std::string::npos);
}

TEST(Dict, FormatIsRequiredAndChecked) {
    EXPECT_NE(errorOf([] { Dict::parse("rpm: 5\n", "f.yaml"); }).find("missing key 'format'"), std::string::npos);
    EXPECT_NE(errorOf([] { Dict::parse("format: 2\n", "f.yaml"); }).find("f.yaml:1:9"), std::string::npos);
}

TEST(Dict, SyntaxErrorHasLineAndColumn) {
    const std::string m = errorOf([] { Dict::parse("format: 1\nmedium: {density: 3\n", "system/fluid.yaml"); });
    EXPECT_NE(m.find("system/fluid.yaml:"), std::string::npos) << m;
    EXPECT_NE(m.find("YAML syntax"), std::string::npos) << m;
}

TEST(Dict, DuplicateKeyIsAnError) {
    const Dict d = Dict::parse("format: 1\nrpm: 50\nrpm: 60\n", "f.yaml", defaults, "etc/fluid.yaml");
    d.number("rpm");
    const std::string m = errorOf([&] { d.checkUnknown(); });
    EXPECT_NE(m.find("f.yaml:3:1"), std::string::npos) << m;
    EXPECT_NE(m.find("appears twice"), std::string::npos) << m;
}

TEST(Dict, ListEntriesCarryTheirPath) {
    const Dict d = Dict::parse("format: 1\ntypes:\n  - {name: api, size: 3}\n  - {name: lac, sise: 4}\n", "dem.yaml");
    for (const Dict& t : d.list("types")) {
        t.text("name");
        if (t.userHas("size")) t.number("size");
    }
    const std::string m = errorOf([&] { d.checkUnknown(); });
    EXPECT_NE(m.find("dem.yaml:4:17: error: unknown key 'types[1].sise'"), std::string::npos) << m;
}
