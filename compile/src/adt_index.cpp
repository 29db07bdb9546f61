#include "lam/compile/adt_index.hpp"

#include <unistd.h>

#include <fstream>
#include <sstream>
#include <vector>

#include <fmt/format.h>

namespace lam::compile {
namespace {

constexpr const char* kHeader = "lam-adt-index 1";

std::string escape(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '\\') out += "\\\\";
    else if (c == '\t') out += "\\t";
    else if (c == '\n') out += "\\n";
    else out += c;
  }
  return out;
}

std::optional<std::string> unescape(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '\\') {
      out += s[i];
      continue;
    }
    if (++i == s.size()) return std::nullopt;
    if (s[i] == '\\') out += '\\';
    else if (s[i] == 't') out += '\t';
    else if (s[i] == 'n') out += '\n';
    else return std::nullopt;
  }
  return out;
}

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const auto tab = line.find('\t', start);
    out.push_back(line.substr(start, tab == std::string::npos ? std::string::npos : tab - start));
    if (tab == std::string::npos) return out;
    start = tab + 1;
  }
}

}  // namespace

std::string index_text(const FolderIndex& index) {
  std::string out = std::string(kHeader) + "\n";
  for (const auto& [path, e] : index) {
    const adt::ActionDataTable& t = e.table;
    out += fmt::format("T\t{}\t{}\t{}\t{}\t{}\t{}\n", escape(path), e.size, e.mtime, escape(t.name), escape(t.outcome),
                       t.sec_match ? 1 : 0);
    for (const auto& [role, o] : t.objects)
      out += fmt::format("O\t{}\t{}\t{}\n", role_name(role), escape(o.name), escape(o.cls));
    for (const adt::SecLine& line : t.sec) {
      std::string cells;
      for (const std::string& c : line.entries) cells += (cells.empty() ? "" : " ") + c;
      out += fmt::format("S\t{}\t{}\t{}\n", line.first, line.second, cells);
    }
    for (const adt::ActionChunk& chunk : t.chunks) {
      out += fmt::format("C\t{}\n", chunk.column);
      for (const adt::AdtPrimitive& p : chunk.primitives)
        out += fmt::format("P\t{}\t{}\t{}\n", escape(p.name), escape(p.ended), escape(p.arguments));
    }
  }
  return out;
}

std::optional<FolderIndex> parse_index(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line != kHeader) return std::nullopt;
  FolderIndex out;
  IndexEntry* entry = nullptr;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = fields(line);
    try {
      if (f[0] == "T" && f.size() == 7) {
        auto path = unescape(f[1]), name = unescape(f[4]), outcome = unescape(f[5]);
        if (!path || !name || !outcome) return std::nullopt;
        entry = &out[*path];
        entry->size = std::stoull(f[2]);
        entry->mtime = std::stoll(f[3]);
        entry->table.name = *name;
        entry->table.outcome = *outcome;
        entry->table.sec_match = f[6] == "1";
      } else if (entry && f[0] == "O" && f.size() == 4) {
        auto role = role_from_name(f[1]);
        auto name = unescape(f[2]), cls = unescape(f[3]);
        if (!role || !name || !cls) return std::nullopt;
        entry->table.objects[*role] = {*name, *cls, {}};
      } else if (entry && f[0] == "S" && f.size() == 4) {
        adt::SecLine sec{f[1], f[2], {}};
        std::istringstream cells(f[3]);
        for (std::string c; cells >> c;) sec.entries.push_back(c);
        entry->table.sec.push_back(std::move(sec));
      } else if (entry && f[0] == "C" && f.size() == 2) {
        adt::ActionChunk chunk;
        chunk.column = std::stoi(f[1]);
        entry->table.chunks.push_back(std::move(chunk));
      } else if (entry && !entry->table.chunks.empty() && f[0] == "P" && f.size() == 4) {
        auto name = unescape(f[1]), ended = unescape(f[2]), arguments = unescape(f[3]);
        if (!name || !ended || !arguments) return std::nullopt;
        adt::AdtPrimitive p;
        p.name = *name;
        p.ended = *ended;
        p.arguments = *arguments;
        entry->table.chunks.back().primitives.push_back(std::move(p));
      } else {
        return std::nullopt;
      }
    } catch (const std::exception&) {  // a number that is none
      return std::nullopt;
    }
  }
  return out;
}

FolderIndex read_index(const std::filesystem::path& dir) {
  std::ifstream in(dir / kIndexFile, std::ios::binary);
  if (!in) return {};
  std::ostringstream text;
  text << in.rdbuf();
  return parse_index(text.str()).value_or(FolderIndex{});
}

bool write_index(const std::filesystem::path& dir, const FolderIndex& index) {
  // A name of this process's own: two compilations updating one index never write one file.
  const std::filesystem::path tmp = dir / fmt::format("{}.{}.tmp", kIndexFile, ::getpid());
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) return false;
    out << index_text(index);
    if (!out) return false;
  }
  std::error_code ec;
  std::filesystem::rename(tmp, dir / kIndexFile, ec);
  if (ec) std::filesystem::remove(tmp, ec);
  return !ec;
}

}  // namespace lam::compile
