#include "solvers/mmas_ls/operators/relocate.h"

namespace uavcover::mmas_ls {

void Relocate::apply(Plan& plan, const Move& move) const {
  const NodeIndex u = plan.route(move.from)[static_cast<std::size_t>(move.index)];
  plan.erase(move.from, move.index);
  plan.insert(move.to, move.gap, u);
}

}  // namespace uavcover::mmas_ls
