#include "lam/core/plugin_registry.hpp"

#include <algorithm>
#include <cstdlib>
#include <sstream>

#define BOOST_DLL_USE_STD_FS
#include <boost/dll/shared_library.hpp>
#include <fmt/format.h>

#include "lam/core/did_you_mean.hpp"

namespace fs = std::filesystem;

namespace lam {

struct PluginRegistry::Library {
  boost::dll::shared_library dll;
  fs::path path;
};

struct PluginRegistry::Entry {
  ComponentEntry component;
  std::shared_ptr<Library> library;  // the code of the factory lives there
};

PluginRegistry::PluginRegistry() = default;
PluginRegistry::~PluginRegistry() = default;

std::vector<fs::path> PluginRegistry::search_path(const std::vector<fs::path>& user_dirs) {
  std::vector<fs::path> out = user_dirs;
  if (const char* env = std::getenv("LAM_PLUGIN_PATH")) {
    std::stringstream list(env);
    for (std::string dir; std::getline(list, dir, ':');) {
      if (!dir.empty()) out.emplace_back(dir);
    }
  }
  out.emplace_back(LAM_BUILD_PLUGIN_DIR);
  // The install prefix: found from where this program is, so an installed tree can move.
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  const fs::path beside = exe.parent_path().parent_path() / "lib" / "lam" / "plugins";
  if (!ec && beside != fs::path(LAM_INSTALL_PLUGIN_DIR)) out.push_back(beside);
  out.emplace_back(LAM_INSTALL_PLUGIN_DIR);
  return out;
}

void PluginRegistry::load_from(const std::vector<fs::path>& folders) {
  for (const fs::path& dir : folders) {
    searched_.push_back(dir);
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    std::vector<fs::path> libraries;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      if (entry.path().extension() == ".so") libraries.push_back(entry.path());
    }
    std::sort(libraries.begin(), libraries.end());  // a stable order, whatever the file system
    for (const fs::path& lib : libraries) load(lib);
  }
}

bool PluginRegistry::load(const fs::path& path) {
  auto refuse = [&](std::string reason) {
    refusals_.push_back({path, std::move(reason)});
    return false;
  };
  auto library = std::make_shared<Library>();
  library->path = path;
  try {
    library->dll.load(path, boost::dll::load_mode::rtld_lazy | boost::dll::load_mode::rtld_local);
  } catch (const std::exception& e) {
    return refuse(fmt::format("not a loadable library: {}", e.what()));
  }
  if (!library->dll.has("lam_plugin_api_version"))
    return refuse("not a lam plugin: it has no lam_plugin_api_version symbol (use LAM_PLUGIN)");
  if (!library->dll.has("lam_register_plugin"))
    return refuse("not a lam plugin: it has no lam_register_plugin symbol (use LAM_PLUGIN)");
  const int version = library->dll.get<int()>("lam_plugin_api_version")();
  if (version != plugin_api_version)
    return refuse(fmt::format("built for plugin API version {}, this lam has version {}; rebuild it", version,
                              plugin_api_version));
  PluginRegistrar registrar;
  try {
    library->dll.get<void(PluginRegistrar&)>("lam_register_plugin")(registrar);
  } catch (const std::exception& e) {
    return refuse(fmt::format("its registration failed: {}", e.what()));
  } catch (...) {
    return refuse("its registration failed with an unknown exception");
  }
  if (registrar.entries().empty()) return refuse("it registers no component");
  for (ComponentEntry& c : registrar.entries()) {
    const auto taken = std::find_if(entries_.begin(), entries_.end(), [&](const Entry& e) {
      return e.component.kind == c.kind && e.component.name == c.name;
    });
    if (taken != entries_.end()) {
      refusals_.push_back({path, fmt::format("{} '{}' is already provided by {}", component_kind_name(c.kind), c.name,
                                             taken->library->path.string())});
      continue;
    }
    components_.push_back({c.kind, c.name, c.doc, path});
    entries_.push_back({std::move(c), library});
  }
  libraries_.push_back(std::move(library));
  return true;
}

PrimitiveCatalog PluginRegistry::primitives() const {
  PrimitiveCatalog catalog;
  for (const Entry& e : entries_) {
    if (e.component.signature) catalog.add(*e.component.signature);
  }
  return catalog;
}

std::shared_ptr<Component> PluginRegistry::create(ComponentKind kind, const std::string& name) const {
  const Entry* found = nullptr;
  std::vector<std::string> names;
  for (const Entry& e : entries_) {
    if (e.component.kind != kind) continue;
    names.push_back(e.component.name);
    if (e.component.name == name) found = &e;
  }
  if (!found) {
    throw PluginError(fmt::format("no plugin provides the {} '{}'{}{}", component_kind_name(kind), name,
                                  did_you_mean(name, names),
                                  names.empty() ? "" : fmt::format("; found: {}", fmt::join(names, ", "))));
  }
  std::unique_ptr<Component> made;
  try {
    made = found->component.factory();
  } catch (const std::exception& e) {
    throw PluginError(fmt::format("the {} '{}' of {} could not be made: {}", component_kind_name(kind), name,
                                  found->library->path.string(), e.what()));
  } catch (...) {
    throw PluginError(fmt::format("the {} '{}' of {} could not be made: an unknown exception",
                                  component_kind_name(kind), name, found->library->path.string()));
  }
  if (!made) throw PluginError(fmt::format("the factory of {} '{}' returned nothing", component_kind_name(kind), name));
  // The object's code lives in the library: keep the library loaded while the object lives.
  std::shared_ptr<Library> keep = found->library;
  return std::shared_ptr<Component>(made.release(), [keep](Component* c) { delete c; });
}

}  // namespace lam
