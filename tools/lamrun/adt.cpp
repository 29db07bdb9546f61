// lamrun adt check FILE... and lamrun adt list DIR...: action data tables (docs/adt.md).

#include <algorithm>
#include <iostream>

#include <fmt/format.h>

#include "commands.hpp"
#include "lam/adt/adt_xml.hpp"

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
  for (const std::filesystem::path& dir : dirs) {
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) {
      std::cerr << fmt::format("lamrun adt list: {} is not a folder\n", dir.string());
      return 2;
    }
    for (auto it = std::filesystem::recursive_directory_iterator(dir, ec); !ec && it != std::filesystem::end(it);
         it.increment(ec))
      if (it->is_regular_file() && it->path().extension() == ".xml") files.push_back(it->path());
    if (ec) {
      std::cerr << fmt::format("lamrun adt list: {}: {}\n", dir.string(), ec.message());
      return 2;
    }
  }
  std::sort(files.begin(), files.end());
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
