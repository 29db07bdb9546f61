// Loading real plugins, and real broken ones (tests/plugins/), with Boost.DLL.

#include "lam/core/plugin_registry.hpp"

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "../plugins/test_components.hpp"

namespace lam {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const fs::path kDir = LAM_TEST_PLUGIN_DIR;

std::string reason_for(const PluginRegistry& r, const std::string& file) {
  for (const Refusal& f : r.refusals()) {
    if (f.library.filename() == file) return f.reason;
  }
  return "(not refused)";
}

TEST(PluginRegistry, LoadsTheComponentsOfAGoodPlugin) {
  PluginRegistry registry;
  ASSERT_TRUE(registry.load(kDir / "liblam_test_good.so"));
  ASSERT_EQ(registry.components().size(), 2u);
  EXPECT_EQ(registry.components()[0].name, "test_wave");
  EXPECT_EQ(registry.components()[0].kind, ComponentKind::primitive);
  EXPECT_EQ(registry.components()[1].kind, ComponentKind::sensor);
  // The primitive's parameters are known before anything runs.
  const PrimitiveCatalog catalog = registry.primitives();
  ASSERT_NE(catalog.find("test_wave"), nullptr);
  EXPECT_EQ(catalog.find("test_wave")->param("amplitude")->dimension, Dimension::length);
  auto wave = registry.create_as<test::Greeter>(ComponentKind::primitive, "test_wave");
  EXPECT_EQ(wave->greet(), "wave from a plugin");
}

TEST(PluginRegistry, BrokenPluginsAreRefusedWithTheirReason) {
  std::ofstream(kDir / "liblam_test_garbage.so") << "this is not a shared library\n";
  PluginRegistry registry;
  registry.load_from({kDir, kDir / "does_not_exist"});
  EXPECT_THAT(reason_for(registry, "liblam_test_missing_symbol.so"), HasSubstr("no lam_register_plugin symbol"));
  EXPECT_THAT(reason_for(registry, "liblam_test_wrong_version.so"),
              HasSubstr("built for plugin API version 999, this lam has version " + std::to_string(plugin_api_version)));
  EXPECT_THAT(reason_for(registry, "liblam_test_throwing_registration.so"),
              HasSubstr("its registration failed: configuration file missing"));
  // Libraries load in name order: the duplicate comes first, so good's test_wave is the one refused.
  EXPECT_THAT(reason_for(registry, "liblam_test_good.so"),
              HasSubstr("primitive 'test_wave' is already provided by " + (kDir / "liblam_test_duplicate.so").string()));
  EXPECT_THAT(reason_for(registry, "liblam_test_garbage.so"), HasSubstr("not a loadable library"));
  EXPECT_EQ(registry.searched().size(), 2u);
  // What was not refused still loads.
  EXPECT_EQ(registry.create_as<test::Greeter>(ComponentKind::primitive, "test_wave")->greet(), "the second wave");
  EXPECT_NO_THROW(registry.create(ComponentKind::sensor, "test_sensor"));
}

TEST(PluginRegistry, AnUnknownNameGetsASuggestion) {
  PluginRegistry registry;
  registry.load(kDir / "liblam_test_good.so");
  try {
    registry.create(ComponentKind::primitive, "test_wav");
    FAIL() << "expected a PluginError";
  } catch (const PluginError& e) {
    EXPECT_THAT(e.what(), HasSubstr("no plugin provides the primitive 'test_wav' (did you mean 'test_wave'?)"));
  }
  EXPECT_THROW(registry.create(ComponentKind::backend, "ode"), PluginError);
}

TEST(PluginRegistry, AFactoryThatThrowsIsAClearError) {
  PluginRegistry registry;
  ASSERT_TRUE(registry.load(kDir / "liblam_test_throwing.so"));
  try {
    registry.create(ComponentKind::primitive, "test_broken");
    FAIL() << "expected a PluginError";
  } catch (const PluginError& e) {
    EXPECT_THAT(e.what(), HasSubstr("the primitive 'test_broken' of "));
    EXPECT_THAT(e.what(), HasSubstr("could not be made: no hardware found"));
  }
}

TEST(PluginRegistry, AComponentKeepsItsLibraryLoaded) {
  std::shared_ptr<test::Greeter> wave;
  {
    PluginRegistry registry;
    registry.load(kDir / "liblam_test_good.so");
    wave = registry.create_as<test::Greeter>(ComponentKind::primitive, "test_wave");
  }  // the registry is gone…
  EXPECT_EQ(wave->greet(), "wave from a plugin");  // …the plugin's code is still there
}

TEST(PluginRegistry, TheSearchPathPutsTheUsersFoldersFirst) {
  ::setenv("LAM_PLUGIN_PATH", "/env/a:/env/b", 1);
  const auto path = PluginRegistry::search_path({"/user"});
  ::unsetenv("LAM_PLUGIN_PATH");
  ASSERT_GE(path.size(), 5u);
  EXPECT_EQ(path[0], "/user");
  EXPECT_EQ(path[1], "/env/a");
  EXPECT_EQ(path[2], "/env/b");
}

}  // namespace
}  // namespace lam
