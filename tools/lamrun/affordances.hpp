#pragma once
// The campaigns' evidence of what each class afforded (docs/campaigns.md, docs/replacement.md):
// the affordances.json files of lamrun bench, or the library's for a robot.

#include <filesystem>
#include <optional>
#include <vector>

#include "commands.hpp"
#include "lam/core/object_repository.hpp"

namespace lam::tools {

/// The evidence of the files given, else of the library's affordances/ROBOT.json along the
/// library path (none when there is none); nullopt, with the error printed, when a file is
/// unreadable or wrong (its path and the entry).
std::optional<std::vector<AffordanceEvidence>> campaign_evidence(const std::vector<std::filesystem::path>& files,
                                                                 const CommonOptions& common, const std::string& robot);

}  // namespace lam::tools
