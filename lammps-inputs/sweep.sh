#!/bin/sh
# Sweep over Re and phi (Jiang et al., Fig. 3c-d, 4c, Supplementary Note 3): one run directory per
# case under SWEEP (the analysis treats a directory of run directories as a sweep), run one after
# the other, each `nice`d, then SWEEP/cases.csv (Re,phi,rundir,status,seconds).
#
#   sh lammps-inputs/sweep.sh [options]
#     -o SWEEP      output directory                       (out/sweep)
#     -i INPUT      spinner_gel.in or counter_spinners.in   (lammps-inputs/spinner_gel.in)
#     -r "RE ..."   Re values                              ("0.05 0.1 0.2 0.5 1.0", the paper's range)
#     -p "PHI ..."  phi values                             ("0.3 0.4 0.5")
#     -L L          box side in d                          (24; paper 120)
#     -l LAPS       laps per case                          (1; paper 50)
#     -s SEED       seed                                   (12345)
#     -n NP         MPI ranks per case                     (2)
#     -R            also run the rheology of each gel (lammps-inputs/rheology.sh, into RUNDIR/rheology)
#     -d            dry run: print the commands, run nothing
#   any further arguments are passed on to every case (e.g. -var lubrication off)
# Cases already finished (RUNDIR/done) are skipped, so a stopped sweep resumes where it stopped.
# Run from the repository root.
set -e
out=out/sweep; input=lammps-inputs/spinner_gel.in; res="0.05 0.1 0.2 0.5 1.0"; phis="0.3 0.4 0.5"
L=24; laps=1; seed=12345; np=2; rheo=0; dry=0
while getopts o:i:r:p:L:l:s:n:Rd opt; do
  case $opt in
    o) out=$OPTARG ;; i) input=$OPTARG ;; r) res=$OPTARG ;; p) phis=$OPTARG ;; L) L=$OPTARG ;;
    l) laps=$OPTARG ;; s) seed=$OPTARG ;; n) np=$OPTARG ;; R) rheo=1 ;; d) dry=1 ;;
    *) echo "sweep.sh: unknown option (see the header of lammps-inputs/sweep.sh)" >&2; exit 2 ;;
  esac
done
shift $((OPTIND - 1))
[ -f "$input" ] || { echo "sweep.sh: no input file $input (option -i)" >&2; exit 1; }
LMP=${LMP:-target/release/lmp_spinner}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
threads=$(( $(nproc) / np )); [ "$threads" -ge 1 ] || threads=1
[ "$dry" = 1 ] || mkdir -p "$out"
[ "$dry" = 1 ] || echo "Re,phi,rundir,status,seconds" > "$out/cases.csv"
for re in $res; do
  for phi in $phis; do
    dir="$out/Re_${re}_phi_${phi}"
    cmd="mpirun -np $np --oversubscribe $LMP -in $input -var L $L -var phi $phi -var Re $re -var laps $laps -var seed $seed -var outdir $dir -screen none $*"
    if [ "$dry" = 1 ]; then echo "RAYON_NUM_THREADS=$threads nice -n 5 $cmd"; continue; fi
    if [ -f "$dir/done" ]; then status=skipped; t=0
    else
      echo "sweep.sh: Re = $re, phi = $phi -> $dir"
      t0=$(date +%s)
      if RAYON_NUM_THREADS=$threads nice -n 5 $cmd; then status=ok; touch "$dir/done"; else status=failed; fi
      t=$(( $(date +%s) - t0 ))
      if [ "$status" = ok ] && [ "$rheo" = 1 ]; then
        nice -n 5 sh lammps-inputs/rheology.sh "$dir" "$np" || status=rheology_failed
      fi
    fi
    echo "$re,$phi,$dir,$status,$t" >> "$out/cases.csv"
  done
done
[ "$dry" = 1 ] || { echo "sweep.sh: cases in $out/cases.csv"; cat "$out/cases.csv"; }
