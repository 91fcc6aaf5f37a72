# graintwin diagnose refuses bad input before any run (exit 2, the field named), and a second
# diagnosis into a folder holding one. bash cli_diagnose_inputs.sh GRAINTWIN SOURCE_DIR
. "$(dirname "$0")/../app/cli_expect.sh"
rec="$src/datasets/examples/slump-small-synthetic"
mat="$src/datasets/materials/washed-coal-dry.toml"
out="$work/diag"
refuses "no material" "--material" "$bin" diagnose "$rec" -o "$out"
refuses "no recording" "RECORDING" "$bin" diagnose --material "$mat" -o "$out"
refuses "no output" "give -o DIAG_DIR" "$bin" diagnose "$rec" --material "$mat"
refuses "a recording the twin refuses" "the twin refuses this recording" \
  "$bin" diagnose "$work" --material "$mat" -o "$out"
refuses "unknown key" "no_such_key" \
  "$bin" diagnose "$rec" --material "$mat" --param particle_particle.no_such_key=0:1 -o "$out"
refuses "a malformed --param" "--param 1.*KEY=LO:HI" \
  "$bin" diagnose "$rec" --material "$mat" --param mu_r -o "$out"
refuses "a budget too small for the campaigns" "--budget.*does not hold" \
  "$bin" diagnose "$rec" --material "$mat" --budget 20 -o "$out"
refuses "an adequacy level out of range" "--alpha.*\(0, 0.5\)" \
  "$bin" diagnose "$rec" --material "$mat" --alpha 0.7 -o "$out"
refuses "candidates out of range" "--candidates" \
  "$bin" diagnose "$rec" --material "$mat" --candidates 0 -o "$out"
refuses "--resume of an empty folder" "no diagnosis here" "$bin" diagnose --resume "$work"
refuses "--resume with recordings" "--resume DIAG_DIR continues" \
  "$bin" diagnose "$rec" --resume "$work"
[ ! -e "$out/diagnose.toml" ] || fail "a refused diagnosis left its spec"
mkdir -p "$out" && echo "[diagnose]" > "$out/diagnose.toml"
refuses "a folder holding a diagnosis" "holds a diagnosis already" \
  "$bin" diagnose "$rec" --material "$mat" -o "$out"
echo "[diagnose]" > "$out/diagnose.toml"
mkdir -p "$out/baseline" && cp "$src/datasets/examples/slump-small-synthetic/manifest.toml" "$out/baseline/campaign.toml"
refuses "a damaged diagnosis file" "campaign" "$bin" diagnose --resume "$out"
echo "diagnose input checks: all refused as expected"
