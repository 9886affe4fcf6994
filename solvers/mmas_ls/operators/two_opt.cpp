#include "solvers/mmas_ls/operators/two_opt.h"

#include "solvers/mmas_ls/operators/reversal.h"

namespace uavcover::mmas_ls {

void TwoOpt::apply(Plan& plan, const Move& move) const { plan.reverse(move.route, move.first, move.last); }

}  // namespace uavcover::mmas_ls
