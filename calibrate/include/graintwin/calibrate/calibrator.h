// The calibration loop's ask/tell object (after Optuna's sampler): what a campaign calls.
//
//   Calibrator c(space, targets, seed);
//   while (budget left && !c.converged(0.1)) {
//     for (auto& x : c.ask(workers)) run the simulation at x;     // parameter values
//     c.tell({x, observables}) for each finished run;
//   }
//   Posterior p = c.posterior();  auto verdicts = c.verdicts(p);
//
// ask is a pure function of the runs told so far (in order), the points still pending and the
// seed: a campaign that replays its store after a crash, or hands the same batches to MPI ranks
// instead of local processes, gets the same proposals. The first designSize proposals are the
// space-filling design (scrambled Sobol' or a maximin Latin hypercube); after it, batches of
// expected improvement on a GP of ln(misfit + shift) (acquisition.h). The posterior uses one GP
// per observable (posterior.h).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <vector>

#include "graintwin/calibrate/acquisition.h"
#include "graintwin/calibrate/gaussian_process.h"
#include "graintwin/calibrate/identifiability.h"
#include "graintwin/calibrate/objective.h"
#include "graintwin/calibrate/parameter_space.h"
#include "graintwin/calibrate/posterior.h"

namespace graintwin::calibrate {

struct Run {
  Eigen::VectorXd parameters;   // values, in each parameter's unit, inside its range
  Eigen::VectorXd observables;  // one per target, in the target's unit
};

enum class DesignKind { sobol, maximinLatinHypercube };

struct CalibratorOptions {
  int designSize = 0;  // 0: the smallest power of two >= 3 d + 1, at least 4
  DesignKind design = DesignKind::sobol;
  GpOptions observableGp{.mean = MeanFunction::linear};  // constant while runs <= d + 2
  GpOptions misfitGp{};
  AcquisitionOptions acquisition{};
  SamplerOptions sampler{};
};

class Calibrator {
 public:
  // Throws InputError for invalid targets (objective.h), more than 16 parameters or a design
  // smaller than 2.
  Calibrator(ParameterSpace space, std::vector<Target> targets, std::uint64_t seed,
             CalibratorOptions options = {});

  // Records a finished run. Throws InputError when its sizes do not match, a value is outside
  // its parameter's range, or an observable is not finite (naming it).
  void tell(const Run& run);

  // The next `count` parameter sets (values). `pending`: sets handed out and not yet told.
  std::vector<Eigen::VectorXd> ask(int count,
                                   const std::vector<Eigen::VectorXd>& pending = {}) const;

  // The largest expected improvement of the misfit left (misfit units); +infinity while the
  // design is unfinished.
  double expectedImprovementLeft() const;
  // The stopping rule: expectedImprovementLeft() < fraction * misfitScatter(targets), and at
  // least max(2, d) runs after the design (the design alone has not seen the optimum's
  // neighbourhood, and its surrogates are too unsure there for a posterior).
  bool converged(double fraction) const;

  // Needs at least designSize runs.
  Posterior posterior() const;
  // The verdicts at the posterior's median; candidates: other observables' sensitivities.
  std::vector<Verdict> verdicts(const Posterior& posterior,
                                const Sensitivities& candidates = {}) const;

  // One GP per target, fitted to the runs; targets sharing an observable share the pointer.
  std::vector<std::shared_ptr<const GaussianProcess>> observableSurrogates() const;
  GaussianProcess misfitSurrogate() const;

  const ParameterSpace& space() const { return space_; }
  const std::vector<Target>& targets() const { return targets_; }
  const std::vector<Run>& runs() const { return runs_; }
  int designSize() const { return designSize_; }

 private:
  Eigen::MatrixXd unitInputs() const;
  Eigen::MatrixXd pendingUnits(const std::vector<Eigen::VectorXd>& pending) const;

  ParameterSpace space_;
  std::vector<Target> targets_;
  std::uint64_t seed_;
  CalibratorOptions options_;
  int designSize_;
  Eigen::MatrixXd design_;  // designSize x d, unit cube
  std::vector<Run> runs_;
};

}  // namespace graintwin::calibrate
