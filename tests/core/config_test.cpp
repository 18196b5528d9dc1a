#include "core/config/config.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/support/shared_data.hpp"

namespace mvp {
namespace {

std::string messageOf(const std::function<void()>& action) {
  try {
    action();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Config, ReadsRequiredAndOptionalValues) {
  Config config = Config::fromString("a: 3\nb: {c: 2.5, d: [1, 2, 3]}\n", "test.yaml");
  const ConfigNode root = config.root();
  EXPECT_EQ(root.get<int>("a"), 3);
  EXPECT_EQ(root.get<int>("missing", 7), 7);
  const ConfigNode b = root.child("b");
  EXPECT_DOUBLE_EQ(b.get<double>("c"), 2.5);
  EXPECT_EQ(b.get<std::vector<int>>("d").size(), 3u);
  EXPECT_NO_THROW(config.rejectUnusedKeys());
}

TEST(Config, MissingRequiredKeyNamesTheKeyPath) {
  Config config = Config::fromString("b: {c: 1}\n", "test.yaml");
  const std::string message = messageOf([&] { config.root().child("b").get<double>("speed"); });
  EXPECT_NE(message.find("test.yaml"), std::string::npos) << message;
  EXPECT_NE(message.find("b.speed"), std::string::npos) << message;
  EXPECT_NE(message.find("missing"), std::string::npos) << message;
}

TEST(Config, WrongTypeNamesKeyAndValue) {
  Config config = Config::fromString("n: abc\nflag: maybe\nlist: 3\n", "test.yaml");
  EXPECT_NE(messageOf([&] { config.root().get<int>("n"); }).find("key n: expected an integer, got 'abc'"),
            std::string::npos);
  EXPECT_NE(messageOf([&] { config.root().get<bool>("flag"); }).find("expected a boolean"), std::string::npos);
  EXPECT_NE(messageOf([&] { config.root().get<std::vector<double>>("list"); }).find("key list"), std::string::npos);
}

TEST(Config, RangeIsChecked) {
  Config config = Config::fromString("x: 12\n", "test.yaml");
  const std::string message = messageOf([&] { config.root().getInRange<int>("x", 0, 10); });
  EXPECT_NE(message.find("out of range [0, 10]"), std::string::npos) << message;
}

TEST(Config, UnknownKeysAreRejectedAtEveryLevel) {
  {
    Config config = Config::fromString("a: 1\ntypo: 2\n", "top.yaml");
    config.root().get<int>("a");
    const std::string message = messageOf([&] { config.rejectUnusedKeys(); });
    EXPECT_NE(message.find("top.yaml, key typo: unknown key"), std::string::npos) << message;
  }
  {
    Config config = Config::fromString("modules:\n  - name: m\n    params: {x: 1, y: 2}\n", "nested.yaml");
    for (const ConfigNode& m : config.root().list("modules")) {
      m.get<std::string>("name");
      m.child("params").get<int>("x");
    }
    const std::string message = messageOf([&] { config.rejectUnusedKeys(); });
    EXPECT_NE(message.find("key modules[m].params.y: unknown key"), std::string::npos) << message;
  }
}

TEST(Config, OverridesSetNestedAndListValues) {
  Config config = Config::fromString("pipeline: {threads: 0}\nmodules:\n  - name: dr\n    params: {g: 9.8}\n", "o.yaml");
  config.applyOverride("pipeline.threads=2");
  config.applyOverride("modules.dr.params.g=9.81");
  config.applyOverride("modules.0.params.extra=[1, 2]");
  const ConfigNode root = config.root();
  EXPECT_EQ(root.child("pipeline").get<int>("threads"), 2);
  const ConfigNode params = root.list("modules")[0].child("params");
  EXPECT_DOUBLE_EQ(params.get<double>("g"), 9.81);
  EXPECT_EQ(params.get<std::vector<int>>("extra").size(), 2u);
  EXPECT_NE(messageOf([&] { config.applyOverride("modules.nope.params.g=1"); }).find("nope"), std::string::npos);
  EXPECT_NE(messageOf([&] { config.applyOverride("no_equals_sign"); }).find("key.path=value"), std::string::npos);
}

TEST(Config, BaseFileIsMergedUnderTheOverlay) {
  const std::string dir = test::scratchDir();
  std::filesystem::create_directories(dir + "/ablations");
  std::ofstream(dir + "/full.yaml") << "pipeline: {threads: 0}\nmodules:\n"
                                       "  - {name: a, type: t1, params: {x: 1, y: 2}}\n"
                                       "  - {name: b, type: t2}\n";
  std::ofstream(dir + "/ablations/no_b.yaml") << "base: ../full.yaml\nmodules:\n"
                                                 "  - {name: b, enabled: false}\n"
                                                 "  - {name: a, params: {y: 5}}\n";
  Config config = Config::load(dir + "/ablations/no_b.yaml");
  const std::vector<ConfigNode> modules = config.root().list("modules");
  ASSERT_EQ(modules.size(), 2u);
  EXPECT_EQ(modules[0].get<std::string>("type"), "t1");
  EXPECT_EQ(modules[0].child("params").get<int>("x"), 1);
  EXPECT_EQ(modules[0].child("params").get<int>("y"), 5);
  EXPECT_FALSE(modules[1].get<bool>("enabled"));
  EXPECT_EQ(modules[1].get<std::string>("type"), "t2");
}

TEST(Config, MissingBaseAndBadYamlAreErrors) {
  const std::string dir = test::scratchDir();
  std::ofstream(dir + "/a.yaml") << "base: nowhere.yaml\n";
  EXPECT_NE(messageOf([&] { Config::load(dir + "/a.yaml"); }).find("base file not found"), std::string::npos);
  std::ofstream(dir + "/b.yaml") << "a: [1, 2\nb: 3\n";
  const std::string message = messageOf([&] { Config::load(dir + "/b.yaml"); });
  EXPECT_NE(message.find("b.yaml, line"), std::string::npos) << message;
  EXPECT_NE(messageOf([&] { Config::load(dir + "/absent.yaml"); }).find("cannot open"), std::string::npos);
}

TEST(Config, DumpRoundTrips) {
  Config config = Config::fromString("a: 1\nb: {c: [1, 2]}\n", "d.yaml");
  Config again = Config::fromString(config.dump(), "dump");
  EXPECT_EQ(again.root().child("b").get<std::vector<int>>("c")[1], 2);
}

}  // namespace
}  // namespace mvp
