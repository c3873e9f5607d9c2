#include "cohort/mlab/advise/rule_base.hpp"

#include <algorithm>

namespace cohort::mlab::advise {

double evaluate(const RuleBase& base, int index, const double (&keys)[6], Architecture architecture) {
  const Expr& e = base.exprs[static_cast<std::size_t>(index)];
  auto l = [&] { return evaluate(base, e.lhs, keys, architecture); };
  auto r = [&] { return evaluate(base, e.rhs, keys, architecture); };
  auto truth = [](bool b) { return b ? 1.0 : 0.0; };
  switch (e.op) {
    case Expr::Op::number:
    case Expr::Op::boolean: return e.number;
    case Expr::Op::key: return keys[static_cast<std::size_t>(e.key)];
    case Expr::Op::architecture_is: return truth((architecture == e.architecture) != e.negated);
    case Expr::Op::negate: return -l();
    case Expr::Op::logical_not: return truth(l() == 0.0);
    case Expr::Op::add: return l() + r();
    case Expr::Op::subtract: return l() - r();
    case Expr::Op::multiply: return l() * r();
    case Expr::Op::divide: return l() / r();
    case Expr::Op::min: return std::min(l(), r());
    case Expr::Op::max: return std::max(l(), r());
    case Expr::Op::less: return truth(l() < r());
    case Expr::Op::less_equal: return truth(l() <= r());
    case Expr::Op::greater: return truth(l() > r());
    case Expr::Op::greater_equal: return truth(l() >= r());
    case Expr::Op::equal: return truth(l() == r());
    case Expr::Op::not_equal: return truth(l() != r());
    case Expr::Op::logical_and: return truth(l() != 0.0 && r() != 0.0);
    case Expr::Op::logical_or: return truth(l() != 0.0 || r() != 0.0);
  }
  return 0.0;
}

}  // namespace cohort::mlab::advise
