#pragma once
// Action data tables as XML files (thesis Figure 3.20, the ACAT project's element names;
// docs/adt.md), with tinyxml2. Reading is strict: an unknown element, a missing one or a wrong
// value is an error naming the file, the line and the element; nothing is guessed.

#include <filesystem>
#include <stdexcept>
#include <string>

#include "lam/adt/action_data_table.hpp"

namespace lam::adt {

/// A broken ADT: `what()` is "FILE:LINE: <element>: why".
class AdtError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::string to_xml(const ActionDataTable& adt);
/// Writes `adt` to `path`, making its folder; throws AdtError when it cannot be written.
void write_adt(const std::filesystem::path& path, const ActionDataTable& adt);

/// Parses an ADT's text; `file` names it in errors. Throws AdtError.
ActionDataTable parse_adt(const std::string& xml, const std::string& file);
/// Reads and parses an ADT file. Throws AdtError.
ActionDataTable read_adt(const std::filesystem::path& path);

}  // namespace lam::adt
