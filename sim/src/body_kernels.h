// Private to sim/: the clump bodies' kernels over a run of bodies, the drift and the finish (the
// torque into the body frame, the final kick), in lanes (body_lanes.h) at a lane width chosen
// when the program starts: a baseline build, which runs on any x86-64, takes 4 lanes where the
// processor has AVX2 and 8 where it has AVX-512F (clumps10k: the drift 17 % of the run on 2
// lanes, 11 % on 8 with the bodies' columns). The kernels are compiled without fused
// multiply-add (sim/CMakeLists.txt), so every width computes the same bits and the choice
// changes the speed only (tests/sim/test_body_kernels.cpp runs each width against one body at a
// time). A native build takes its own widths at compile time: 4 lanes with AVX, 8 with AVX-512F.
#pragma once

#include <cstdint>
#include <vector>

#include "graintwin/sim/clump_bodies.h"

namespace graintwin::sim {

// Lane widths this build can run on this processor: 1 (one body at a time), the build's own
// pack, then the wider ones the processor has.
std::vector<int> availableBodyLaneWidths();
// The widest of them: what the simulation uses.
int bodyLaneWidth();

// Bodies [first, last): the first half kick and the drift, leaving in B.velocity and B.omega the
// predicted full-step velocities the members take for the contact law; in lanes of `width`, one
// of availableBodyLaneWidths().
void driftBodies(ClumpBodies& B, std::int32_t first, std::int32_t last, double dt, int width);
// Bodies [first, last) whose force and torque are complete: the torque in the body frame, and
// with `kick` the final half kick and the full-step angular velocity; in lanes of `width`.
void finishBodies(ClumpBodies& B, std::int32_t first, std::int32_t last, double dt, bool kick,
                  int width);

}  // namespace graintwin::sim
