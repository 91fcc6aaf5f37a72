#!/usr/bin/env bash
# `graintwin cohesion-estimate` prints valid JSON or nothing: an input that is not a finite
# positive number, or inputs whose result overflows or underflows double precision, exit with
# code 2 naming the options (never inf or nan in the JSON, exit 0).
source "$(dirname "$0")/cli_expect.sh"
estimate() { "$bin" cohesion-estimate --voidage 0.45 --overlap-um 0.1 "$@"; }
finite="expected a finite number in \(0, inf\)"

refuses "--tensile-kpa inf" "'--tensile-kpa': $finite, found inf" \
  estimate --tensile-kpa inf --diameter-mm 5
refuses "--tensile-kpa nan" "'--tensile-kpa': $finite, found nan" \
  estimate --tensile-kpa nan --diameter-mm 5
refuses "--diameter-mm -1" "'--diameter-mm': $finite, found -1" \
  estimate --tensile-kpa 1 --diameter-mm -1
refuses "--overlap-um inf" "'--overlap-um': $finite" \
  "$bin" cohesion-estimate --tensile-kpa 1 --voidage 0.45 --diameter-mm 5 --overlap-um inf
refuses "--voidage nan" "'--voidage': expected a finite number in \(0, 1\), found nan" \
  "$bin" cohesion-estimate --tensile-kpa 1 --voidage nan --diameter-mm 5 --overlap-um 0.1
refuses "--tensile-kpa 1e308" "C_e = inf J/m\^3 .*--tensile-kpa, --diameter-mm or --overlap-um" \
  estimate --tensile-kpa 1e308 --diameter-mm 5
refuses "--diameter-mm 1e-320" "C_e = -?nan J/m\^3 .*too large or too small" \
  estimate --tensile-kpa 1 --diameter-mm 1e-320
grep -Eq '(inf|nan),?$' "$work/log" && fail "--diameter-mm 1e-320: JSON with inf or nan printed"
accepts "seed inputs" estimate --tensile-kpa 1 --diameter-mm 5
grep -q '"cohesion_energy_density_j_m3": 1.30218e+07,' "$work/log" || fail "seed inputs: C_e"
echo "cohesion-estimate refuses non-finite inputs and results with exit code 2"
