#include "graintwin/calibrate/identifiability.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "graintwin/core/error.h"

namespace graintwin::calibrate {
namespace {

std::string number(double x, const char* format = "%.3g") {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, format, x);
  return buffer;
}

// "name" for a linear parameter, "ln(name)" for a log one.
std::string termName(const Parameter& p) {
  return p.scale == Scale::log ? "ln(" + p.name + ")" : p.name;
}

// d u_j / d x_j's inverse: the width of parameter j's range in its own unit (or in ln x).
double rangeWidth(const Parameter& p) {
  return p.scale == Scale::log ? std::log(p.hi / p.lo) : p.hi - p.lo;
}

// The unit-cube combination w . u = const stated in the parameters' own units:
// u_j = (x_j - lo_j) / (hi_j - lo_j) (or of ln x_j), normalised to the first coefficient 1.
std::string combinationText(const ParameterSpace& space, const std::vector<int>& indices,
                            const Eigen::VectorXd& w) {
  std::vector<double> c;
  for (size_t k = 0; k < indices.size(); ++k)
    c.push_back(w[static_cast<Eigen::Index>(k)] / rangeWidth(space.parameter(indices[k])));
  std::string text = termName(space.parameter(indices[0]));
  for (size_t k = 1; k < indices.size(); ++k) {
    const double ratio = c[k] / c[0];
    text += (ratio < 0 ? " - " : " + ") + number(std::abs(ratio)) + " " +
            termName(space.parameter(indices[k]));
  }
  return text + " = const";
}

Eigen::VectorXd embedded(const Eigen::VectorXd& r, const std::vector<int>& indices, int d) {
  Eigen::VectorXd v = Eigen::VectorXd::Zero(d);
  for (size_t k = 0; k < indices.size(); ++k) v[indices[k]] = r[static_cast<Eigen::Index>(k)];
  return v;
}

// "angle 1 : 1.28, height 1 : 1.31": each observable's d/dx_a : d/dx_b, in the parameters'
// own units (per ln x for a log parameter), as the combination is stated.
std::string ratiosText(const ParameterSpace& space, const Sensitivities& s,
                       const std::vector<int>& pair) {
  std::string text;
  const double widthA = rangeWidth(space.parameter(pair[0]));
  const double widthB = rangeWidth(space.parameter(pair[1]));
  for (Eigen::Index i = 0; i < s.jacobian.rows(); ++i) {
    const double a = s.jacobian(i, pair[0]) / widthA, b = s.jacobian(i, pair[1]) / widthB;
    if (!text.empty()) text += ", ";
    text += s.observables[static_cast<size_t>(i)] + " " +
            (std::abs(a) > 1e-12 * std::abs(b) ? "1 : " + number(b / a) : "0 : 1");
  }
  return text;
}

std::vector<std::string> separatingCandidates(const Sensitivities& candidates,
                                              const Eigen::VectorXd& freeDirection, double share) {
  std::vector<std::string> names;
  for (Eigen::Index i = 0; i < candidates.jacobian.rows(); ++i) {
    const Eigen::VectorXd s = candidates.jacobian.row(i).transpose();
    if (s.norm() > 0.0 && std::abs(s.dot(freeDirection)) / s.norm() > share)
      names.push_back(candidates.observables[static_cast<size_t>(i)]);
  }
  return names;
}

std::string separationText(const std::vector<std::string>& names) {
  if (names.empty())
    return "an observable sensitive to one but not the other (another rig) would separate them";
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  return "of the candidate observables, " + list + " would separate them";
}

Verdict pairVerdict(const ParameterSpace& space, const Posterior& post, const Sensitivities& s,
                    const Sensitivities& candidates, int a, int b,
                    const IdentifiabilityOptions& o) {
  Verdict v;
  v.kind = VerdictKind::correlatedPair;
  v.parameters = {a, b};
  v.correlation = post.correlation(a, b);
  Eigen::Matrix2d c;
  c << post.covarianceUnit(a, a), post.covarianceUnit(a, b), post.covarianceUnit(b, a),
      post.covarianceUnit(b, b);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(c);  // ascending eigenvalues
  v.freeDirection = embedded(eigen.eigenvectors().col(1), v.parameters, space.dimension());
  v.separatingCandidates = separatingCandidates(candidates, v.freeDirection, o.separatingShare);
  const std::string& na = space.parameter(a).name;
  const std::string& nb = space.parameter(b).name;
  v.text = na + " and " + nb +
           " are not separately identifiable from these observables: correlation " +
           number(v.correlation, "%.2f") + " along " +
           combinationText(space, v.parameters, eigen.eigenvectors().col(0)) +
           (s.jacobian.rows() > 0
                ? "; the observables move them in nearly the same ratio (d/d" +
                      termName(space.parameter(a)) + " : d/d" + termName(space.parameter(b)) +
                      " = " + ratiosText(space, s, v.parameters) + ")"
                : std::string()) +
           "; " + separationText(v.separatingCandidates);
  return v;
}

// The cube's chord through its centre along the unit vector v: 1 / max_j |v_j|.
double chordLength(const Eigen::VectorXd& v) {
  return 1.0 / v.cwiseAbs().maxCoeff();
}

// The covariance's longest axis, when it is a ridge no flagged pair explains.
std::optional<Verdict> ridgeVerdict(const ParameterSpace& space, const Posterior& posterior,
                                    const Sensitivities& candidates,
                                    const std::vector<bool>& inFlaggedPair,
                                    const IdentifiabilityOptions& o) {
  const int d = space.dimension();
  if (d < 2) return std::nullopt;
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(posterior.covarianceUnit);
  const Eigen::VectorXd values = eigen.eigenvalues().cwiseMax(1e-300);
  const Eigen::VectorXd v = eigen.eigenvectors().col(d - 1);
  const double extent = 2.0 * 1.96 * std::sqrt(values[d - 1]);
  std::vector<int> involved;
  for (int j = 0; j < d; ++j)
    if (std::abs(v[j]) > 0.3) involved.push_back(j);
  bool explained = involved.size() <= 2;
  for (int j : involved) explained = explained && inFlaggedPair[static_cast<size_t>(j)];
  if (!(values[d - 1] > o.ridgeRatio * values[0] && extent > o.ridgeFraction * chordLength(v) &&
        involved.size() >= 2 && !explained))
    return std::nullopt;
  Verdict r;
  r.kind = VerdictKind::ridge;
  r.parameters = involved;
  r.freeDirection = v;
  r.separatingCandidates = separatingCandidates(candidates, v, o.separatingShare);
  std::string names;
  for (int j : involved) names += (names.empty() ? "" : ", ") + space.parameter(j).name;
  r.text = "the posterior has a ridge: " + names +
           " can move together along one direction (its 95 % extent " +
           number(100.0 * extent / chordLength(v), "%.0f") + " % of the range there, sd ratio " +
           number(std::sqrt(values[d - 1] / values[0])) +
           " to the best-determined direction) without changing the fit; " +
           separationText(r.separatingCandidates);
  return r;
}

// Parameter j, when its 95 % interval covers most of its range.
std::optional<Verdict> unconstrainedVerdict(const ParameterSpace& space, const Posterior& posterior,
                                            const Sensitivities& candidates, int j,
                                            const IdentifiabilityOptions& o) {
  const ParameterEstimate& e = posterior.parameters[static_cast<size_t>(j)];
  const double width = space.toUnit(j, e.hi95) - space.toUnit(j, e.lo95);
  if (!(width > o.unconstrainedFraction)) return std::nullopt;
  Verdict u;
  u.kind = VerdictKind::unconstrained;
  u.parameters = {j};
  u.freeDirection = Eigen::VectorXd::Unit(space.dimension(), j);
  u.separatingCandidates = separatingCandidates(candidates, u.freeDirection, o.separatingShare);
  u.text = space.parameter(j).name +
           " is not constrained by these observables: its 95 % interval " + number(e.lo95) +
           " to " + number(e.hi95) + " spans " + number(100.0 * width, "%.0f") +
           " % of its range; " + separationText(u.separatingCandidates);
  return u;
}

}  // namespace

