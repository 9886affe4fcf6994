#pragma once
// What every local-search operator offers, in the spirit of PyVRP's LocalSearchOperator: a `Move`
// type of its own (only the fields that operator reads), name(), evaluate(plan, move) — the exact
// (score, distance) change the move would make, or nothing when it does not apply or breaks the
// flight range — and apply(plan, move). Operators hold no search state: which moves to try and in
// what order is the local-search driver's business (solvers/mmas_ls/local_search.*).
#include <concepts>
#include <optional>

#include "models/types.h"
#include "solvers/routes/plan.h"

namespace uavcover::mmas_ls {

using routes::Plan;

struct Delta {
  Score score = 0;
  Distance distance = 0.0;
};
// More score, or the same score and shorter (beyond the tie tolerance).
inline bool improves(const Delta& delta) {
  if (delta.score != 0) return delta.score > 0;
  return delta.distance < -kDistanceTieTolerance;
}
// Delta a is preferred to delta b.
inline bool preferred(const Delta& a, const Delta& b) {
  return is_better(Objective{a.score, a.distance}, Objective{b.score, b.distance});
}

template <class Operator>
concept LocalSearchOperator = requires(const Operator& op, const Plan& plan, Plan& edited,
                                       const typename Operator::Move& move) {
  { op.name() } -> std::convertible_to<const char*>;
  { op.evaluate(plan, move) } -> std::same_as<std::optional<Delta>>;
  op.apply(edited, move);
};

}  // namespace uavcover::mmas_ls
