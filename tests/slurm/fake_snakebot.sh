#!/usr/bin/env bash
# A stand-in for `snakebot evolve` that keeps the contract of the run folder (README "Run folder")
# which the sbatch scripts rely on, so that they are tested on a real Slurm cluster before and
# independently of the evolution: it writes config.toml, stats.csv rows (deterministic in the seed
# and generation), checkpoint.xml after every generation and summary.json; on TERM, USR1 or INT it
# stops at the next generation boundary with a checkpoint, status "stopped" and exit code 0;
# `evolve --resume DIR` continues from the checkpoint. Ranks other than 0 only wait, as workers
# would. `report ...` is passed on to the real snakebot ($REAL_SNAKEBOT).
#   config: "generations = N" and "seconds_per_generation = S" lines.
set -uo pipefail
[ "${1:-}" = report ] && exec "${REAL_SNAKEBOT:?}" "$@"
[ "${1:-}" = evolve ] || { echo "fake snakebot: evolve or report" >&2; exit 2; }
shift
config="" out="" seed=1 resume=""
while [ $# -gt 0 ]; do
  case "$1" in
    --config) config=$2; shift ;;
    --out) out=$2; shift ;;
    --seed) seed=$2; shift ;;
    --resume) resume=$2; out=$2; shift ;;
    --set) shift ;;
    *) echo "fake snakebot: unknown argument $1" >&2; exit 2 ;;
  esac
  shift
done
rank=${OMPI_COMM_WORLD_RANK:-${PMIX_RANK:-${SLURM_PROCID:-0}}}
stop=0
trap 'stop=1' TERM USR1 INT
# Sleeps that a signal interrupts at once (bash defers traps during a foreground child).
nap() { sleep "$1" & wait $! 2>/dev/null || true; }

status_of() { sed -n 's/.*"status": "\([a-z]*\)".*/\1/p' "$out/summary.json" 2>/dev/null; }
if [ "$rank" != 0 ]; then
  # A worker: serve until the master's run ends or a signal comes.
  nap 0.5
  while [ $stop -eq 0 ] && [ "$(status_of)" = running ]; do nap 0.1; done
  exit 0
fi

if [ -n "$resume" ]; then
  [ -f "$out/checkpoint.xml" ] || { echo "fake snakebot: $out/checkpoint.xml: missing" >&2; exit 2; }
  read -r gen seed < <(sed -n 's/.*generation="\([0-9]*\)" seed="\([0-9]*\)".*/\1 \2/p' "$out/checkpoint.xml")
  config="$out/config.toml"
else
  [ -f "$config" ] || { echo "fake snakebot: $config: cannot be read" >&2; exit 2; }
  mkdir -p "$out"
  cp "$config" "$out/config.toml"
  echo "stage,generation,evaluations,simulations,best,mean,median,std,mean_tree_size,rough,wall_seconds" >"$out/stats.csv"
  gen=0
fi
generations=$(sed -n 's/^generations *= *\([0-9]*\).*/\1/p' "$config")
pause=$(sed -n 's/^seconds_per_generation *= *\([0-9.]*\).*/\1/p' "$config")
approach=$(sed -n 's/^approach *= *"\(.*\)".*/\1/p' "$config")
summary() {
  printf '{"status": "%s", "approach": "%s", "seed": %s, "best_fitness": %s, "stage": 2, "generation": %s, "evaluations": %s, "simulations": %s, "wall_seconds": 1.0, "reached_target": false}\n' \
    "$1" "${approach:-canonical}" "$seed" "$2" "$3" "$(($3 * 10))" "$(($3 * 10))" >"$out/summary.json.tmp"
  mv "$out/summary.json.tmp" "$out/summary.json"
}
best=0
[ "$gen" -gt 0 ] && best=$(tail -n1 "$out/stats.csv" | cut -d, -f5)
summary running "$best" "$gen"
while [ "$gen" -lt "$generations" ]; do
  if [ $stop -eq 1 ]; then
    summary stopped "$best" "$gen"
    echo "fake snakebot: stopped; resume with: snakebot evolve --resume $out"
    exit 0
  fi
  nap "${pause:-0.2}"
  best=$(((seed % 50) + 10 * gen + 5))
  echo "2,$gen,$((gen * 10 + 10)),$((gen * 10 + 10)),$best,1,1,1,10,0,1.0" >>"$out/stats.csv"
  gen=$((gen + 1))
  echo "<checkpoint generation=\"$gen\" seed=\"$seed\"/>" >"$out/checkpoint.xml.tmp"
  mv "$out/checkpoint.xml.tmp" "$out/checkpoint.xml"
done
summary finished "$best" $((gen - 1))
