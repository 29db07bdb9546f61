#include "lam/core/object_repository.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "lam/core/object_model.hpp"

namespace lam {

namespace {

double ratio(double a, double b) {
  if (a <= 0 || b <= 0) return a == b ? 1.0 : 0.0;
  return std::min(a, b) / std::max(a, b);
}

/// The features compared and how much each weighs (they sum to 1): what the thesis's ROAR
/// reasons over (category, shape, size, properties), with the category first.
struct Feature {
  const char* name;
  double weight;
};
constexpr Feature kCategory{"category", 0.30}, kShape{"shape", 0.10}, kElongated{"elongation", 0.15},
    kSize{"size", 0.15}, kMass{"mass", 0.05}, kGrasp{"grasp", 0.10}, kCuttable{"cuttable", 0.05},
    kCarries{"carrying", 0.05}, kOpen{"openness", 0.05};

}  // namespace

ObjectRepository::ObjectRepository(const ClassLibrary& classes, std::vector<AffordanceEvidence> evidence)
    : classes_(classes) {
  for (AffordanceEvidence& e : evidence) {
    // Several campaigns may have tried the same: their trials add up.
    auto [it, fresh] = evidence_.try_emplace({e.cls, e.action, e.role}, e);
    if (!fresh) {
      it->second.successes += e.successes;
      it->second.trials += e.trials;
    }
  }
}

ClassFacts ObjectRepository::facts(const std::string& cls) const {
  ClassFacts f;
  f.cls = cls;
  f.category = cls;
  for (const ObjectClass* c = classes_.find(cls); c; c = classes_.find(c->parent)) {
    f.category = c->name;
    if (c->parent.empty()) break;
  }
  if (const std::optional<ObjectShape> shape = class_shape(cls, classes_)) {
    f.shape = std::string(shape->name());
    Eigen::Vector3d size = 2.0 * shape->bounds_half_extents();
    std::sort(size.data(), size.data() + 3, std::greater<>());
    f.size = size;
    f.open = shape->kind == ObjectShape::Kind::vessel;
  }
  if (const Value* mass = classes_.property(cls, "mass"); mass && mass->quantity()) f.mass = mass->quantity()->value;
  if (const Value* grasp = classes_.property(cls, "grasp"); grasp && grasp->symbol()) f.grasp = grasp->symbol()->name;
  f.cuttable = classes_.property(cls, "cut_resistance") != nullptr;
  f.carries = classes_.property(cls, "capacity") != nullptr;
  return f;
}

const AffordanceEvidence* ObjectRepository::evidence(const std::string& cls, const ObjectUse& use) const {
  const auto it = evidence_.find({cls, use.action, use.role});
  return it == evidence_.end() || it->second.trials == 0 ? nullptr : &it->second;
}

std::pair<double, std::string> ObjectRepository::similarity(const std::string& a, const std::string& b) const {
  const ClassFacts fa = facts(a), fb = facts(b);
  double score = 0.0;
  std::vector<std::string> shared;
  const auto same = [&](const Feature& f, bool equal, const std::string& what) {
    if (!equal) return;
    score += f.weight;
    if (!what.empty()) shared.push_back(what);
  };
  same(kCategory, fa.category == fb.category, "both " + fa.category);
  same(kShape, !fa.shape.empty() && fa.shape == fb.shape, fa.shape + " shape");
  same(kElongated, fa.elongated() == fb.elongated(), fa.elongated() ? "elongated" : "");
  double size = 0.0;
  for (int i = 0; i < 3; ++i) size += ratio(fa.size[i], fb.size[i]) / 3.0;
  score += kSize.weight * size + kMass.weight * ratio(fa.mass, fb.mass);
  same(kGrasp, !fa.grasp.empty() && fa.grasp == fb.grasp, fa.grasp + " grasp");
  same(kCuttable, fa.cuttable == fb.cuttable, fa.cuttable ? "cuttable" : "");
  same(kCarries, fa.carries == fb.carries, fa.carries ? "carrying" : "");
  same(kOpen, fa.open == fb.open, fa.open ? "open" : "");
  return {score, shared.empty() ? std::string("nothing in common") : fmt::format("{}", fmt::join(shared, ", "))};
}

std::vector<ReplacementCandidate> ObjectRepository::rank(const std::string& missing, const std::vector<ObjectUse>& uses,
                                                         const std::vector<std::pair<std::string, std::string>>& present) const {
  std::vector<ReplacementCandidate> out;
  for (const auto& [object, cls] : present) {
    ReplacementCandidate c{object, cls, true, 1.0, {}};
    const auto [alike, why] = similarity(missing, cls);
    for (const ObjectUse& use : uses) {
      UseJudgement j{use, false, 0.0, false, {}};
      if (const AffordanceEvidence* e = evidence(cls, use)) {
        // The campaigns tried this class in this role: their success rate (Laplace's rule, so that
        // 3 of 3 is less sure than 30 of 30) is the likelihood.
        j.from_campaigns = true;
        j.acceptable = e->successes >= kAcceptable * e->trials;
        j.likelihood = (e->successes + 1.0) / (e->trials + 2.0);
        j.basis = fmt::format("afforded {} as {} in {} of {} campaign trials", use.action, use.role, e->successes, e->trials);
      } else {
        j.acceptable = alike >= kAcceptable;
        j.likelihood = alike;
        j.basis = fmt::format("class similarity {:.2f} to {} ({})", alike, missing, why);
      }
      c.acceptable = c.acceptable && j.acceptable;
      c.likelihood *= j.likelihood;
      c.uses.push_back(std::move(j));
    }
    out.push_back(std::move(c));
  }
  std::stable_sort(out.begin(), out.end(), [](const ReplacementCandidate& a, const ReplacementCandidate& b) {
    return a.acceptable != b.acceptable ? a.acceptable : a.likelihood > b.likelihood;
  });
  return out;
}

}  // namespace lam
