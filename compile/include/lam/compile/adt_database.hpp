#pragma once
// A database of action data tables (thesis 3.3.1; docs/adt.md, docs/compilation.md): the ADTs of
// one or more folders, indexed by primitive and target role so that compiling an instruction looks
// only at the primitives it could reuse.

#include <filesystem>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "lam/adt/action_data_table.hpp"
#include "lam/core/role.hpp"

namespace lam::compile {

/// A change of one SEC row between two columns ("manipulator, main: N → T"); the pair's role names
/// in alphabetical order, so that rows written either way compare equal.
struct SecChange {
  std::string first, second;
  char from = 'N', to = 'T';
  auto operator<=>(const SecChange&) const = default;
};

/// The changes of every row from column `column` to `column` + 1 (1-based); don't-care and absent
/// cells change nothing.
std::vector<SecChange> changes_at(const std::vector<adt::SecLine>& sec, int column);

/// One executed primitive a compilation may take parameters from.
struct PrimitiveExample {
  std::size_t table = 0;  ///< the ADT's index in AdtDatabase::tables()
  int column = 0;         ///< the chunk (SEC column) it ran in, 1-based
  int index = 0;          ///< its place in the chunk, 1-based
  int ordinal = 0;        ///< its place among the chunk's primitives of its name and target, 1-based
  std::string name;       ///< arm_move, hand_preshape, …
  std::string target;     ///< the role it aimed at; empty for none
  std::string arguments;  ///< what it ran with, as the ADT writes them
  std::vector<SecChange> context;  ///< its chunk's SEC changes
  std::vector<Role> roles_named;   ///< the roles its arguments name besides the target (over = main)
};

struct DatabaseEntry {
  std::filesystem::path source;
  adt::ActionDataTable table;
};

class AdtDatabase {
 public:
  /// Adds an ADT. Only a success with its SEC (sec_match) gives examples: a failed action's
  /// parameters are no experience to repeat.
  void add(adt::ActionDataTable table, std::filesystem::path source);

  const std::vector<DatabaseEntry>& tables() const { return tables_; }
  /// The examples of primitive `name` aimed at `target` (empty: none), in the order added.
  std::span<const PrimitiveExample> examples(const std::string& name, const std::string& target) const;
  std::size_t example_count() const;

 private:
  std::vector<DatabaseEntry> tables_;
  std::map<std::pair<std::string, std::string>, std::vector<PrimitiveExample>> index_;
};

/// Every `*.xml` in and below the folders, sorted. Throws std::runtime_error for a path that is
/// no folder or cannot be read.
std::vector<std::filesystem::path> adt_files(const std::vector<std::filesystem::path>& dirs);

/// Reads the ADTs of the folders, through each folder's index (adt_index.hpp): a file whose size
/// and time the index has is not parsed again; the index is brought up to date. A broken file is
/// an error in `errors` ("FILE:LINE: <el>: why") and is left out. A table read from the index has
/// only what compilation reads (action, outcome, objects, SEC, chunks' primitives).
AdtDatabase read_database(const std::vector<std::filesystem::path>& dirs, std::vector<std::string>& errors);

/// The role a primitive's arguments aim at: the value of `target = …`, or "".
std::string target_of(const std::string& arguments);

/// The arguments written as "a = x, b = (1, 2, 3) m" split into name and value text at the
/// top-level commas; a positional one has an empty name.
std::vector<std::pair<std::string, std::string>> split_arguments(const std::string& arguments);

}  // namespace lam::compile
