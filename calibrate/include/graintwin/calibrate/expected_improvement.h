// Expected improvement for minimisation (Jones, Schonlau and Welch 1998), in closed form.
#pragma once

namespace graintwin::calibrate {

// E[max(best - F, 0)] for F ~ N(mean, sd^2):
//   (best - mean) Phi(z) + sd phi(z),  z = (best - mean) / sd;  max(best - mean, 0) if sd = 0.
double expectedImprovement(double mean, double sd, double best);

// E[max(best - F, 0)] for F = exp(L) - shift, L ~ N(mean, sd^2) (a GP of ln(F + shift)):
// with K = best + shift > 0 and z = (ln K - mean) / sd, the log-normal "put":
//   K Phi(z) - exp(mean + sd^2 / 2) Phi(z - sd);  max(K - exp(mean), 0) if sd = 0; 0 if K <= 0.
double expectedImprovementLogNormal(double mean, double sd, double best, double shift);

double standardNormalCdf(double z);
double standardNormalPdf(double z);

}  // namespace graintwin::calibrate
