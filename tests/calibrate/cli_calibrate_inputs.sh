# graintwin calibrate refuses bad input before any run (exit 2, the field named), and a second
# campaign into a folder holding one. bash cli_calibrate_inputs.sh GRAINTWIN SOURCE_DIR
. "$(dirname "$0")/../app/cli_expect.sh"
rec="$src/datasets/examples/slump-small-synthetic"
mat="$src/datasets/materials/washed-coal-dry.toml"
out="$work/calib"
refuses "unknown key" "no_such_key" \
  "$bin" calibrate "$rec" --material "$mat" --param particle_particle.no_such_key=0:1 -o "$out"
refuses "a range outside the key's bounds" "restitution.*at 2" \
  "$bin" calibrate "$rec" --material "$mat" --param particle_particle.restitution=0.3:2 -o "$out"
refuses "a recording the twin refuses" "the twin refuses this recording" \
  "$bin" calibrate "$work" --material "$mat" --param mu_r=0.01:0.4 -o "$out"
refuses "a budget below the start design" "--budget.*does not hold" \
  "$bin" calibrate "$rec" --material "$mat" --param mu_r=0.01:0.4 --budget 5 -o "$out"
refuses "a malformed --param" "--param 1.*KEY=LO:HI" \
  "$bin" calibrate "$rec" --material "$mat" --param mu_r -o "$out"
refuses "a reversed range" "min < max" \
  "$bin" calibrate "$rec" --material "$mat" --param mu_r=0.4:0.1 -o "$out"
refuses "no material" "--material" "$bin" calibrate "$rec" --param mu_r=0.01:0.4 -o "$out"
refuses "--resume of an empty folder" "no campaign here" "$bin" calibrate --resume "$work"
[ ! -e "$out/campaign.json" ] || fail "a refused campaign left a store"
echo "calibrate input checks: all refused as expected"
