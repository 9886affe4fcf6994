#include "solvers/mmas_ls/operators/operator.h"

namespace uavcover::mmas_ls {

bool improves(const Delta& delta) {
  if (delta.score != 0) return delta.score > 0;
  return delta.distance < -kDistanceTieTolerance;
}

bool preferred(const Delta& a, const Delta& b) {
  return is_better(Objective{a.score, a.distance}, Objective{b.score, b.distance});
}

}  // namespace uavcover::mmas_ls
