#include "lam/dsl/load.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <memory>
#include <sstream>
#include <system_error>

#include <fmt/format.h>

#include "ast_adapted.hpp"
#include "lower.hpp"
#include "parser.hpp"

namespace fs = std::filesystem;

namespace lam::dsl {

std::vector<fs::path> LoadOptions::default_act_path() {
  std::vector<fs::path> out;
  if (const char* env = std::getenv("LAM_ACT_PATH")) {
    std::stringstream list(env);
    for (std::string dir; std::getline(list, dir, ':');) {
      if (!dir.empty()) out.emplace_back(dir);
    }
  }
  std::vector<fs::path> roots{LAM_SOURCE_DIR};
  // The install prefix: found from where this program is, so an installed tree can move.
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) roots.push_back(exe.parent_path().parent_path() / "share" / "lam");
  roots.emplace_back(LAM_SHARE_DIR);
  for (const fs::path& root : roots) {
    out.push_back(root / "actions");
    out.push_back(root / "robots");
  }
  return out;
}

namespace {

/// Imports nested deeper than this are refused (a chain that long is a generated loop).
constexpr std::size_t kMaxImportDepth = 64;

/// Why `text` is not a text file (a NUL byte or bytes that are not UTF-8, with where), or "".
std::string not_text(std::string_view text) {
  int line = 1;
  std::size_t line_start = 0;
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    const auto where = [&] { return fmt::format("line {}, byte {} of the line", line, i - line_start + 1); };
    if (c == 0) return "a NUL byte at " + where();
    if (c == '\n') {
      ++line;
      line_start = i + 1;
    }
    if (c < 0x80) {
      ++i;
      continue;
    }
    // A UTF-8 sequence: its lead byte says how many continuation bytes follow.
    const std::size_t extra = c >= 0xf0 && c <= 0xf4 ? 3 : c >= 0xe0 && c < 0xf0 ? 2 : c >= 0xc2 && c < 0xe0 ? 1 : 0;
    bool ok = extra > 0;
    for (std::size_t k = 1; ok && k <= extra; ++k)
      ok = i + k < text.size() && (static_cast<unsigned char>(text[i + k]) & 0xc0) == 0x80;
    if (!ok) return "bytes that are not UTF-8 at " + where();
    i += extra + 1;
  }
  return {};
}

class Loader {
 public:
  explicit Loader(const LoadOptions& options) : options_(options) {}

  void load_std() {
    const fs::path found = find_in_library("std.act");
    if (found.empty()) {
      diagnostics_.push_back({Diagnostic::Severity::error, "std.act", 0, 0,
                              fmt::format("cannot find the standard library (looked in {})", searched()), {}});
      return;
    }
    load_path(found);
  }

  void load_path(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::error_code ec;
    if (!in || fs::is_directory(path, ec)) {
      diagnostics_.push_back({Diagnostic::Severity::error, path.string(), 0, 0,
                              fs::is_directory(path, ec) ? "is a folder, not an .act file" : "cannot open the file", {}});
      return;
    }
    std::ostringstream text;
    text << in.rdbuf();
    load_text(text.str(), path.string());
  }

  void load_text(std::string text, const std::string& path) {
    const fs::path key = canonical(path);
    if (loaded_.count(key)) return;  // imported twice along different paths: once is enough
    loaded_.insert(key);
    if (const std::string why = not_text(text); !why.empty()) {
      diagnostics_.push_back({Diagnostic::Severity::error, path, 0, 0, fmt::format("not a text file ({})", why), {}});
      return;
    }
    chain_.push_back(key);

    auto file = std::make_unique<ParsedFile>();
    file->source = std::make_unique<SourceFile>(path, std::move(text));
    file->handler = std::make_unique<ErrorHandler>(*file->source, diagnostics_);
    file->items = parse_items(*file->source, *file->handler);
    ParsedFile* current = file.get();
    files_.push_back(std::move(file));

    for (const ParsedItem& item : current->items) {
      if (item.broken) continue;
      if (const auto* imp = boost::get<ast::Import>(&item.node.get())) import(*current, *imp);
    }
    chain_.pop_back();
    order_.push_back(current);
  }

  /// A robot asked for by name (`--robot NAME`) that the files do not declare is looked for as
  /// NAME.act along the library path: a robot dropped into a robots/ folder needs no import.
  void load_robot(const std::string& name) {
    const fs::path found = find_in_library(name + ".act");
    if (!found.empty()) load_path(found);
  }

