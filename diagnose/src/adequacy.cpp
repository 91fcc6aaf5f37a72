#include "graintwin/diagnose/adequacy.h"

#include <sstream>

#include "graintwin/core/error.h"
#include "graintwin/diagnose/chi_square.h"

namespace graintwin::diagnose {

Adequacy testAdequacy(const std::vector<Residual>& residuals, double alpha) {
  GT_ASSERT(alpha > 0 && alpha < 1);
  Adequacy a;
  a.alpha = alpha;
  a.dof = static_cast<int>(residuals.size());
  a.chi_square = gap(residuals);
  a.p_value = a.dof > 0 ? chiSquareSurvival(a.chi_square, a.dof) : 1.0;
  a.adequate = a.p_value >= alpha;
  std::ostringstream s;
  s.precision(3);
  s << "chi-square " << a.chi_square << " on " << a.dof
    << " normalised residuals, p = " << a.p_value << ": ";
  if (a.dof == 0)
    s << "no observable to test; no missing effect can be shown";
  else if (a.adequate)
    s << "within the measurement uncertainty and the run-to-run scatter: no missing effect";
  else
    s << "larger than the measurement uncertainty and the run-to-run scatter explain (p < " << alpha
      << "): the model misses something";
  a.text = s.str();
  return a;
}

}  // namespace graintwin::diagnose
