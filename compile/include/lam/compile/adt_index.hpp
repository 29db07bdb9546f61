#pragma once
// The index of a database folder (docs/compilation.md): what compilation reads of each ADT —
// action, outcome, objects' classes, SEC, and per chunk the primitives with their arguments —
// kept in DIR/.lam-adt-index beside the files, each entry with its file's size and modification
// time, so that a large database is not parsed again on every call. An entry whose file changed
// is read from the file again; an index that cannot be read is rebuilt.

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "lam/adt/action_data_table.hpp"

namespace lam::compile {

inline constexpr const char* kIndexFile = ".lam-adt-index";

struct IndexEntry {
  std::uintmax_t size = 0;
  std::int64_t mtime = 0;     ///< the file's modification time, in its clock's ticks
  adt::ActionDataTable table; ///< only the parts compilation reads
};

/// By path relative to the folder.
using FolderIndex = std::map<std::string, IndexEntry>;

std::string index_text(const FolderIndex& index);
/// The index a text holds; nullopt when it is not one (another version, a broken line).
std::optional<FolderIndex> parse_index(const std::string& text);

/// The folder's index, or an empty one when it has none or it cannot be read.
FolderIndex read_index(const std::filesystem::path& dir);
/// Writes the folder's index (through a temporary file, renamed); false when the folder cannot be
/// written (a database on read-only storage is read in full each time).
bool write_index(const std::filesystem::path& dir, const FolderIndex& index);

}  // namespace lam::compile
