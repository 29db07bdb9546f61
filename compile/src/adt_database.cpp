#include "lam/compile/adt_database.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "lam/adt/adt_xml.hpp"
#include "lam/compile/adt_index.hpp"

namespace lam::compile {
namespace {

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\n");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\n");
  return std::string(s.substr(b, e - b + 1));
}

}  // namespace

std::vector<SecChange> changes_at(const std::vector<adt::SecLine>& sec, int column) {
  std::vector<SecChange> out;
  for (const adt::SecLine& line : sec) {
    const std::size_t c = static_cast<std::size_t>(column);
    if (column < 1 || c >= line.entries.size()) continue;
    const std::string& from = line.entries[c - 1];
    const std::string& to = line.entries[c];
    if (from == to || from.size() != 1 || to.size() != 1) continue;
    if (from == "*" || to == "*" || from == "A" || to == "A") continue;
    SecChange change{line.first, line.second, from[0], to[0]};
    if (change.second < change.first) std::swap(change.first, change.second);
    out.push_back(change);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::pair<std::string, std::string>> split_arguments(const std::string& arguments) {
  std::vector<std::pair<std::string, std::string>> out;
  int depth = 0;
  bool quoted = false;
  std::string part;
  const auto flush = [&] {
    const std::string p = trim(part);
    part.clear();
    if (p.empty()) return;
    // name = value, where name is an identifier: the first '=' outside brackets and quotes.
    const auto eq = p.find('=');
    const bool named = eq != std::string::npos && p.find_first_of("(\"") > eq &&
                       std::all_of(p.begin(), p.begin() + static_cast<long>(eq), [](char ch) {
                         return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == ' ';
                       });
    if (named) out.emplace_back(trim(p.substr(0, eq)), trim(p.substr(eq + 1)));
    else out.emplace_back(std::string(), p);
  };
  for (const char ch : arguments) {
    if (ch == '"') quoted = !quoted;
    if (!quoted && (ch == '(' || ch == '[')) ++depth;
    if (!quoted && (ch == ')' || ch == ']')) --depth;
    if (!quoted && depth == 0 && ch == ',') {
      flush();
      continue;
    }
    part += ch;
  }
  flush();
  return out;
}

namespace {
/// The roles an argument's value names: a role (over = main), or the roles of a call form
/// (from = over(main), axes = line(primary, main)).
void add_roles_named(const std::string& value, std::vector<Role>& out) {
  if (auto role = role_from_name(value)) {
    out.push_back(*role);
    return;
  }
  const auto open = value.find('(');
  if (open == std::string::npos || value.back() != ')') return;
  for (const auto& [name, inner] : split_arguments(value.substr(open + 1, value.size() - open - 2)))
    if (auto role = role_from_name(inner); role && name.empty()) out.push_back(*role);
}
}  // namespace

std::string target_of(const std::string& arguments) {
  for (const auto& [name, value] : split_arguments(arguments))
    if (name == "target") return value;
  return {};
}

void AdtDatabase::add(adt::ActionDataTable table, std::filesystem::path source) {
  const std::size_t t = tables_.size();
  tables_.push_back({std::move(source), std::move(table)});
  const adt::ActionDataTable& adt = tables_.back().table;
  if (adt.outcome != "success" || !adt.sec_match) return;
  for (const adt::ActionChunk& chunk : adt.chunks) {
    const std::vector<SecChange> context = changes_at(adt.sec, chunk.column);
    std::map<std::pair<std::string, std::string>, int> seen;
    for (std::size_t i = 0; i < chunk.primitives.size(); ++i) {
      const adt::AdtPrimitive& p = chunk.primitives[i];
      // A failed primitive ran with nothing worth repeating. (The chunks are the final pass's: one
      // interrupted there ran until the action ended.)
      if (p.ended == "failed") continue;
      PrimitiveExample e;
      e.table = t;
      e.column = chunk.column;
      e.index = static_cast<int>(i) + 1;
      e.name = p.name;
      for (const auto& [name, value] : split_arguments(p.arguments)) {
        if (name == "target") e.target = value;
        else add_roles_named(value, e.roles_named);
      }
      e.ordinal = ++seen[{e.name, e.target}];
      e.arguments = p.arguments;
      e.context = context;
      index_[{e.name, e.target}].push_back(std::move(e));
    }
  }
}

std::span<const PrimitiveExample> AdtDatabase::examples(const std::string& name, const std::string& target) const {
  const auto it = index_.find({name, target});
  if (it == index_.end()) return {};
  return it->second;
}

std::size_t AdtDatabase::example_count() const {
  std::size_t n = 0;
  for (const auto& [key, list] : index_) n += list.size();
  return n;
}

std::vector<std::filesystem::path> adt_files(const std::vector<std::filesystem::path>& dirs) {
  std::vector<std::filesystem::path> files;
  for (const std::filesystem::path& dir : dirs) {
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) throw std::runtime_error(fmt::format("{} is not a folder", dir.string()));
    for (auto it = std::filesystem::recursive_directory_iterator(dir, ec); !ec && it != std::filesystem::end(it);
         it.increment(ec))
      if (it->is_regular_file() && it->path().extension() == ".xml") files.push_back(it->path());
    if (ec) throw std::runtime_error(fmt::format("{}: {}", dir.string(), ec.message()));
  }
  std::sort(files.begin(), files.end());
  return files;
}

AdtDatabase read_database(const std::vector<std::filesystem::path>& dirs, std::vector<std::string>& errors) {
  AdtDatabase db;
  for (const std::filesystem::path& dir : dirs) {
    FolderIndex old = read_index(dir);
    FolderIndex index;
    bool changed = false;
    for (const std::filesystem::path& file : adt_files({dir})) {
      std::error_code ec;
      const std::uintmax_t size = std::filesystem::file_size(file, ec);
      const std::int64_t mtime = ec ? 0 : std::filesystem::last_write_time(file, ec).time_since_epoch().count();
      const std::string key = file.lexically_relative(dir).generic_string();
      if (const auto it = old.find(key); it != old.end() && it->second.size == size && it->second.mtime == mtime) {
        db.add(it->second.table, file);
        index.insert(old.extract(it));
        continue;
      }
      changed = true;
      try {
        adt::ActionDataTable t = adt::read_adt(file);
        index[key] = {size, mtime, t};
        db.add(std::move(t), file);
      } catch (const adt::AdtError& e) {
        errors.push_back(e.what());
      }
    }
    if (changed || index.size() != old.size()) write_index(dir, index);
  }
  return db;
}

}  // namespace lam::compile
