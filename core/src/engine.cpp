#include "lam/core/engine.hpp"

#include <cctype>

#include <fmt/format.h>

namespace lam {

std::string_view engine_state_name(EngineState state) {
  switch (state) {
    case EngineState::Initialize: return "Initialize";
    case EngineState::CheckInitialRelations: return "CheckInitialRelations";
    case EngineState::GoToNextColumn: return "GoToNextColumn";
    case EngineState::SelectPrimitive: return "SelectPrimitive";
    case EngineState::ExecutePrimitive: return "ExecutePrimitive";
    case EngineState::Settle: return "Settle";
    case EngineState::Error: return "Error";
    case EngineState::EvaluateRelations: return "EvaluateRelations";
    case EngineState::Failure: return "Failure";
    case EngineState::Success: return "Success";
  }
  return "?";
}

ActionExecutor::ActionExecutor(const ActionDef& action, ExecutionWorld& world, EngineConfig config)
    : action_(action), world_(world), config_(config) {
  for (const SecRow& r : action_.sec.rows()) observed_.pairs.push_back(r.pair);
  column_entered_.assign(action_.sec.columns(), std::string::npos);
}

const PrimitiveCall* ActionExecutor::current_primitive() const {
  if (state_ != EngineState::ExecutePrimitive || column_ >= action_.steps.size()) return nullptr;
  const auto& step = action_.steps[column_];
  return primitive_ < step.size() ? &step[primitive_] : nullptr;
}

void ActionExecutor::observe(const std::vector<Rel>& u) { observed_.samples.push_back(u); }

bool ActionExecutor::matches_column(const std::vector<Rel>& u, std::size_t column) const {
  const std::vector<Rel> expected = action_.sec.column(column);
  for (std::size_t r = 0; r < expected.size() && r < u.size(); ++r) {
    if (!matches(expected[r], u[r])) return false;
  }
  return true;
}

/// The first row whose observed value does not fit column `column`, as a sentence.
std::string ActionExecutor::mismatch(const std::vector<Rel>& u, std::size_t column) const {
  const std::vector<Rel> expected = action_.sec.column(column);
  for (std::size_t r = 0; r < expected.size() && r < u.size(); ++r) {
    if (matches(expected[r], u[r])) continue;
    const std::string why = world_.explain(r);
    return fmt::format("relation '{}' is {}, column {} expects {}{}", to_string(action_.sec.rows()[r].pair),
                       to_char(u[r]), column + 1, to_char(expected[r]), why.empty() ? "" : " (" + why + ")");
  }
  return {};
}

std::optional<std::string> ActionExecutor::unexpected_change(const std::vector<Rel>& u) const {
  const std::vector<Rel> now = action_.sec.column(column_);
  const std::vector<Rel> next = action_.sec.column(column_ + 1);
  for (std::size_t r = 0; r < now.size() && r < u.size(); ++r) {
    const SecRow& row = action_.sec.rows()[r];
    const auto why = [&] {
      const std::string s = world_.explain(r);
      return s.empty() ? s : " (" + s + ")";
    };
    if (row.type() == RowType::constant && !matches(now[r], u[r]))
      return fmt::format("constant relation '{}' changed to {} in column {} (expected {}){}", to_string(row.pair),
                         to_char(u[r]), column_ + 1, to_char(now[r]), why());
    if (!matches(now[r], u[r]) && !matches(next[r], u[r]))
      return fmt::format("relation '{}' changed to {} in column {}: column {} expects {} and column {} expects {}{}",
                         to_string(row.pair), to_char(u[r]), column_ + 1, column_ + 1, to_char(now[r]),
                         column_ + 2, to_char(next[r]), why());
  }
  return std::nullopt;
}

namespace {
/// Whether two causes say the same but for their figures ("box1 is 3.7 cm …", "… 3.9 cm …").
bool same_but_numbers(const std::string& a, const std::string& b) {
  const auto words = [](std::string s) {
    std::erase_if(s, [](char c) { return std::isdigit(static_cast<unsigned char>(c)) || c == '.'; });
    return s;
  };
  return words(a) == words(b);
}
}  // namespace

void ActionExecutor::fail(std::string reason) {
  if (primitive_running_) world_.stop_primitive();
  primitive_running_ = false;
  failure_ = "action " + action_.id + ": " + std::move(reason);
  state_ = EngineState::Failure;
}

void ActionExecutor::error(std::string cause) {
  if (primitive_running_) world_.stop_primitive();
  primitive_running_ = false;
  pending_cause_ = std::move(cause);
  error_column_ = static_cast<int>(column_) + 1;
  if (static_cast<int>(recoveries_.size()) >= config_.max_retries) {
    // The first try's cause, where it differs, often says why (a blade that never met the
    // board) better than the last, which may be what the retries did (the knife sawn loose).
    if (!recoveries_.empty() && !same_but_numbers(recoveries_.front().cause, pending_cause_))
      fail(fmt::format("{} (after {} recoveries; the first try failed: {})", pending_cause_, recoveries_.size(),
                       recoveries_.front().cause));
    else
      fail(fmt::format("{} (after {} recoveries)", pending_cause_, recoveries_.size()));
    return;
  }
  // Open the hand unless it still holds what it should (thesis 4.1, Figures 4.1–4.4).
  const int handled = action_.sec.find({Role::manipulator, action_.handled()});
  const std::vector<Rel> u = world_.relations();
  const bool holding = handled >= 0 && static_cast<std::size_t>(handled) < u.size() && u[handled] == Rel::T;
  world_.start_recovery(!holding);
  state_ = EngineState::Error;
}

void ActionExecutor::tick(double dt) {
  switch (state_) {
    case EngineState::Initialize:
      column_ = 0;
      primitive_ = 0;
      state_ = EngineState::CheckInitialRelations;
      [[fallthrough]];
    case EngineState::CheckInitialRelations: {
      const std::vector<Rel> u = world_.relations();
      if (!column_entered_.empty()) column_entered_[0] = observed_.samples.size();
      observe(u);
      if (!matches_column(u, 0)) {
        fail("the scene does not match the first column: " + mismatch(u, 0));
        return;
      }
      state_ = EngineState::SelectPrimitive;
      world_.enter_column(1);
      return;
    }
    case EngineState::GoToNextColumn:
      ++column_;
      primitive_ = 0;
      // The sample that matched this column is the last one observed.
      if (column_ < column_entered_.size() && column_entered_[column_] == std::string::npos)
        column_entered_[column_] = observed_.samples.empty() ? 0 : observed_.samples.size() - 1;
      state_ = column_ + 1 >= action_.sec.columns() ? EngineState::Success : EngineState::SelectPrimitive;
      world_.enter_column(static_cast<int>(column_) + 1);
      return;
    case EngineState::SelectPrimitive: {
      const auto& step = action_.steps[column_];
      if (primitive_ >= step.size()) {
        const std::vector<Rel> u = world_.relations();
        error(fmt::format("the primitives of column {} ended before the relations reached column {}: {}",
                          column_ + 1, column_ + 2, mismatch(u, column_ + 1)));
        return;
      }
      world_.start_primitive(step[primitive_]);
      primitive_running_ = true;
      state_ = EngineState::ExecutePrimitive;
      return;
    }
    case EngineState::ExecutePrimitive: {
      const PrimitiveStatus status = world_.tick_primitive(dt);
      const std::vector<Rel> u = world_.relations();
      observe(u);
      if (matches_column(u, column_ + 1)) {
        // Reached too early: an unexpected change (thesis 4.1), whatever the column after says.
        if (auto why = world_.primitive_unfinished()) {
          error(fmt::format("the relations reached column {} before {} was done: {}", column_ + 2,
                            action_.steps[column_][primitive_].name, *why));
          return;
        }
        if (column_ + 2 == action_.sec.columns() && config_.settle_time > 0) {
          // The last column: the step that reached it goes on (the hand opening on, the arm
          // moving away) while the end state is watched.
          settle_step_ = column_;
          ++column_;
          if (column_entered_[column_] == std::string::npos) column_entered_[column_] = observed_.samples.size() - 1;
          world_.enter_column(static_cast<int>(column_) + 1);
          settle_left_ = config_.settle_time;
          world_.start_settling();
          primitive_running_ = status.kind == PrimitiveStatus::Kind::running;
          if (!primitive_running_) world_.stop_primitive();
          state_ = EngineState::Settle;
          return;
        }
        world_.stop_primitive();  // the relations are there: end the primitive at once
        primitive_running_ = false;
        state_ = EngineState::GoToNextColumn;
        return;
      }
      if (auto change = unexpected_change(u)) {
        error(*change);
        return;
      }
      if (status.kind == PrimitiveStatus::Kind::failed && status.permanent) {
        fail(fmt::format("column {}: {} (not retried: trying again cannot change that)", column_ + 1, status.reason));
      } else if (status.kind == PrimitiveStatus::Kind::failed) {
        error(fmt::format("{} failed in column {}: {}", action_.steps[column_][primitive_].name, column_ + 1,
                          status.reason));
      } else if (status.kind == PrimitiveStatus::Kind::done) {
        primitive_running_ = false;
        ++primitive_;
        state_ = EngineState::SelectPrimitive;
      }
      return;
    }
    case EngineState::Settle: {
      if (!primitive_running_ && settle_step_ < action_.steps.size() && ++primitive_ < action_.steps[settle_step_].size()) {
        world_.start_primitive(action_.steps[settle_step_][primitive_]);
        primitive_running_ = true;
      }
      if (primitive_running_) {
        if (world_.tick_primitive(dt).kind != PrimitiveStatus::Kind::running) {
          world_.stop_primitive();
          primitive_running_ = false;
        }
      } else {
        world_.idle(dt);
      }
      // The objects' relations must hold; the hand's may change as it lets go and moves away, and
      // are not part of the record from here on.
      std::vector<Rel> u = world_.relations();
      const std::vector<Rel> expected = action_.sec.column(column_);
      const std::vector<Rel>& reached = observed_.samples.back();
      for (std::size_t r = 0; r < u.size() && r < reached.size(); ++r)
        if (action_.sec.rows()[r].pair.involves(Role::manipulator)) u[r] = reached[r];
      observe(u);
      for (std::size_t r = 0; r < expected.size() && r < u.size(); ++r) {
        const RolePair& pair = action_.sec.rows()[r].pair;
        if (pair.involves(Role::manipulator) || matches(expected[r], u[r])) continue;
        const std::string why = world_.explain(r);
        fail(fmt::format("the end state did not hold: within {} s of reaching column {}, relation '{}' became {} "
                         "(column {} expects {}){}",
                         config_.settle_time, column_ + 1, to_string(pair), to_char(u[r]), column_ + 1,
                         to_char(expected[r]), why.empty() ? "" : " (" + why + ")"));
        return;
      }
      settle_left_ -= dt;
      if (settle_left_ > 1e-9) return;
      if (primitive_running_) world_.stop_primitive();
      primitive_running_ = false;
      state_ = EngineState::Success;
      return;
    }
    case EngineState::Error:
      if (!world_.tick_recovery(dt)) return;
      world_.reperceive();
      state_ = EngineState::EvaluateRelations;
      return;
    case EngineState::EvaluateRelations: {
      // Resume from the last known state: the latest column up to the one that failed that the
      // new relations match (columns repeat, e.g. a tool held before and after its use); failing
      // that, a later column (the scene moved on by itself).
      const std::vector<Rel> u = world_.relations();
      std::vector<std::size_t> order;
      for (std::size_t c = column_ + 1; c-- > 0;) order.push_back(c);
      for (std::size_t c = column_ + 1; c < action_.sec.columns(); ++c) order.push_back(c);
      for (std::size_t c : order) {
        if (!matches_column(u, c)) continue;
        recoveries_.push_back({error_column_, pending_cause_, static_cast<int>(c) + 1});
        // Resume the record where this column was first reached (columns after it are to come).
        if (column_entered_[c] != std::string::npos) {
          observed_.samples.resize(column_entered_[c]);
          for (std::size_t later = c; later < column_entered_.size(); ++later) column_entered_[later] = std::string::npos;
        }
        column_entered_[c] = observed_.samples.size();
        observe(u);
        column_ = c;
        primitive_ = 0;
        const bool last = c + 1 == action_.sec.columns();
        state_ = !last ? EngineState::SelectPrimitive : config_.settle_time > 0 ? EngineState::Settle : EngineState::Success;
        settle_left_ = config_.settle_time;
        settle_step_ = action_.steps.size();  // resumed at the end: nothing more to run
        world_.enter_column(static_cast<int>(c) + 1);
        if (last && config_.settle_time > 0) world_.start_settling();
        return;
      }
      observe(u);
      fail(fmt::format("{}; after the recovery the relations match no column ({})", pending_cause_,
                       mismatch(u, column_)));
      return;
    }
    case EngineState::Failure:
    case EngineState::Success:
      return;
  }
}

}  // namespace lam
