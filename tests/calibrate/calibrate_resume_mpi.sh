# A campaign is a function of its store and seed (issue 20): the same small campaign (mu_r from
# the bundled slump example, budget 10) run straight through with --jobs 2; killed with SIGKILL
# during a run and resumed; and, when graintwin has MPI, under mpirun -np 3 --oversubscribe:
# all three end with the same calibrated material.toml and the same runs.
#   bash calibrate_resume_mpi.sh GRAINTWIN SOURCE_DIR
. "$(dirname "$0")/../app/cli_expect.sh"
. "$(dirname "$0")/kill_campaign.sh"
rec="$src/datasets/examples/slump-small-synthetic"
mat="$src/datasets/materials/washed-coal-dry.toml"
args=(calibrate "$rec" --material "$mat" --param particle_particle.rolling_friction=0.02:0.5
      --budget 10 --start-runs 4 --replicates 2 --seed 5 --threads 1)
values() {  # the calibrated values and every run's parameters and observables
  python3 - "$1" <<'PY'
import json, sys
c = json.load(open(sys.argv[1] + "/campaign.json"))
for r in c["runs"]:
    print(r["id"], r["status"], r["values"], r["seed"],
          [(x["recording"], sorted(x["observables"].items())) for x in r["results"]])
print(open(sys.argv[1] + "/material.toml").read().split("\n\n", 1)[1])
PY
}
accepts "straight" "$bin" "${args[@]}" --jobs 2 -o "$work/straight"
values "$work/straight" > "$work/straight.txt"

# Killed while the third or later run is simulating, then resumed.
killAfterRuns 3 "$work/killed" "$bin" "${args[@]}" --jobs 2 -o "$work/killed"
accepts "resume" "$bin" calibrate --resume "$work/killed"
values "$work/killed" > "$work/killed.txt"
diff "$work/straight.txt" "$work/killed.txt" > "$work/log" || fail "resumed campaign differs"

if command -v mpirun > /dev/null && "$bin" calibrate --help | grep -q -- --mpi &&
   ! "$bin" calibrate --mpi --resume /nonexistent 2>&1 | grep -q "without MPI"; then
  accepts "mpi" mpirun --allow-run-as-root --oversubscribe -np 3 "$bin" "${args[@]}" --mpi \
    -o "$work/mpi"
  values "$work/mpi" > "$work/mpi.txt"
  diff "$work/straight.txt" "$work/mpi.txt" > "$work/log" || fail "MPI campaign differs"
  echo "mpirun -np 3 gives the same campaign as --jobs 2"
else
  echo "no MPI in this build: the MPI case was not run"
fi
echo "resumed campaign identical to the uninterrupted one"
