// graintwin cohesion-estimate: the EDEM linear-cohesion energy density C_e that reproduces a
// measured tensile strength through Rumpf's relation (seed Eq. 3 with F = C_e pi r^2, r^2 = 2 R h;
// seed Fig. 4).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>
#include <sstream>

#include "commands.h"
#include "graintwin/core/error.h"
#include "graintwin/core/units.h"
#include "graintwin/sim/contact/cohesion_linear.h"
#include "number_check.h"

namespace graintwin::app {

namespace {

struct CohesionOptions {
  double tensile_kpa = 0;  // measured tensile strength
  double voidage = 0;      // -, bulk voidage at that consolidation
  double diameter_mm = 0;  // particle diameter
  double overlap_um = 0;   // assumed normal overlap h in contact
};

// Inputs too large or too small for double precision give inf or NaN, which JSON cannot hold.
void requireFiniteResult(double ce, double bond) {
  if (std::isfinite(ce) && ce > 0 && std::isfinite(bond) && bond > 0) return;
  std::ostringstream s;
  s << "C_e = " << ce << " J/m^3 and bond force " << bond
    << " N are not both finite positive numbers: --tensile-kpa, --diameter-mm or --overlap-um "
       "is too large or too small";
  GT_INPUT_ERROR(InputLocation{}, s.str());
}

void estimate(const CohesionOptions& o) {
  requireNumber(o.tensile_kpa, "--tensile-kpa", Range::positive());
  requireNumber(o.diameter_mm, "--diameter-mm", Range::positive());
  requireNumber(o.overlap_um, "--overlap-um", Range::positive());
  requireNumber(o.voidage, "--voidage", Range::open(0, 1));
  const double sigma = o.tensile_kpa * units::kPa;
  const double d = o.diameter_mm * units::mm;
  const double h = o.overlap_um * units::um;
  const double ce = sim::cohesionEnergyFromTensileStrength(sigma, o.voidage, d, h);
  const double bond = sim::linearCohesionForce(ce, d / 2, h);
  requireFiniteResult(ce, bond);
  std::printf("{\n  \"cohesion_energy_density_j_m3\": %.6g,\n  \"bond_force_n\": %.6g,\n"
              "  \"tensile_strength_kpa\": %.6g,\n  \"voidage\": %.6g,\n  \"diameter_mm\": %.6g,\n"
              "  \"overlap_um\": %.6g,\n  \"relation\": \"Rumpf: sigma = (1-eps)/eps * F/d^2, "
              "F = C_e pi 2 R h (EDEM linear cohesion, R = d/2)\"\n}\n",
              ce, bond, o.tensile_kpa, o.voidage, o.diameter_mm, o.overlap_um);
}

}  // namespace

void addCohesionCommand(CLI::App& app) {
  auto o = std::make_shared<CohesionOptions>();
  auto* cmd = app.add_subcommand(
      "cohesion-estimate",
      "Print the linear-cohesion energy density C_e [J/m^3] that reproduces a measured tensile "
      "strength (Rumpf's relation, as the seed's Fig. 4)");
  cmd->add_option("--tensile-kpa", o->tensile_kpa, "measured tensile strength [kPa]")->required();
  cmd->add_option("--voidage", o->voidage, "bulk voidage at that consolidation [-]")->required();
  cmd->add_option("--diameter-mm", o->diameter_mm, "particle diameter [mm]")->required();
  cmd->add_option("--overlap-um", o->overlap_um, "normal overlap in contact [um] (seed: 0.1)")->required();
  cmd->callback([o] { estimate(*o); });
}

}  // namespace graintwin::app
