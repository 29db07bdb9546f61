// lamrun adt check FILE... and lamrun adt list DIR...: action data tables (docs/adt.md).

#include <iostream>

#include <fmt/format.h>

#include "commands.hpp"
#include "lam/adt/adt_xml.hpp"
#include "lam/compile/adt_database.hpp"

namespace lam::tools {

int adt_check(const std::vector<std::filesystem::path>& files, bool quiet) {
  int bad = 0;
  for (const std::filesystem::path& file : files) {
    try {
      const adt::ActionDataTable t = adt::read_adt(file);
      if (!quiet)
        std::cout << fmt::format("{}: ok: {}, {} chunk{}, {}\n", file.string(), t.instruction, t.chunks.size(),
                                 t.chunks.size() == 1 ? "" : "s", t.outcome);
    } catch (const adt::AdtError& e) {
      std::cerr << e.what() << "\n";
      ++bad;
    }
  }
  return bad ? 2 : 0;
}

int adt_list(const std::vector<std::filesystem::path>& dirs) {
  std::vector<std::filesystem::path> files;
  try {
    files = compile::adt_files(dirs);
  } catch (const std::runtime_error& e) {
    std::cerr << "lamrun adt list: " << e.what() << "\n";
    return 2;
  }
  int bad = 0;
  std::cout << fmt::format("{:<16} {:<60} {:<8} {}\n", "action", "objects", "outcome", "source");
  for (const std::filesystem::path& file : files) {
    try {
      const adt::ActionDataTable t = adt::read_adt(file);
      std::string objects;
      for (const auto& [role, o] : t.objects)
        objects += fmt::format("{}{} = {} ({})", objects.empty() ? "" : ", ", role_name(role), o.name, o.cls);
      std::cout << fmt::format("{:<16} {:<60} {:<8} {}\n", t.name, objects, t.outcome, file.string());
    } catch (const adt::AdtError& e) {
      std::cerr << e.what() << "\n";
      ++bad;
    }
  }
  std::cout << fmt::format("{} action data table{}{}\n", files.size() - static_cast<std::size_t>(bad),
                           files.size() - static_cast<std::size_t>(bad) == 1 ? "" : "s",
                           bad ? fmt::format(", {} broken", bad) : "");
  return bad ? 2 : 0;
}

}  // namespace lam::tools