  LoadResult finish() {
    LoadResult result;
    for (ParsedFile* f : order_) result.program.files.push_back(f->source->path());
    lower(order_, options_.primitives, result.program, options_.robot);
    result.diagnostics = sorted(std::move(diagnostics_));
    return result;
  }

 private:
  static fs::path canonical(const std::string& path) {
    std::error_code ec;
    fs::path p = fs::weakly_canonical(fs::path(path), ec);
    return ec ? fs::path(path).lexically_normal() : p;
  }

  std::string searched() const {
    std::vector<std::string> dirs;
    for (const fs::path& d : options_.act_path) dirs.push_back(d.string());
    return dirs.empty() ? "no library folder" : fmt::format("{}", fmt::join(dirs, ", "));
  }

  fs::path find_in_library(const fs::path& name) const {
    std::error_code ec;
    for (const fs::path& dir : options_.act_path) {
      if (fs::is_regular_file(dir / name, ec)) return dir / name;
    }
    return {};
  }

  void import(ParsedFile& from, const ast::Import& imp) {
    ErrorHandler& h = *from.handler;
    const fs::path name(imp.path);
    std::error_code ec;
    fs::path found;
    const fs::path beside = fs::path(from.source->path()).parent_path() / name;
    if (imp.path.empty()) {
      h.error(h.where(imp), "import of an empty path");
      return;
    }
    if (!options_.follow_imports) {
      h.error(h.where(imp), "imports are turned off here");
      return;
    }
    if (fs::is_regular_file(beside, ec)) found = beside;
    else if (name.is_relative()) found = find_in_library(name);
    if (found.empty()) {
      h.error(h.where(imp), fmt::format("cannot find '{}' (looked beside {} and in {})", imp.path,
                                        from.source->path(), searched()));
      return;
    }
    const fs::path key = canonical(found.string());
    if (auto it = std::find(chain_.begin(), chain_.end(), key); it != chain_.end()) {
      std::vector<std::string> cycle;
      for (; it != chain_.end(); ++it) cycle.push_back(it->filename().string());
      cycle.push_back(key.filename().string());
      h.error(h.where(imp), fmt::format("import cycle: {}", fmt::join(cycle, " imports ")));
      return;
    }
    if (chain_.size() >= kMaxImportDepth) {
      h.error(h.where(imp), fmt::format("imports are nested more than {} deep", kMaxImportDepth));
      return;
    }
    load_path(found);
  }

  /// Diagnostics in file order, then by position; each note stays after the diagnostic it explains.
  std::vector<Diagnostic> sorted(std::vector<Diagnostic> all) const {
    std::map<std::string, std::size_t> file_rank;
    for (std::size_t i = 0; i < order_.size(); ++i) file_rank.emplace(order_[i]->source->path(), i);
    std::vector<std::vector<Diagnostic>> groups;
    for (Diagnostic& d : all) {
      if (d.severity != Diagnostic::Severity::note || groups.empty()) groups.emplace_back();
      groups.back().push_back(std::move(d));
    }
    std::stable_sort(groups.begin(), groups.end(), [&](const auto& a, const auto& b) {
      auto rank = [&](const Diagnostic& d) {
        auto it = file_rank.find(d.file);
        return std::tuple(it == file_rank.end() ? 0 : it->second + 1, d.line, d.column);
      };
      return rank(a.front()) < rank(b.front());
    });
    std::vector<Diagnostic> out;
    for (auto& g : groups) std::move(g.begin(), g.end(), std::back_inserter(out));
    return out;
  }

  const LoadOptions& options_;
  std::vector<Diagnostic> diagnostics_;
  std::vector<std::unique_ptr<ParsedFile>> files_;
  std::vector<ParsedFile*> order_;  // imports before their importers
  std::vector<fs::path> chain_;     // files being loaded, for cycle detection
  std::set<fs::path> loaded_;
};

}  // namespace

LoadResult load_files(const std::vector<fs::path>& files, const LoadOptions& options) {
  Loader loader(options);
  if (options.with_std) loader.load_std();
  for (const fs::path& f : files) loader.load_path(f);
  if (!options.robot.empty()) loader.load_robot(options.robot);
  return loader.finish();
}

LoadResult load_source(std::string_view text, const std::string& path, const LoadOptions& options) {
  Loader loader(options);
  if (options.with_std) loader.load_std();
  loader.load_text(std::string(text), path);
  return loader.finish();
}

}  // namespace lam::dsl