Sensitivities sensitivitiesAt(const std::vector<const Surrogate*>& surrogates,
                              const std::vector<Target>& targets, const Eigen::VectorXd& unit) {
  GT_ASSERT(surrogates.size() == targets.size());
  Sensitivities s;
  std::vector<Eigen::VectorXd> rows;
  for (size_t i = 0; i < targets.size(); ++i) {
    const auto first = surrogates.begin() + static_cast<long>(i);
    if (std::find(surrogates.begin(), first, surrogates[i]) != first) continue;  // shared: once
    s.observables.push_back(targets[i].observable.empty() ? targets[i].name
                                                          : targets[i].observable);
    rows.push_back(surrogates[i]->meanGradient(unit) / std::sqrt(totalVariance(targets[i])));
  }
  s.jacobian.resize(static_cast<Eigen::Index>(rows.size()), unit.size());
  for (size_t r = 0; r < rows.size(); ++r)
    s.jacobian.row(static_cast<Eigen::Index>(r)) = rows[r].transpose();
  return s;
}

std::vector<Verdict> identifiabilityVerdicts(const ParameterSpace& space,
                                             const Posterior& posterior,
                                             const Sensitivities& sensitivities,
                                             const Sensitivities& candidates,
                                             const IdentifiabilityOptions& o) {
  const int d = space.dimension();
  std::vector<Verdict> verdicts;
  std::vector<bool> inFlaggedPair(static_cast<size_t>(d), false);
  for (int a = 0; a < d; ++a)
    for (int b = a + 1; b < d; ++b)
      if (std::abs(posterior.correlation(a, b)) > o.correlationLimit) {
        verdicts.push_back(pairVerdict(space, posterior, sensitivities, candidates, a, b, o));
        inFlaggedPair[static_cast<size_t>(a)] = inFlaggedPair[static_cast<size_t>(b)] = true;
      }
  if (auto ridge = ridgeVerdict(space, posterior, candidates, inFlaggedPair, o))
    verdicts.push_back(std::move(*ridge));
  for (int j = 0; j < d; ++j)
    if (auto free = unconstrainedVerdict(space, posterior, candidates, j, o))
      verdicts.push_back(std::move(*free));
  return verdicts;
}

}  // namespace graintwin::calibrate
