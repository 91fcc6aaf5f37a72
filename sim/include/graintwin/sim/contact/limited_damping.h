// Hertz-Mindlin with the normal force limited at zero (LIGGGHTS `limitForce`, LAMMPS
// `limit_damping`): the damping then never pulls the surfaces together, and the contact ends
// when the force reaches zero, so a damping ratio of dampingRatio(e) rebounds above e (0.550 at
// e 0.5, 0.253 at e 0.1). These functions calibrate the damping ratio of the limited law so that
// its restitution is the input e again, at every impact speed (the law is self-similar in it).
#pragma once

namespace graintwin::sim {

// Restitution coefficient of a normal Hertz impact with damping ratio `beta` (<= 0) whose total
// normal force is limited at zero: the dimensionless motion x'' = -max(x^1.5 + sqrt(5) |beta|
// x^0.25 x', 0) from x = 0, x' = 1, integrated to the end of the contact.
double limitedHertzRestitution(double beta);

// The damping ratio (<= 0) with which the limited law rebounds at `restitution` in (0, 1]; 0 at
// 1. Accurate to 1e-7 in the restitution it gives (limitedHertzRestitution is good to 1e-8).
double limitedDampingRatio(double restitution);

}  // namespace graintwin::sim
