#!/bin/sh
# tests/sweep/scaling.sh - how the sweep's cost and memory grow with the grid
# (make sweep-scaling; measures, asserts nothing).
#   sh tests/sweep/scaling.sh SWEEP [SWEEP_MPI]
# Grids NH x 5 x 4 x 10 (10 amplitudes per geometry) with NH = 5, 20, 80, 320
# (SIZES): 1e3, 4e3, 1.6e4, 6.4e4 rows, CSV to /dev/null.  Each run is
# repeated REPEAT times (default 3) and the fastest (wall) is reported, since
# the machine may be shared.  Prints markdown tables: wall and CPU time per row
# with 1 and 2 threads, the 1/2-thread wall ratio, peak RSS (getrusage
# ru_maxrss), 2 threads again with OMP_WAIT_POLICY=passive (no spinning at the
# barriers: much better when another process holds a core), the log-log slopes of time against rows (1 = linear); what the
# machine gives two independent 1-thread processes (its usable parallelism
# at that moment, the bound for the 2-thread ratio); then MPI with 1 and 2
# ranks (1 thread each) on the largest grid when SWEEP_MPI is given.
set -eu
sweep=$1
mpi=${2:-}
MPIRUN=${MPIRUN:-mpirun}
REPEAT=${REPEAT:-3}
SIZES=${SIZES:-5 20 80 320}

# "wall cpu rss" of the fastest of REPEAT runs of: cmd...
best() {
    i=0; res=
    while [ $i -lt "$REPEAT" ]; do
        line=$("$@" --stats -o /dev/null 2>&1 >/dev/null | grep '^sweep: points=')
        w=$(echo "$line" | sed -n 's/.* seconds=\([0-9.]*\).*/\1/p')
        c=$(echo "$line" | sed -n 's/.*cpu_seconds=\([0-9.]*\).*/\1/p')
        r=$(echo "$line" | sed -n 's/.*peak_rss_kB=\([0-9]*\).*/\1/p')
        if [ -z "$res" ] || awk -v a="$w" -v b="${res%% *}" 'BEGIN { exit !(a < b) }'; then res="$w $c $r"; fi
        i=$((i + 1))
    done
    echo "$res"
}

echo "| rows | 1 thr wall [s] | us/row | CPU us/row | 2 thr wall [s] | us/row | CPU us/row | t1/t2 | 2 thr passive [s] | t1/t2 passive | peak RSS 1 thr / 2 thr [kB] |"
echo "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
first=; last=
for nh in $SIZES; do
    rows=$((nh * 5 * 4 * 10))
    set -- $(best "$sweep" --grid $nh,5,4,10 --threads 1); t1=$1; c1=$2; r1=$3
    set -- $(best "$sweep" --grid $nh,5,4,10 --threads 2); t2=$1; c2=$2; r2=$3
    set -- $(best env OMP_WAIT_POLICY=passive "$sweep" --grid $nh,5,4,10 --threads 2); tp=$1
    awk -v n=$rows -v t1=$t1 -v c1=$c1 -v t2=$t2 -v c2=$c2 -v r1=$r1 -v r2=$r2 -v tp=$tp 'BEGIN {
        printf "| %d | %.4f | %.2f | %.2f | %.4f | %.2f | %.2f | %.2f | %.4f | %.2f | %d / %d |\n",
            n, t1, 1e6 * t1 / n, 1e6 * c1 / n, t2, 1e6 * t2 / n, 1e6 * c2 / n, t1 / t2, tp, t1 / tp, r1, r2 }'
    [ -n "$first" ] || first="$rows $t1 $c1"
    last="$rows $t1 $c1"
done
echo
echo "$first $last" | awk '{ printf "log-log slope from %d to %d rows, 1 thread: wall %.3f, CPU %.3f (1 = linear)\n",
    $1, $4, log($5 / $2) / log($4 / $1), log($6 / $3) / log($4 / $1) }'

# usable parallelism now: two independent 1-thread runs at once vs one alone
nh=$(echo $SIZES | awk '{ print $NF }')
rows=$((nh * 5 * 4 * 10))
now() { date +%s.%N; }
s=$(now); "$sweep" --grid $nh,5,4,10 --threads 1 -o /dev/null; e=$(now); one=$(echo "$s $e" | awk '{ print $2 - $1 }')
s=$(now); "$sweep" --grid $nh,5,4,10 --threads 1 -o /dev/null & "$sweep" --grid $nh,5,4,10 --threads 1 -o /dev/null; wait; e=$(now)
two=$(echo "$s $e" | awk '{ print $2 - $1 }')
awk -v a=$one -v b=$two 'BEGIN { printf "machine now: one 1-thread process %.3f s, two at once %.3f s: usable parallelism %.2f of 2 cores\n", a, b, 2 * a / b }'

if [ -n "$mpi" ]; then
    set -- $(best "$MPIRUN" --allow-run-as-root -np 1 --oversubscribe "$mpi" --grid $nh,5,4,10 --threads 1); m1=$1; k1=$2; q1=$3
    set -- $(best "$MPIRUN" --allow-run-as-root -np 2 --oversubscribe "$mpi" --grid $nh,5,4,10 --threads 1); m2=$1; k2=$2; q2=$3
    echo
    echo "| MPI, $rows rows, 1 thread per rank | wall [s] | us/row | CPU us/row (all ranks) | peak RSS, largest rank [kB] |"
    echo "|---|---:|---:|---:|---:|"
    awk -v n=$rows -v a=$m1 -v b=$m2 -v ka=$k1 -v kb=$k2 -v qa=$q1 -v qb=$q2 'BEGIN {
        printf "| 1 rank | %.4f | %.2f | %.2f | %d |\n| 2 ranks | %.4f | %.2f | %.2f | %d |\n",
            a, 1e6 * a / n, 1e6 * ka / n, qa, b, 1e6 * b / n, 1e6 * kb / n, qb
        printf "\nwall t(1 rank)/t(2 ranks) = %.2f (inside the program; mpirun start-up excluded)\n", a / b }'
fi
