#pragma once
// The host side of plugins (docs/plugins.md): finds plugin libraries along the search path, loads them
// with Boost.DLL, checks their API version, collects their components, and makes components that
// keep their library loaded as long as they live.

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "lam/core/plugin.hpp"

namespace lam {

/// A plugin problem a user can act on: which library, which component, why.
class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A component found in a library.
struct FoundComponent {
  ComponentKind kind;
  std::string name;
  std::string doc;
  std::filesystem::path library;
};

/// A library that was looked at and not used, and why.
struct Refusal {
  std::filesystem::path library;
  std::string reason;
};

class PluginRegistry {
 public:
  PluginRegistry();
  ~PluginRegistry();
  PluginRegistry(const PluginRegistry&) = delete;
  PluginRegistry& operator=(const PluginRegistry&) = delete;

  /// `--plugin-path` folders, then LAM_PLUGIN_PATH (colon-separated), then the build tree's
  /// plugin folder, then the install prefix's.
  static std::vector<std::filesystem::path> search_path(const std::vector<std::filesystem::path>& user_dirs);

  /// Loads every shared library (*.so) in the folders, in order. A name already taken by an
  /// earlier library is refused for the later one. Never throws: problems become refusals.
  void load_from(const std::vector<std::filesystem::path>& folders);
  /// Loads one library; false (and a refusal) when it is not a usable plugin.
  bool load(const std::filesystem::path& library);

  const std::vector<FoundComponent>& components() const { return components_; }
  const std::vector<Refusal>& refusals() const { return refusals_; }
  const std::vector<std::filesystem::path>& searched() const { return searched_; }
  /// The signatures of every primitive found, for validating .act files.
  PrimitiveCatalog primitives() const;

  /// Makes a component. Throws PluginError for an unknown name (with a did-you-mean) or a
  /// factory that fails. The library stays loaded while the returned object lives.
  std::shared_ptr<Component> create(ComponentKind kind, const std::string& name) const;

  template <typename T>
  std::shared_ptr<T> create_as(ComponentKind kind, const std::string& name) const {
    std::shared_ptr<Component> c = create(kind, name);
    auto* typed = dynamic_cast<T*>(c.get());
    if (!typed) throw PluginError(std::string(component_kind_name(kind)) + " '" + name + "' has an unexpected type");
    return std::shared_ptr<T>(std::move(c), typed);
  }

 private:
  struct Library;
  struct Entry;
  std::vector<std::shared_ptr<Library>> libraries_;
  std::vector<Entry> entries_;
  std::vector<FoundComponent> components_;
  std::vector<Refusal> refusals_;
  std::vector<std::filesystem::path> searched_;
};

}  // namespace lam
