#!/bin/bash
# Capytaine 3.0 and TunnelLab on the sphere, alternating in one sitting: the whole process and
# each code's own call, and each one's added mass against the exact one (docs/benchmarks.md).
# usage: capytaine_side_by_side.sh VENV [PEERS]   VENV: Capytaine built as PEERS/capytaine.md says
#        (PEERS defaults to ../shared/peers beside the source tree); TUNNELLAB: the program;
#        REFERENCE: bench_added_mass_accuracy, whose --reference prints the exact k (the image
#        series of tests/model/reference/sphere_wall.hpp at gap/D 0.5: 0.51183803…, which
#        capytaine_sphere.py rounds to 0.5119, 0.01 % off; its err_pct is not used here).
set -euo pipefail
VENV=$(realpath "$1")
SRC=$(cd "$(dirname "$0")/../.." && pwd)
PEERS=$(realpath "${2:-$SRC/../shared/peers}")
export CAPYTAINE_CACHE_DIR=${CAPYTAINE_CACHE_DIR:-$VENV/cache} OMP_NUM_THREADS=2 OPENBLAS_NUM_THREADS=2
TL=${TUNNELLAB:-$SRC/build/app/tunnellab}
read -r K_UNBOUNDED K_WALL < <("${REFERENCE:-$SRC/build/bench/model/bench_added_mass_accuracy}" --reference)
cd "$(mktemp -d)"
for spec in "45 unbounded" "45 wall" "70 unbounded" "70 wall" "100 unbounded" "100 wall"; do
  set -- $spec; n=$1; case=$2
  reps=2; [ $n = 100 ] && reps=1
  for r in $(seq $reps); do
    echo "load $(cut -d' ' -f1 /proc/loadavg)"
    s=$(date +%s.%N); "$VENV/bin/python" "$PEERS/capytaine_sphere.py" $n $n $case > capy.json 2>/dev/null; e=$(date +%s.%N)
    if [ $case = wall ]; then kexp=$K_WALL; else kexp=$K_UNBOUNDED; fi
    python3 -c "import json; d=json.load(open('capy.json')); print('capytaine N=%d %s: whole %.2f s, call %.2f s (assemble %.2f + solve %.2f), k %.5f err %.3f %%' % (d['N'], d['case'], $e-$s, d['t_call'], d['t_assemble'], d['t_solve'], d['k'], 100*(d['k']-$kexp)/$kexp))"
    if [ $case = wall ]; then place="--gap-over-d 0.5"; else place="--no-wall"; fi
    s=$(date +%s.%N); $TL predict "$SRC/examples/sphere.toml" --panels ${n}x${n} $place --no-estimate --json > tl.json; e=$(date +%s.%N)
    python3 -c "
import json, math; d=json.load(open('tl.json')); V=4/3*math.pi*0.125; t=d['timing_s']
k=d['added_mass'][1][1]/(1000*V); kexp=$kexp
print('tunnellab N=%d %s: whole %.2f s, predict %.2f s (assemble %.2f + solve %.2f), k %.5f err %.3f %%' % (d['panels'], '$case', $e-$s, sum(t.values()), t['assemble'], t['solve'], k, 100*(k-kexp)/kexp))"
  done
done
echo "load $(cut -d' ' -f1 /proc/loadavg)"
